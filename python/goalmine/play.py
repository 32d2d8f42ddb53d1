"""Matches and tournaments between team presets, played by the Rust engine.

A match is 6000 cycles in two halves (the profile's length) between two
presets of the base team; its statistics come from the engine's events
(kicks, catches, goals, referee calls), its shots from the teams' own record
of every kick made to shoot. Tournaments are round robins played on Rust
threads; the result of each match depends only on the base seed and its
index in the schedule, not on the number of workers.

>>> r = play_match("mid", "mid", seed=1)       # doctest: +SKIP
>>> r.score, r.stats[0].shots, r.stats[0].possession  # doctest: +SKIP
((2, 1), 9, 0.53)
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, fields
from os import PathLike
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core

__all__ = [
    "MatchResult",
    "Preset",
    "ShotIntent",
    "TeamStats",
    "TournamentMatch",
    "LiveTournament",
    "default_workers",
    "intent_fates",
    "matches_frame",
    "play_match",
    "play_tournament",
    "play_tournament_shots",
    "preset_names",
    "presets",
    "standings",
    "standings_of_rows",
]


@dataclass(frozen=True)
class Preset:
    """A team level: skill parameters and a shoot policy."""

    name: str
    description: str
    skill: dict[str, Any]
    shoot: dict[str, Any]


def presets() -> list[Preset]:
    """Every team preset, weakest first."""
    return [Preset(p["name"], p["description"], p["skill"], p["shoot"]) for p in _core.presets()]


def preset_names() -> list[str]:
    """The preset names, weakest first."""
    return [p.name for p in presets()]


@dataclass(frozen=True)
class TeamStats:
    """What one side did in a match (from engine events; ``shots`` from its intents)."""

    goals: int
    shots: int
    kicks: int
    passes: int
    """Kicks whose next touch by another player was a teammate's, before the ball went dead."""
    tackles: int
    tackle_attempts: int
    goalie_catches: int
    goalie_punches: int
    possession: float
    """Fraction of the play_on cycles in which this side touched the ball last."""
    kick_offs: int
    kick_ins: int
    corner_kicks: int
    goal_kicks: int
    free_kicks: int
    offsides: int
    fouls: int
    back_passes: int
    free_kick_faults: int
    catch_faults: int
    yellow_cards: int
    red_cards: int

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> TeamStats:
        return cls(**{f.name: d[f.name] for f in fields(cls)})


@dataclass(frozen=True)
class ShotIntent:
    """A kick made to shoot: the cycle of the kick command, the shooter, the target and the speed."""

    time: int
    side: str
    unum: int
    target_x: float
    target_y: float
    speed: float


@dataclass(frozen=True)
class MatchResult:
    """How a match ended."""

    seed: int
    teams: tuple[str, str]
    cycles: int
    steps: int
    halves: int
    finished: bool
    score: tuple[int, int]
    penalty_score: tuple[int, int] | None
    stats: tuple[TeamStats, TeamStats]
    intents: tuple[ShotIntent, ...]
    rcg: str | None
    """The game log written, if any."""
    rcl: str | None

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> MatchResult:
        log = d["log"]
        return cls(
            seed=d["seed"],
            teams=(d["teams"][0], d["teams"][1]),
            cycles=d["cycles"],
            steps=d["steps"],
            halves=d["halves"],
            finished=d["finished"],
            score=(d["score"][0], d["score"][1]),
            penalty_score=None if d["penalty_score"] is None else (d["penalty_score"][0], d["penalty_score"][1]),
            stats=(TeamStats.from_dict(d["stats"][0]), TeamStats.from_dict(d["stats"][1])),
            intents=tuple(ShotIntent(**i) for i in d["intents"]),
            rcg=None if log is None else log["rcg"],
            rcl=None if log is None else log["rcl"],
        )

    def to_json_dict(self) -> dict[str, Any]:
        """A JSON-ready summary: ``score``, ``shots``, ``catches``, ``cycles``, ``seed`` and more."""
        left, right = self.stats

        def pair(name: str) -> list[Any]:
            return [getattr(left, name), getattr(right, name)]

        return {
            "score": list(self.score),
            "shots": pair("shots"),
            "catches": pair("goalie_catches"),
            "cycles": self.cycles,
            "seed": self.seed,
            "teams": list(self.teams),
            "possession": pair("possession"),
            "passes": pair("passes"),
            "kicks": pair("kicks"),
            "halves": self.halves,
            "penalty_score": None if self.penalty_score is None else list(self.penalty_score),
            "stats": [asdict(left), asdict(right)],
            "log": {"rcg": self.rcg, "rcl": self.rcl} if self.rcg is not None else None,
        }


def _path(p: str | PathLike[str] | None) -> str | None:
    return None if p is None else os.fspath(p)


