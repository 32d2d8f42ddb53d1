"""Read rcssserver logs: game logs (.rcg, any version, gzip or not) and
command logs (.rcl). Parsing is done by goalmine's Rust readers; this module
turns their columns into pandas DataFrames.

>>> log = read("match.rcg.gz")            # doctest: +SKIP
>>> log.teams, log.score, len(log.frames)  # doctest: +SKIP
(('HELIOS_A', 'HELIOS_B'), (3, 3), 6749)
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from os import PathLike
from typing import TYPE_CHECKING, Any

from goalmine import _core

if TYPE_CHECKING:
    import pandas as pd

# numpy and pandas are imported by the readers that build DataFrames, not at the top: `info`, and
# with it `goalmine log info`, needs neither (BENCHMARKS.md, "Command-line start-up").

__all__ = ["GameLog", "CommandLog", "read", "read_rcl", "info"]

#: Play mode names by rcssserver id (the `play_mode_id` column).
PLAY_MODES: tuple[str, ...] = (
    "", "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l", "kick_in_r",
    "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l", "goal_kick_r", "goal_l",
    "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l", "penalty_kick_r", "first_half_over",
    "pause", "human_judge", "foul_charge_l", "foul_charge_r", "foul_push_l", "foul_push_r",
    "foul_multiple_attack_l", "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r", "back_pass_l",
    "back_pass_r", "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l", "catch_fault_r",
    "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r", "penalty_ready_l",
    "penalty_ready_r", "penalty_taken_l", "penalty_taken_r", "penalty_miss_l", "penalty_miss_r",
    "penalty_score_l", "penalty_score_r", "illegal_defense_l", "illegal_defense_r",
)


@dataclass(frozen=True)
class GameLog:
    """One game log.

    ``frames`` has one row per show record: ``time``, ``stoppage``,
    ``play_mode``, ``score_l``/``score_r``, ``ball_x``... and per player
    ``l1_x``, ``l1_state``, ``r11_stamina``... (metres, m/cycle, degrees).
    """

    path: str
    format: str
    server_version: str | None
    params: dict[str, Any]
    player_params: dict[str, Any]
    player_types: list[dict[str, Any]]
    teams: tuple[str | None, str | None]
    score: tuple[int, int] | None
    frames: pd.DataFrame
    playmodes: pd.DataFrame
    team_records: pd.DataFrame
    messages: pd.DataFrame
    warnings: list[dict[str, Any]] = field(default_factory=list)


@dataclass(frozen=True)
class CommandLog:
    """One command log: every player command and referee call, one row each."""

    path: str
    entries: pd.DataFrame
    warnings: list[dict[str, Any]] = field(default_factory=list)

    @property
    def commands(self) -> pd.DataFrame:
        """The player, coach and trainer commands."""
        return self.entries[self.entries["kind"] == "command"].reset_index(drop=True)

    @property
    def referee(self) -> pd.DataFrame:
        """The referee calls (``text`` is the call, e.g. ``goal_l_1``)."""
        return self.entries[self.entries["kind"] == "referee"].reset_index(drop=True)


def _frames(columns: dict[str, tuple[str, bytes]]) -> pd.DataFrame:
    import numpy as np
    import pandas as pd

    data: dict[str, Any] = {}
    modes = np.asarray(PLAY_MODES, dtype=object)
    for name, (dtype, buf) in columns.items():
        data[name] = np.frombuffer(buf, dtype=np.dtype(dtype))
        if name == "play_mode_id":
            data["play_mode"] = pd.Categorical(modes[data[name]], categories=list(PLAY_MODES))
    return pd.DataFrame(data, copy=False)


def read(path: str | PathLike[str], *, lenient: bool = False) -> GameLog:
    """Reads a game log. ``lenient`` skips malformed records with a warning
    instead of raising :class:`goalmine.errors.LogError`."""
    import pandas as pd

    raw = _core.read_rcg(str(path), lenient)
    return GameLog(
        path=raw["path"],
        format=raw["format"],
        server_version=raw["server_version"],
        params=raw["server_params"],
        player_params=raw["player_params"],
        player_types=raw["player_types"],
        teams=tuple(raw["teams"]),
        score=tuple(raw["score"]) if raw["score"] is not None else None,
        frames=_frames(raw["columns"]),
        playmodes=pd.DataFrame(raw["playmodes"], columns=["time", "play_mode"]),
        team_records=pd.DataFrame(raw["team_records"], columns=["time", "team_l", "team_r", "score_l", "score_r"]),
        messages=pd.DataFrame(raw["messages"], columns=["time", "board", "text"]),
        warnings=raw["warnings"],
    )


def read_rcl(path: str | PathLike[str], *, lenient: bool = False) -> CommandLog:
    """Reads a command log (``T,S<TAB>...`` or old ``T<TAB>...`` stamps)."""
    import pandas as pd

    raw = _core.read_rcl(str(path), lenient)
    return CommandLog(path=raw["path"], entries=pd.DataFrame(raw["columns"]), warnings=raw["warnings"])


def info(path: str | PathLike[str], *, lenient: bool = False) -> dict[str, Any]:
    """The summary ``goalmine log info`` prints: version, teams, score, goals, kicks..."""
    result: dict[str, Any] = json.loads(_core.log_info(str(path), lenient))
    return result
