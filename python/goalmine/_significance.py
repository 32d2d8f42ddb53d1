"""Confidence intervals and two-sided tests on counts, used by :mod:`goalmine.experiment`.

Pure functions of totals (goals, kicks, wins): Wilson and Student-t intervals,
the pooled two-proportion z-test, the exact conditional Poisson rate test and the
sign test. Each test returns a :class:`SignificanceTest` with a one-line reading.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from goalmine.errors import ParamError

# scipy ships no type information; binding the module as Any keeps `mypy --strict`
# independent of whether pyproject lists scipy under ignore_missing_imports. Every
# call goes through a small typed function here.
scipy_stats: Any = importlib.import_module("scipy.stats")

ALPHA = 0.05
"""Significance level of the verdict (two-sided tests, 95% intervals)."""

# --------------------------------------------------------------------------- intervals


@dataclass(frozen=True)
class Interval:
    """A confidence interval ``[low, high]`` at ``level`` around ``estimate``, by ``method``."""

    estimate: float
    low: float
    high: float
    level: float
    method: str


def _z(level: float) -> float:
    return float(scipy_stats.norm.ppf(0.5 + level / 2.0))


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


# --------------------------------------------------------------------------- tests


@dataclass(frozen=True)
class SignificanceTest:
    """One two-sided test: ``statistic`` and ``p_value`` (``None`` when the test does not
    apply, the reason then being in ``reading``), a one-line plain-English ``reading``,
    the ``method`` and its assumptions, and test-specific ``details`` (effect, interval, n)."""

    name: str
    statistic: float | None
    p_value: float | None
    reading: str
    method: str
    details: dict[str, Any] = field(default_factory=dict)

    @property
    def significant(self) -> bool:
        """``p_value < ALPHA``."""
        return self.p_value is not None and self.p_value < ALPHA

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def format_p(p: float | None) -> str:
    if p is None:
        return "p n/a"
    if p < 0.001:
        return f"p = {p:.1e}"
    return f"p = {p:.3f}"


def clip_p(p: float) -> float:
    return min(1.0, max(0.0, float(p)))


def effectiveness_two_proportion(
    goals_a: int, kicks_a: int, goals_b: int, kicks_b: int, *, a_name: str = "A", b_name: str = "B"
) -> SignificanceTest:
    """Pooled two-proportion z-test of effectiveness (goals / kicks), A vs B.

    ``z = (p_a - p_b) / sqrt(p (1 - p) (1/k_a + 1/k_b))`` with the pooled
    ``p = (g_a + g_b) / (k_a + k_b)``. It treats every kick as an independent
    Bernoulli trial; kicks in one match share its situation, so its p-value is
    optimistic (see :func:`effectiveness_cluster_bootstrap`).
    """
    method = "pooled two-proportion z-test; assumes kicks are independent trials (they are clustered by match)"
    name = "effectiveness_two_proportion"
    if kicks_a == 0 or kicks_b == 0:
        who = " and ".join(n for n, k in ((a_name, kicks_a), (b_name, kicks_b)) if k == 0)
        return SignificanceTest(name, None, None, f"Not applicable: {who} made no kicks to goal.", method)
    if goals_a > kicks_a or goals_b > kicks_b:
        return SignificanceTest(
            name, None, None, "Not applicable: a team scored more goals than it made kicks to goal.", method
        )
    p_a, p_b = goals_a / kicks_a, goals_b / kicks_b
    pooled = (goals_a + goals_b) / (kicks_a + kicks_b)
    se = math.sqrt(pooled * (1.0 - pooled) * (1.0 / kicks_a + 1.0 / kicks_b))
    details = {"difference": p_a - p_b, "effectiveness_a": p_a, "effectiveness_b": p_b}
    if se == 0.0:  # pooled 0 or 1: both sides scored with none or all of their kicks
        return SignificanceTest(
            name, 0.0, 1.0, f"Both converted {p_a:.0%} of their kicks: no difference to test.", method, details
        )
    z = (p_a - p_b) / se
    p = clip_p(2.0 * float(scipy_stats.norm.sf(abs(z))))
    higher, lower = (a_name, b_name) if p_a >= p_b else (b_name, a_name)
    if p < ALPHA:
        reading = (
            f"{higher} converts kicks to goal significantly more often than {lower} "
            f"({p_a:.3f} vs {p_b:.3f}, {format_p(p)}), if kicks were independent."
        )
    else:
        reading = f"No significant difference in effectiveness ({p_a:.3f} vs {p_b:.3f}, {format_p(p)})."
    return SignificanceTest(name, z, p, reading, method, details)


def goals_poisson_rate_ratio(
    goals_a: int, goals_b: int, *, level: float = 0.95, a_name: str = "A", b_name: str = "B"
) -> SignificanceTest:
    """Exact conditional test that two Poisson goal rates are equal (equal exposure).

    Both teams play the same matches, so under equal rates ``goals_a`` given
    ``goals_a + goals_b = N`` is Binomial(N, 1/2): the test is an exact binomial
    test. The rate ratio ``goals_a / goals_b`` gets the exact interval
    ``p/(1-p)`` of the Clopper-Pearson interval of ``p``. Assumes goals are
    Poisson (independent, constant rate); the statistic is ``goals_a``.
    """
    check_level(level)
    name = "goals_poisson_rate_ratio"
    method = (
        "exact conditional Poisson rate test: binomial test of goals A given the total, p = 1/2 (assumes Poisson goals)"
    )
    total = goals_a + goals_b
    if goals_a < 0 or goals_b < 0:
        raise ParamError(f"goal counts must be non-negative, got {goals_a}, {goals_b}", kind="invalid_counts")
    if total == 0:
        return SignificanceTest(
            name, 0.0, 1.0, "No goals were scored by either team: no difference.", method, {"total_goals": 0}
        )
    result = scipy_stats.binomtest(goals_a, total, 0.5, alternative="two-sided")
    ci = result.proportion_ci(confidence_level=level, method="exact")
    low_p, high_p = float(ci.low), float(ci.high)
    ratio = goals_a / goals_b if goals_b > 0 else None  # None: infinite (B never scored)
    details: dict[str, Any] = {
        "total_goals": total,
        "rate_ratio": ratio,
        "rate_ratio_ci": Interval(
            ratio if ratio is not None else math.inf,
            low_p / (1.0 - low_p),
            high_p / (1.0 - high_p) if high_p < 1.0 else math.inf,
            level,
            "clopper_pearson_conditional",
        ),
    }
    p = clip_p(float(result.pvalue))
    shown = f"{ratio:.2f}" if ratio is not None else "infinite"
    if p < ALPHA:
        higher, lower = (a_name, b_name) if goals_a > goals_b else (b_name, a_name)
        reading = (
            f"{higher} scores at a significantly higher rate than {lower} "
            f"({goals_a} vs {goals_b} goals, rate ratio {shown}, {format_p(p)})."
        )
    else:
        reading = (
            f"No significant difference in goal rates ({goals_a} vs {goals_b} goals, "
            f"rate ratio {shown}, {format_p(p)})."
        )
    return SignificanceTest(name, float(goals_a), p, reading, method, details)


def wins_sign_test(wins: int, losses: int, *, a_name: str = "A", b_name: str = "B") -> SignificanceTest:
    """Sign test of A's wins against its losses (draws excluded): binomial(wins + losses, 1/2).

    The statistic is ``wins``.
    """
    name = "wins_sign_test"
    method = "sign test: exact binomial test of wins among decisive matches, p = 1/2 (draws excluded)"
    if wins < 0 or losses < 0:
        raise ParamError(f"win/loss counts must be non-negative, got {wins}, {losses}", kind="invalid_counts")
    decisive = wins + losses
    details: dict[str, Any] = {"decisive": decisive, "win_share": wins / decisive if decisive else None}
    if decisive == 0:
        return SignificanceTest(name, 0.0, 1.0, "Every match was drawn: no difference in wins.", method, details)
    p = clip_p(float(scipy_stats.binomtest(wins, decisive, 0.5, alternative="two-sided").pvalue))
    if p < ALPHA:
        more, fewer = (a_name, b_name) if wins > losses else (b_name, a_name)
        reading = (
            f"{more} wins significantly more often than {fewer} "
            f"({wins} wins vs {losses} losses for {a_name}, {format_p(p)})."
        )
    else:
        reading = f"No significant difference in wins ({wins} wins vs {losses} losses for {a_name}, {format_p(p)})."
    return SignificanceTest(name, float(wins), p, reading, method, details)