def play_match(
    left: str,
    right: str,
    seed: int = 1,
    profile: str = "v19",
    log_dir: str | PathLike[str] | None = None,
    gzip: bool = False,
    cycles: int | None = None,
) -> MatchResult:
    """Plays a full match between presets ``left`` and ``right``.

    ``cycles`` shortens normal time (a multiple of 20; for tests); ``log_dir``
    writes rcssserver's rcg and rcl there (gzipped with ``gzip``).
    """
    return MatchResult.from_dict(_core.play_match(left, right, seed, profile, _path(log_dir), gzip, cycles))


@dataclass(frozen=True)
class TournamentMatch:
    """One match of a tournament: its place in the schedule and its result."""

    index: int
    round: int
    left: str
    right: str
    left_index: int
    """Position of the left team in the tournament's team list."""
    right_index: int
    result: MatchResult


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def play_tournament(
    teams: Sequence[str],
    rounds: int = 1,
    seed: int = 1,
    workers: int | None = None,
    profile: str = "v19",
    log_dir: str | PathLike[str] | None = None,
    gzip: bool = True,
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
) -> list[TournamentMatch]:
    """A round robin: each pair of ``teams`` meets ``rounds`` times on each side.

    Matches run on ``workers`` Rust threads (default: every core);
    ``progress(done, total)`` is called after each match. The results come in
    schedule order and do not depend on ``workers``.
    """
    names = list(teams)
    n = default_workers() if workers is None else workers
    rows = _core.play_tournament(names, rounds, seed, n, profile, _path(log_dir), gzip, progress, cycles)
    return [
        TournamentMatch(r["index"], r["round"], r["left"], r["right"], r["left_index"], r["right_index"],
                        MatchResult.from_dict(r))
        for r in rows
    ]


def matches_frame(matches: Sequence[TournamentMatch]) -> pd.DataFrame:
    """One row per match: index, seed, teams, score, shots, catches, possession, passes, cycles..."""
    rows = []
    for m in matches:
        r = m.result
        a, b = r.stats
        rows.append({
            "match": m.index, "round": m.round, "seed": r.seed, "left": m.left, "right": m.right,
            "score_l": r.score[0], "score_r": r.score[1], "shots_l": a.shots, "shots_r": b.shots,
            "catches_l": a.goalie_catches, "catches_r": b.goalie_catches,
            "possession_l": a.possession, "possession_r": b.possession,
            "passes_l": a.passes, "passes_r": b.passes, "kicks_l": a.kicks, "kicks_r": b.kicks,
            "cycles": r.cycles, "rcg": r.rcg,
        })
    columns = ["match", "round", "seed", "left", "right", "score_l", "score_r", "shots_l", "shots_r", "catches_l",
               "catches_r", "possession_l", "possession_r", "passes_l", "passes_r", "kicks_l", "kicks_r", "cycles", "rcg"]
    frame = pd.DataFrame(rows, columns=columns)
    # uint64 seeds do not all fit int64; keep them exact.
    frame["seed"] = frame["seed"].astype("uint64")
    return frame


def standings(matches: Sequence[TournamentMatch], teams: Sequence[str]) -> pd.DataFrame:
    """Per team of the list (a preset listed twice counts twice, as ``name#2``):
    played, won, drawn, lost, goals for and against, shots, points (3/1/0), best first."""
    rows = pd.DataFrame([{
        "left_index": m.left_index, "right_index": m.right_index, "score_l": m.result.score[0],
        "score_r": m.result.score[1], "shots_l": m.result.stats[0].shots, "shots_r": m.result.stats[1].shots,
        "catches_l": m.result.stats[0].goalie_catches, "catches_r": m.result.stats[1].goalie_catches,
    } for m in matches])
    return standings_of_rows(rows, teams)


def standings_of_rows(rows: pd.DataFrame, teams: Sequence[str]) -> pd.DataFrame:
    """:func:`standings` from per-match rows (``left_index``, ``right_index``, ``score_l/r``, ``shots_l/r``,
    ``catches_l/r``), e.g. of matches played through a server."""
    names = list(teams)
    labels = [t if names.count(t) == 1 else f"{t}#{names[:k + 1].count(t)}" for k, t in enumerate(names)]
    counts = ("played", "won", "drawn", "lost", "goals_for", "goals_against", "shots", "catches", "points")
    table: list[dict[str, int]] = [dict.fromkeys(counts, 0) for _ in names]
    for m in rows.itertuples(index=False):
        score = (int(m.score_l), int(m.score_r))
        shots = (int(m.shots_l), int(m.shots_r))
        catches = (int(m.catches_l), int(m.catches_r))
        for side, k in ((0, int(m.left_index)), (1, int(m.right_index))):
            row = table[k]
            gf, ga = score[side], score[1 - side]
            outcome = "won" if gf > ga else "drawn" if gf == ga else "lost"
            row["played"] += 1
            row["goals_for"] += gf
            row["goals_against"] += ga
            row["shots"] += shots[side]
            row["catches"] += catches[side]
            row[outcome] += 1
            row["points"] += {"won": 3, "drawn": 1, "lost": 0}[outcome]
    frame = pd.DataFrame([{"team": label, **row} for label, row in zip(labels, table)])
    frame["goal_diff"] = frame["goals_for"] - frame["goals_against"]
    return frame.sort_values(["points", "goal_diff", "goals_for"], ascending=False, kind="stable").reset_index(drop=True)


