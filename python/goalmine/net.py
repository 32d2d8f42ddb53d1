"""goalmine's team on an rcssserver (or on ``goalmine serve``): eleven UDP clients in one process.

The players speak the rcssserver protocol version 19 and play from ``fullstate`` (switch it on for
their side: ``server::fullstate_l=true`` / ``fullstate_r``, ``goalmine serve --fullstate-l/-r``).
"""

from __future__ import annotations

import json
import shlex
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from goalmine import _core

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["ConnectReport", "ServerMatch", "ServerMatchRow", "connect_team", "match_spec", "parse_players",
           "mined_shots", "play_server_matches", "tournament_rows", "serve_command", "server_log_dir", "team_command",
           "team_report"]


@dataclass(frozen=True)
class ConnectReport:
    """How a team's connection went.

    ``score`` is [left, right]; ``commands_sent`` counts body commands and turn_necks of all players;
    ``server_replies`` are the server's ``(error ...)``/``(warning ...)`` replies after init, with counts.
    """

    side: str
    team_name: str
    unums: list[int]
    synch: bool
    time: int
    cycles_answered: int
    commands_sent: int
    score: list[int]
    finished: bool
    server_replies: list[tuple[str, int]]
    shots: int
    passes: int


def parse_players(spec: str) -> list[int]:
    """``"1-11"``, ``"1,3-5"`` -> uniform numbers in the given order (each 1-11, no repeats)."""
    out: list[int] = []
    for part in (p.strip() for p in spec.split(",")):
        if not part:
            continue
        lo, _, hi = part.partition("-")
        try:
            a, b = int(lo), int(hi or lo)
        except ValueError:
            raise ValueError(f"players {spec!r}: expected numbers or ranges like 1-11") from None
        if not (1 <= a <= b <= 11):
            raise ValueError(f"players {spec!r}: uniform numbers are 1-11, ranges low-high")
        out.extend(u for u in range(a, b + 1) if u not in out)
    if not out:
        raise ValueError(f"players {spec!r}: no uniform number")
    return out


def connect_team(preset: str, team_name: str, host: str = "127.0.0.1", port: int = 6000,
                 players: list[int] | None = None, policy: str | None = None, seed: int = 1,
                 init_timeout: float = 5.0, silence_timeout: float = 30.0) -> ConnectReport:
    """Plays preset ``preset`` (shoot policy ``policy`` when given) on the server at ``host:port`` until time over."""
    d = _core.connect_team(preset, team_name, host, port, players, policy, seed, init_timeout, silence_timeout)
    return ConnectReport(**d)


# -- matches through a server -----------------------------------------------------------------------

SERVER_CHOICES = ("inproc", "serve")
"""``--server`` values; ``--server-cmd`` names any other server program."""


def goalmine_command() -> str:
    """This goalmine as a shell command (the interpreter running now, ``-m goalmine``)."""
    return shlex.join([sys.executable, "-m", "goalmine"])


def team_command(preset: str, policy: str | None = None) -> str:
    """The default team: ``goalmine team connect`` with the runner's placeholders."""
    cmd = (f"{goalmine_command()} team connect --preset {shlex.quote(preset)} --team-name {{team}} "
           f"--host {{host}} --port {{port}} --seed {{seed}} --json")
    return cmd + (f" --policy {shlex.quote(policy)}" if policy else "")


def serve_command(profile: str = "v19", half_time: bool = False, fullstate: tuple[bool, bool] = (True, True)) -> str:
    """``goalmine serve`` in synch and auto mode, logs into the match directory, the world seeded and the kick-off
    timed as in the in-process match of the same seed, and over after normal time as the in-process match (no extra
    time or penalties, as the rcssserver command gets ``server::nr_extra_halfs=0 server::penalty_shoot_outs=false``);
    fullstate only to the sides that play from it (goalmine's team), so that another team plays on what it sees."""
    flags = "".join(f" --fullstate-{s}" for s, on in zip("lr", fullstate) if on)
    cmd = (f"{goalmine_command()} serve --port {{port}} --coach-port {{coach_port}} --olcoach-port {{olcoach_port}} "
           f"--synch --auto --kick-off-wait {{kick_off_wait}}{flags} --seed {{world_seed}} "
           f"--log {{log_dir}} --profile {shlex.quote(profile)} --extra-halves 0 --no-penalty-shoot-outs")
    return cmd + (" --half-time {half_time}" if half_time else "")


@dataclass(frozen=True)
class ServerMatch:
    """One match through a server: shell templates (see ``goalmine match --help``) and where it goes.

    ``cycles``: normal time, turned into the server's ``half_time`` by the profile's cycle length.
    """

    server_cmd: str
    left_cmd: str
    right_cmd: str
    teams: tuple[str, str]
    seed: int
    dir: Path
    fullstate: tuple[bool, bool] = (False, False)
    profile: str = "v19"
    cycles: int | None = None
    timeout: float = 600.0


