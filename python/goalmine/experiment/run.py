"""Run the paper's experiment: two teams of one preset, differing only in their shoot policy.

The matches are played by the Rust engine on worker threads
(``goalmine-play``'s ``play_experiment``, GIL released); the schedule comes
from :func:`goalmine.experiment.paired_seeds` (each seed played twice, sides
swapped) and is handed to Rust as it is, so the rows depend only on the
policies, the preset, the profile and the base seed, never on the number of
workers. The statistics and files are :mod:`goalmine.experiment`'s.

Policies are strings (see ``goalmine_team::policy_from_str``):

* ``naive`` / ``reach``, optionally with ``?max_distance=..`` etc.;
* ``paper:MODEL.json[?points=15&p_min=0.7&score_min=0.5&sigma=kok|refit&max_distance=35]``:
  the paper's section IV with any model file;
* ``kok:LDA.json[?points=15&threshold=0.5&sigma=kok|refit&max_distance=35]``:
  Kok et al.'s baseline with a Kok LDA model file.

Each per-match row has the contract columns of :mod:`goalmine.experiment`
(``pair, seed, a_side, goals_a, goals_b, kicks_a, kicks_b``) plus
``caught_a``/``caught_b`` (A's shots caught by B's goalie, and B's by A's:
shots whose next touch was the opposing goalie's catch), ``cycles``,
``penalties_a``/``penalties_b`` (shoot-out goals, NaN when none) and ``finished``.

>>> rows = run_experiment("naive", "reach", matches=2)   # doctest: +SKIP
>>> list(rows.columns[:7])                               # doctest: +SKIP
['pair', 'seed', 'a_side', 'goals_a', 'goals_b', 'kicks_a', 'kicks_b']
"""

from __future__ import annotations

from collections.abc import Callable
from os import PathLike
from pathlib import Path, PurePath
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core
from goalmine.errors import NetError
from goalmine.experiment.results import write_results
from goalmine.experiment.schedule import paired_seeds
from goalmine.play import default_workers

__all__ = ["ROW_COLUMNS", "policy_label", "run_experiment", "run_experiment_server", "run_and_write"]

ROW_COLUMNS: tuple[str, ...] = (
    "pair", "seed", "a_side", "goals_a", "goals_b", "kicks_a", "kicks_b", "caught_a", "caught_b", "cycles",
    "penalties_a", "penalties_b", "finished",
)
"""The per-match columns :func:`run_experiment` returns, in order."""

_INT_COLUMNS = ("pair", "seed", "goals_a", "goals_b", "kicks_a", "kicks_b", "caught_a", "caught_b", "cycles")


def policy_label(policy: str) -> str:
    """A short name for reports: the kind and the model file's name (``paper:mlp.json``), options kept."""
    text = policy.strip()
    head, sep, query = text.partition("?")
    kind, colon, path = head.partition(":")
    label = f"{kind}:{PurePath(path).name}" if colon else kind
    return f"{label}?{query}" if sep else label


def run_experiment(
    a: str,
    b: str,
    *,
    team: str = "mid",
    matches: int = 100,
    profile: str = "v19",
    workers: int | None = None,
    seed: int = 0,
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
) -> pd.DataFrame:
    """Play ``matches`` matches (even: seed pairs with sides swapped) of policy ``a`` vs ``b``.

    Both teams play preset ``team``; ``workers`` threads (default: every core);
    ``seed`` is the base seed of :func:`goalmine.experiment.paired_seeds`;
    ``progress(done, total)`` is called after each match; ``cycles`` shortens
    normal time (tests). Raises :class:`~goalmine.errors.ParamError` for a bad
    policy (``kind="invalid_policy"``, naming the model file and the problem),
    preset, profile or match count.
    """
    schedule = paired_seeds(matches, seed)
    n_workers = default_workers() if workers is None else workers
    raw = _core.play_experiment(a, b, schedule, team=team, profile=profile, workers=n_workers, progress=progress,
                                cycles=cycles)
    frame = pd.DataFrame.from_records(raw, columns=list(ROW_COLUMNS))
    for column in _INT_COLUMNS:
        frame[column] = frame[column].astype(np.int64)
    for column in ("penalties_a", "penalties_b"):
        frame[column] = pd.to_numeric(frame[column], errors="coerce").astype(float)
    frame["finished"] = frame["finished"].astype(bool)
    frame["a_side"] = frame["a_side"].astype(str)
    return frame


