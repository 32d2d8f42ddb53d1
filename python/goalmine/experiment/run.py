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
from pathlib import PurePath
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core
from goalmine.experiment.results import write_results
from goalmine.experiment.schedule import paired_seeds
from goalmine.play import default_workers

__all__ = ["ROW_COLUMNS", "policy_label", "run_experiment", "run_and_write"]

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
) -> tuple[pd.DataFrame, dict[str, Any]]:
    """:func:`run_experiment`, then :func:`goalmine.experiment.write_results` into ``out_dir``
    (``table.md``, ``results.json``, ``matches.parquet``); returns the rows and the results."""
    rows = run_experiment(a, b, team=team, matches=matches, profile=profile, workers=workers, seed=seed,
                          progress=progress, cycles=cycles)
    seeds_info: dict[str, Any] = {
        "base_seed": seed, "schedule": "goalmine.experiment.paired_seeds", "team": team, "profile": profile,
        "a": a, "b": b, "cycles": cycles,
    }
    results = write_results(rows, out_dir, policy_label(a), policy_label(b), seeds_info)
    return rows, results