@dataclass(frozen=True)
class ServerMatchRow:
    """How a match through a server went: ``status`` is ok, server_failed, left_crashed, right_crashed,
    left_not_connected, right_not_connected, timeout or cancelled; the outputs are the processes' last lines."""

    index: int
    seed: int
    status: str
    detail: str
    teams: list[str]
    ports: list[int]
    rcg: str | None
    rcl: str | None
    score: list[int] | None
    log_teams: list[str | None] | None
    players: list[int] | None
    cycles: int | None
    server_output: str
    left_output: str
    right_output: str
    seconds: float

    @property
    def ok(self) -> bool:
        return self.status == "ok"


def match_spec(server: str, server_cmd: str | None, left: str, right: str, seed: int, directory: Path, *,
               profile: str = "v19", left_cmd: str | None = None, right_cmd: str | None = None,
               policies: tuple[str | None, str | None] = (None, None), cycles: int | None = None,
               timeout: float = 600.0, names: tuple[str, str] | None = None) -> ServerMatch:
    """A match of presets ``left``/``right`` (or any team commands) on ``server`` (``serve``) or ``server_cmd``."""
    if server_cmd is None and server != "serve":
        raise ValueError(f"server {server!r}: expected one of {', '.join(SERVER_CHOICES)}, or a --server-cmd")
    fullstate = (left_cmd is None, right_cmd is None)
    template = server_cmd if server_cmd is not None else serve_command(profile, cycles is not None, fullstate)
    if names is None:
        names = (left, right) if left != right else (left, f"{right}-2")
    return ServerMatch(
        server_cmd=template,
        left_cmd=left_cmd or team_command(left, policies[0]),
        right_cmd=right_cmd or team_command(right, policies[1]),
        teams=names, seed=seed, dir=directory,
        fullstate=fullstate, profile=profile, cycles=cycles, timeout=timeout)


def play_server_matches(matches: list[ServerMatch], workers: int = 1,
                        progress: Callable[[int, int], object] | None = None) -> list[ServerMatchRow]:
    """Plays each match through its server and team processes, ``workers`` at once; a row for every match."""
    specs = [(m.server_cmd, m.left_cmd, m.right_cmd, m.teams[0], m.teams[1], m.fullstate[0], m.fullstate[1],
              m.seed, m.profile, m.cycles, str(m.dir), m.timeout) for m in matches]
    return [ServerMatchRow(**r) for r in _core.play_server_matches(specs, workers, progress)]


def team_report(output: str) -> dict[str, object] | None:
    """The JSON report ``goalmine team connect --json`` printed last in a team's output, if any."""
    for line in reversed(output.splitlines()):
        line = line.strip()
        if line.startswith("{") and line.endswith("}"):
            try:
                value = json.loads(line)
            except ValueError:
                continue
            if isinstance(value, dict):
                return value
    return None


def server_log_dir(log: Path | None) -> Path:
    """Where matches through a server write: ``log``, or a new temporary directory."""
    if log is not None:
        log.mkdir(parents=True, exist_ok=True)
        return log
    return Path(tempfile.mkdtemp(prefix="goalmine-server-"))


def mined_shots(rows: list[ServerMatchRow], workers: int = 0) -> pd.DataFrame | None:
    """The shots of the rows' game logs, found as ``goalmine extract`` finds them (None: no log)."""
    from goalmine import data

    paths = [r.rcg for r in rows if r.rcg is not None]
    if not paths:
        return None
    return data.extract(paths, workers=workers).shots


def _side_counts(shots: pd.DataFrame | None, rcg: str | None, outcome: str | None = None) -> tuple[int, int]:
    if shots is None or rcg is None:
        return (0, 0)
    mine = shots[shots.source == rcg] if "source" in shots.columns else shots
    if outcome is not None:
        mine = mine[mine.outcome == outcome]
    return (int((mine.side == "l").sum()), int((mine.side == "r").sum()))


def tournament_rows(names: list[str], schedule: list[tuple[int, int, int, int, int]], rows: list[ServerMatchRow],
                    shots: pd.DataFrame | None) -> pd.DataFrame:
    """One row per match through a server: the in-process tournament's columns that a log shows, plus the
    status (shots are mined from the log; catches are shots caught by the opposing goalie)."""
    import pandas as pd

    records = []
    for (index, rnd, li, ri, seed), r in zip(schedule, rows):
        score = r.score or [0, 0]
        sl, sr = _side_counts(shots, r.rcg)
        cl, cr = _side_counts(shots, r.rcg, "caught")
        records.append({"match": index, "round": rnd, "seed": seed, "left": names[li], "right": names[ri],
                        "left_index": li, "right_index": ri, "score_l": score[0], "score_r": score[1],
                        "shots_l": sl, "shots_r": sr, "catches_l": cr, "catches_r": cl, "cycles": r.cycles or 0,
                        "rcg": r.rcg, "status": r.status, "detail": r.detail, "seconds": r.seconds})
    frame = pd.DataFrame(records)
    if len(frame):
        frame["seed"] = frame["seed"].astype("uint64")
    return frame
