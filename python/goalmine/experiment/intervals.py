"""Confidence intervals: Wilson's for proportions (scipy's), Student-t for means, and the
95% intervals of an experiment's per-side quantities."""

from __future__ import annotations

import importlib
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from goalmine.errors import ParamError
from goalmine.experiment.table import table2, validate_matches

__all__ = ["Interval", "check_level", "confidence_intervals", "t_interval", "wilson_interval"]

# scipy ships no type information; binding the module as Any keeps `mypy --strict`
# independent of whether pyproject lists scipy under ignore_missing_imports. Every
# call goes through a small typed function here.
scipy_stats: Any = importlib.import_module("scipy.stats")


@dataclass(frozen=True)
class Interval:
    """A confidence interval ``[low, high]`` at ``level`` around ``estimate``, by ``method``."""

    estimate: float
    low: float
    high: float
    level: float
    method: str


def check_level(level: float) -> None:
    if not 0.0 < level < 1.0:
        raise ParamError(f"confidence level must be in (0, 1), got {level!r}", kind="invalid_level", loc=("level",))


def wilson_interval(successes: int, trials: int, level: float = 0.95) -> Interval | None:
    """Wilson's score interval for a binomial proportion; ``None`` when ``trials == 0``.

    ``(p + z²/2n ± z sqrt(p(1-p)/n + z²/4n²)) / (1 + z²/n)`` (Wilson 1927;
    Newcombe 1998, method 3). Unlike the Wald interval it stays inside [0, 1]
    and keeps its coverage near 0 and 1 (few goals, few kicks).
    """
    check_level(level)
    if trials < 0 or successes < 0 or successes > trials:
        raise ParamError(
            f"a proportion needs 0 <= successes <= trials, got {successes} of {trials}", kind="invalid_proportion"
        )
    if trials == 0:
        return None
    ci = scipy_stats.binomtest(successes, trials).proportion_ci(confidence_level=level, method="wilson")
    return Interval(successes / trials, float(ci.low), float(ci.high), level, "wilson")


def t_interval(
    values: NDArray[Any] | Sequence[float], level: float = 0.95, *, lower_bound: float | None = None
) -> Interval | None:
    """Student-t interval for a mean, ``mean ± t(n-1) s / sqrt(n)``; ``None`` with fewer than two values.

    ``lower_bound`` cuts the interval where the mean cannot go (0 for counts).
    """
    check_level(level)
    data = np.asarray(values, dtype=float)
    if len(data) < 2:
        return None
    mean = float(data.mean())
    half = float(scipy_stats.t.ppf(0.5 + level / 2.0, len(data) - 1)) * float(data.std(ddof=1)) / math.sqrt(len(data))
    low = mean - half if lower_bound is None else max(lower_bound, mean - half)
    return Interval(mean, low, mean + half, level, "student_t")


def _proportion_interval(successes: int, trials: int, level: float) -> Interval | None:
    # Effectiveness can exceed 1 if a team scores goals that were not kicks to goal
    # (deflections, own goals): it is then no proportion and has no Wilson interval.
    return wilson_interval(successes, trials, level) if successes <= trials else None


def confidence_intervals(rows: pd.DataFrame, level: float = 0.95) -> dict[str, dict[str, Interval | None]]:
    """Per side (``"a"``, ``"b"``): intervals for ``goals_per_match`` and ``kicks_per_match``
    (Student-t, cut at 0 since counts are non-negative), ``effectiveness`` and ``win_rate``
    (Wilson; wins / matches). Effectiveness has none without kicks or with more goals than kicks."""
    rows = validate_matches(rows)
    table = table2(rows)
    out: dict[str, dict[str, Interval | None]] = {}
    for side, summary in (("a", table.a), ("b", table.b)):
        out[side] = {
            "goals_per_match": t_interval(rows[f"goals_{side}"].to_numpy(), level, lower_bound=0.0),
            "kicks_per_match": t_interval(rows[f"kicks_{side}"].to_numpy(), level, lower_bound=0.0),
            "effectiveness": _proportion_interval(summary.goals, summary.kicks, level),
            "win_rate": wilson_interval(summary.wins, table.matches, level),
        }
    return out