# -- live shot mining and the detector's quality against the teams' intents -----------------------

@dataclass(frozen=True)
class LiveTournament:
    """A tournament whose shots were mined live (:func:`play_tournament_shots`)."""

    matches: list[TournamentMatch]
    shots: pd.DataFrame
    """The shots of every match in match order (``goalmine.data`` schema, ``source = "match:<index>"``)."""
    blocked: pd.DataFrame
    """Goal-directed kicks that were blocked, deflected or interrupted (same columns plus the touch)."""
    live: list[dict[str, Any]]
    """Per match: ``index``, ``source``, ``match_id``, ``frames``, ``intents`` / ``fates`` /
    ``intent_features`` (dicts of columns, one row per intent; ``seq`` is the index of the frame in the
    match's frame stream)."""


def play_tournament_shots(
    teams: Sequence[str],
    rounds: int = 1,
    seed: int = 1,
    workers: int | None = None,
    profile: str = "v19",
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
    log_dir: str | PathLike[str] | None = None,
    gzip: bool = True,
) -> LiveTournament:
    """:func:`play_tournament` with every match's shots found as it is played, no logs needed:
    each match's observer is the mining crate's ``ShotDetector`` fed with the frames a log
    would hold. Same matches (same seeds) as :func:`play_tournament`."""
    from goalmine.data import shots_frame

    names = list(teams)
    n = default_workers() if workers is None else workers
    out = _core.play_tournament_shots(names, rounds, seed, n, profile, progress, cycles, _path(log_dir), gzip)
    matches = [
        TournamentMatch(r["index"], r["round"], r["left"], r["right"], r["left_index"], r["right_index"],
                        MatchResult.from_dict(r))
        for r in out["matches"]
    ]
    return LiveTournament(matches=matches, shots=shots_frame(out["shots"]),
                          blocked=shots_frame(out["blocked"], blocked=True), live=[dict(x) for x in out["live"]])


def intent_fates(live: Mapping[str, Any]) -> pd.DataFrame:
    """What happened to the ball of each shot intent of one match, as the shot detector judges it: the
    live miner has the detector follow every intent's kick, whatever its direction, and judge it by the
    rules of its shots (``goalmine_mining::KickFate``). One row per intent with ``time``, ``side``,
    ``unum``, ``target_y`` (normalised: the shooter attacks +x), ``fate`` and ``fate_seq``.

    Fates: the detector's outcomes -- ``goal``, ``caught``, ``out_left`` / ``out_right``,
    ``penalty_miss`` (``shot`` is true for these: the paper's shot rule, reached without another
    player's touch; the opposing goalie's parries and fumbles are part of a save), ``blocked`` (another
    player touched the ball first; ``touch`` says how), ``deflected`` (a kick-in), ``interrupted``
    (the ball stopped, play stopped, or the match ended: ``touch`` ``end_of_stream``) -- and
    ``retouched`` (the shooter moved it again) and ``no_kick`` (the frame after the command shows no
    successful kick). ``kick_seq`` and ``fate_seq`` are the indices of the frames that show the kick and
    the fate. ``path_y`` is where the kicked ball's straight path crosses the goal line (normalised; NaN
    when it moves away), ``within_margin`` whether that is within the posts + the detector's margin,
    ``line_speed`` the noise-free ball's speed there (m/cycle, negative when it stops short), what the
    detector's ``min_goal_line_speed`` test reads, and ``goal_directed`` whether the kick passed all of
    the detector's tests for a candidate.
    """
    it = pd.DataFrame(live["intents"])
    fates = pd.DataFrame(live["fates"])
    sign = np.where(it["side"] == "l", 1.0, -1.0) if len(it) else np.zeros(0)
    columns = ["time", "side", "unum", "target_y", "path_y", "within_margin", "line_speed", "goal_directed",
               "speed", "fate", "shot", "touch", "kick_seq", "fate_seq"]
    if not len(it):
        return pd.DataFrame(columns=columns)
    out = pd.DataFrame({"time": it["time"].astype(int), "side": it["side"].astype(str), "unum": it["unum"].astype(int),
                        "target_y": it["target_y"].astype(float) * sign, "speed": it["speed"].astype(float)})
    for c in ("path_y", "within_margin", "line_speed", "goal_directed", "fate", "shot", "touch", "kick_seq",
              "fate_seq"):
        out[c] = fates[c].to_numpy()
    return out[columns]