def run_experiment_server(
    a: str,
    b: str,
    log_dir: Path,
    *,
    server: str = "serve",
    server_cmd: str | None = None,
    team: str = "mid",
    matches: int = 100,
    profile: str = "v19",
    workers: int = 1,
    seed: int = 0,
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
    timeout: float = 600.0,
) -> pd.DataFrame:
    """:func:`run_experiment` through servers: each match of the same paired schedule is played by a server
    process (``goalmine serve`` or ``server_cmd``) and two ``goalmine team connect`` processes, its logs in
    ``log_dir/match-NNNN``. Kicks are the teams' own shot intents (their reports), goals the game log's score,
    catches the mined shots caught by the opposing goalie; ``status``/``detail`` say how each match ended
    (``finished`` is true only for ``ok``)."""
    from goalmine import net

    schedule = paired_seeds(matches, seed)
    names = {"a": f"{team[:12]}-a", "b": f"{team[:12]}-b"}
    specs = []
    for i, (_pair, match_seed, a_side) in enumerate(schedule):
        order = ("a", "b") if a_side == "l" else ("b", "a")
        pol = {"a": a, "b": b}
        specs.append(net.match_spec(server, server_cmd, team, team, match_seed, log_dir / f"match-{i:04d}",
                                    profile=profile, policies=(pol[order[0]], pol[order[1]]), cycles=cycles,
                                    timeout=timeout, names=(names[order[0]], names[order[1]])))
    rows = net.play_server_matches(specs, workers, progress)
    shots = net.mined_shots(rows)
    records = []
    for (pair, match_seed, a_side), r in zip(schedule, rows):
        a_ix = 0 if a_side == "l" else 1
        score = r.score or [0, 0]
        reports = [net.team_report(r.left_output), net.team_report(r.right_output)]
        kicks = [int(str(rep["shots"])) if rep and "shots" in rep else 0 for rep in reports]
        caught = net._side_counts(shots, r.rcg, "caught")
        records.append({
            "pair": pair, "seed": match_seed, "a_side": a_side, "goals_a": score[a_ix], "goals_b": score[1 - a_ix],
            "kicks_a": kicks[a_ix], "kicks_b": kicks[1 - a_ix], "caught_a": caught[a_ix], "caught_b": caught[1 - a_ix],
            "cycles": r.cycles or 0, "penalties_a": np.nan, "penalties_b": np.nan, "finished": r.ok,
            "status": r.status, "detail": r.detail,
        })
    frame = pd.DataFrame.from_records(records, columns=[*ROW_COLUMNS, "status", "detail"])
    for column in _INT_COLUMNS:
        frame[column] = frame[column].astype(np.int64)
    return frame


def run_and_write(
    a: str,
    b: str,
    out_dir: str | PathLike[str],
    *,
    team: str = "mid",
    matches: int = 100,
    profile: str = "v19",
    workers: int | None = None,
    seed: int = 0,
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
    server: str = "inproc",
    server_cmd: str | None = None,
    timeout: float = 600.0,
) -> tuple[pd.DataFrame, dict[str, Any]]:
    """:func:`run_experiment` (or :func:`run_experiment_server` when ``server`` is not ``inproc`` or a
    ``server_cmd`` is given, logs under ``out_dir/logs``), then :func:`goalmine.experiment.write_results` into
    ``out_dir`` (``table.md``, ``results.json``, ``matches.parquet``); returns the rows and the results."""
    if server != "inproc" or server_cmd is not None:
        rows = run_experiment_server(a, b, Path(out_dir) / "logs", server=server, server_cmd=server_cmd, team=team,
                                     matches=matches, profile=profile, workers=workers or 1, seed=seed,
                                     progress=progress, cycles=cycles, timeout=timeout)
    else:
        rows = run_experiment(a, b, team=team, matches=matches, profile=profile, workers=workers, seed=seed,
                              progress=progress, cycles=cycles)
    if "status" in rows.columns:
        failed = rows[rows.status != "ok"]
        if len(failed) == len(rows):
            first = failed.iloc[0]
            raise NetError(f"no match through the server ended well; the first: {first.status}: {first.detail}",
                           kind="server_matches_failed")
        # Table 2 and the tests count the matches that were played to the end.
        rows = rows[rows.status == "ok"].reset_index(drop=True)
    seeds_info: dict[str, Any] = {
        "base_seed": seed, "schedule": "goalmine.experiment.paired_seeds", "team": team, "profile": profile,
        "a": a, "b": b, "cycles": cycles, "server": server_cmd or server,
    }
    results = write_results(rows, out_dir, policy_label(a), policy_label(b), seeds_info)
    return rows, results
