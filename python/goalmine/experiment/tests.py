"""Two-sided tests of an experiment, each with a one-line reading (see :mod:`goalmine.experiment`
for why the seed-pair Wilcoxon test and the pair bootstrap lead): on totals, the pooled
two-proportion z-test, the exact conditional Poisson rate test and the sign test; on the
per-match rows, the Wilcoxon signed-rank tests and the cluster bootstrap of effectiveness."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from goalmine.errors import ParamError
from goalmine.experiment.intervals import Interval, check_level, scipy_stats, t_interval
from goalmine.experiment.table import PAPER_TABLE2, table2, validate_matches

__all__ = ["ALPHA", "GOALS_HEADLINE_TEST", "SignificanceTest", "clip_p", "effectiveness_cluster_bootstrap", "effectiveness_two_proportion",
           "format_p", "goals_poisson_rate_ratio", "goals_wilcoxon", "goals_wilcoxon_pairs", "paper_totals_tests",
           "run_tests", "wins_sign_test"]

GOALS_HEADLINE_TEST = "goals_wilcoxon_pairs"
"""The goals test the verdict leads with: paired, one observation per seed pair (the
design's independent unit), no Poisson assumption."""

ALPHA = 0.05
"""Significance level of the verdict (two-sided tests, 95% intervals)."""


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


_FEW_CLUSTERS = 10  # below this many seed pairs a bootstrap interval is a rough guide at best


def _pair_totals(rows: pd.DataFrame) -> NDArray[np.int64]:
    """Per seed pair: goals_a, kicks_a, goals_b, kicks_b summed over its matches (shape (pairs, 4))."""
    grouped = rows.groupby("pair", sort=True)[["goals_a", "kicks_a", "goals_b", "kicks_b"]].sum()
    return np.asarray(grouped.to_numpy(), dtype=np.int64)


def effectiveness_cluster_bootstrap(
    rows: pd.DataFrame,
    *,
    n_resamples: int = 10_000,
    seed: int = 0,
    level: float = 0.95,
    a_name: str = "A",
    b_name: str = "B",
) -> SignificanceTest:
    """Bootstrap of the effectiveness difference A - B that resamples whole seed pairs.

    Kicks in one match (and the two matches of one seed) are not independent, so
    the unit resampled is the seed pair, the design's unit: each resample draws
    pairs with replacement and recomputes ``sum(goals_a)/sum(kicks_a) -
    sum(goals_b)/sum(kicks_b)``. ``details["ci"]`` is the percentile interval; the
    p-value inverts it (``2 min(P*(d <= 0), P*(d >= 0))``, floored at ``1/resamples``
    and so approximate). Resamples where a side has no kicks are dropped (counted
    in ``details``). Deterministic for ``seed``.
    """
    check_level(level)
    rows = validate_matches(rows)
    name = "effectiveness_cluster_bootstrap"
    method = (
        f"percentile bootstrap of the effectiveness difference, {n_resamples} resamples "
        f"of seed pairs (clusters), seed {seed}"
    )
    if n_resamples < 100:
        raise ParamError(f"n_resamples must be >= 100, got {n_resamples}", kind="invalid_resamples")
    totals = _pair_totals(rows)
    if len(totals) < 2:
        return SignificanceTest(name, None, None, "Not applicable: one seed pair only, nothing to resample.", method)
    g_a, k_a, g_b, k_b = (int(v) for v in totals.sum(axis=0))
    if k_a == 0 or k_b == 0:
        who = " and ".join(n for n, k in ((a_name, k_a), (b_name, k_b)) if k == 0)
        return SignificanceTest(name, None, None, f"Not applicable: {who} made no kicks to goal.", method)
    observed = g_a / k_a - g_b / k_b
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, len(totals), size=(n_resamples, len(totals)))
    sums = totals[picks].sum(axis=1)  # (n_resamples, 4)
    usable = (sums[:, 1] > 0) & (sums[:, 3] > 0)
    sums = sums[usable].astype(float)
    details: dict[str, Any] = {
        "difference": observed,
        "clusters": len(totals),
        "resamples_used": int(usable.sum()),
        "resamples_dropped": int((~usable).sum()),
    }
    if len(sums) < 100:
        return SignificanceTest(
            name, observed, None, "Not applicable: too few resamples with kicks on both sides.", method, details
        )
    diffs = sums[:, 0] / sums[:, 1] - sums[:, 2] / sums[:, 3]
    low, high = (float(v) for v in np.quantile(diffs, [0.5 - level / 2.0, 0.5 + level / 2.0]))
    details["ci"] = Interval(observed, low, high, level, "cluster_bootstrap_percentile")
    # Two-sided p by inverting the percentile interval; all-zero differences give 2 -> 1.
    tail = min(float(np.mean(diffs <= 0.0)), float(np.mean(diffs >= 0.0)))
    p = clip_p(max(2.0 * tail, 1.0 / len(diffs)))
    interval = f"{level:.0%} CI [{low:+.3f}, {high:+.3f}]"
    if len(totals) < _FEW_CLUSTERS:
        interval += f", only {len(totals)} seed pairs: rough"
    if low > 0.0 or high < 0.0:
        higher = a_name if observed > 0 else b_name
        reading = (
            f"{higher} is more effective even with kicks clustered by match: difference {observed:+.3f}, {interval}."
        )
    else:
        reading = (
            f"No significant difference in effectiveness once kicks are clustered by match: "
            f"{observed:+.3f}, {interval}."
        )
    return SignificanceTest(name, observed, p, reading, method, details)


def _signed_rank(
    diff: NDArray[np.float64], name: str, method: str, unit: str, mean_a: float, mean_b: float,
    a_name: str, b_name: str,
) -> SignificanceTest:
    """Wilcoxon signed-rank on ``diff`` (one value per ``unit``); details carry W+ and W-."""
    nonzero = diff[diff != 0.0]
    details: dict[str, Any] = {
        "mean_difference": float(diff.mean()),
        "mean_difference_ci": t_interval(diff),
        f"{unit}_a_more": int((diff > 0).sum()),
        f"{unit}_b_more": int((diff < 0).sum()),
        f"{unit}_level": int((diff == 0).sum()),
    }
    if len(nonzero) == 0:
        level = "match" if unit == "matches" else "seed pair"
        return SignificanceTest(
            name, 0.0, 1.0, f"Both teams scored the same number of goals in every {level}: no difference.", method,
            details,
        )
    ranks = scipy_stats.rankdata(np.abs(nonzero))
    details["w_plus"] = float(ranks[nonzero > 0].sum())
    details["w_minus"] = float(ranks[nonzero < 0].sum())
    # Said explicitly rather than left to scipy's "auto", whose rule changed across versions.
    ties = len(np.unique(np.abs(nonzero))) < len(nonzero)
    details["p_method"] = "exact" if not ties and len(nonzero) <= 50 else "normal approximation, tie-corrected"
    result = scipy_stats.wilcoxon(
        nonzero,
        zero_method="wilcox",
        alternative="two-sided",
        method="approx" if ties or len(nonzero) > 50 else "exact",
    )
    statistic, p = float(result.statistic), clip_p(float(result.pvalue))
    if p < ALPHA:
        higher, lower = (a_name, b_name) if details["w_plus"] > details["w_minus"] else (b_name, a_name)
        reading = (
            f"{higher} scores significantly more goals per match than {lower} "
            f"({mean_a:.2f} vs {mean_b:.2f}, {format_p(p)})."
        )
    else:
        reading = f"No significant difference in goals per match ({mean_a:.2f} vs {mean_b:.2f}, {format_p(p)})."
    return SignificanceTest(name, statistic, p, reading, method, details)


def goals_wilcoxon(rows: pd.DataFrame, *, a_name: str = "A", b_name: str = "B") -> SignificanceTest:
    """Wilcoxon signed-rank test on the per-match goal differences ``goals_a - goals_b``.

    It treats the matches as independent, which the two matches of a seed pair are
    not (they share the world seed): :func:`goals_wilcoxon_pairs` is the headline
    test; this one is kept for comparison. Zero differences (level matches) are
    dropped (Wilcoxon's convention); with ties scipy uses the normal approximation
    with tie correction, without ties and at most 50 non-zero differences the exact
    distribution. The statistic is scipy's, the smaller of the signed-rank sums W+
    and W-. ``details``: ``matches_a_more``, ``matches_b_more``, ``matches_level``.
    """
    rows = validate_matches(rows)
    method = (
        "Wilcoxon signed-rank on per-match goal differences A - B "
        "(zeros dropped; exact without ties, else normal approx.)"
    )
    diff = (rows["goals_a"] - rows["goals_b"]).to_numpy(dtype=float)
    return _signed_rank(diff, "goals_wilcoxon", method, "matches", float(rows["goals_a"].mean()),
                        float(rows["goals_b"].mean()), a_name, b_name)


def goals_wilcoxon_pairs(rows: pd.DataFrame, *, a_name: str = "A", b_name: str = "B") -> SignificanceTest:
    """Wilcoxon signed-rank test on the per-seed-pair sums of ``goals_a - goals_b`` (the headline).

    Both matches of a pair are played in the same world (same seed, sides swapped),
    so whatever that world does to the two policies it does twice: the pair, not
    the match, is the independent unit. Summing the pair's two differences also
    cancels the side advantage. A pair with only one match played contributes that
    match's difference. Zeros are dropped, exact or tie-corrected normal p-value as
    in :func:`goals_wilcoxon`; ``details``: ``pairs_a_more``, ``pairs_b_more``,
    ``pairs_level``, ``w_plus``, ``w_minus``, ``mean_difference`` (per pair).
    """
    rows = validate_matches(rows)
    method = (
        "Wilcoxon signed-rank on per-seed-pair sums of goal differences A - B, one value per pair "
        "(zeros dropped; exact without ties, else normal approx.)"
    )
    per_pair = (rows["goals_a"] - rows["goals_b"]).groupby(rows["pair"], sort=True).sum()
    diff = per_pair.to_numpy(dtype=float)
    return _signed_rank(diff, "goals_wilcoxon_pairs", method, "pairs", float(rows["goals_a"].mean()),
                        float(rows["goals_b"].mean()), a_name, b_name)


def run_tests(
    rows: pd.DataFrame,
    *,
    a_name: str = "A",
    b_name: str = "B",
    bootstrap_resamples: int = 10_000,
    bootstrap_seed: int = 0,
) -> dict[str, SignificanceTest]:
    """Every test on the match rows, by name (the keys of ``results.json``'s ``tests``)."""
    rows = validate_matches(rows)
    table = table2(rows, a_name, b_name)
    return {
        "effectiveness_two_proportion": effectiveness_two_proportion(
            table.a.goals, table.a.kicks, table.b.goals, table.b.kicks, a_name=a_name, b_name=b_name
        ),
        "effectiveness_cluster_bootstrap": effectiveness_cluster_bootstrap(
            rows, n_resamples=bootstrap_resamples, seed=bootstrap_seed, a_name=a_name, b_name=b_name
        ),
        "goals_wilcoxon": goals_wilcoxon(rows, a_name=a_name, b_name=b_name),
        "goals_wilcoxon_pairs": goals_wilcoxon_pairs(rows, a_name=a_name, b_name=b_name),
        "goals_poisson_rate_ratio": goals_poisson_rate_ratio(
            table.a.goals, table.b.goals, a_name=a_name, b_name=b_name
        ),
        "wins_sign_test": wins_sign_test(table.a.wins, table.a.losses, a_name=a_name, b_name=b_name),
    }


def paper_totals_tests() -> dict[str, SignificanceTest]:
    """The tests that need only totals, applied to the paper's own Table 2 (it gave none)."""
    a, b = PAPER_TABLE2.a, PAPER_TABLE2.b
    a_name, b_name = "the neural solution", "LDA"
    return {
        "effectiveness_two_proportion": effectiveness_two_proportion(
            a.goals, a.kicks, b.goals, b.kicks, a_name=a_name, b_name=b_name
        ),
        "goals_poisson_rate_ratio": goals_poisson_rate_ratio(a.goals, b.goals, a_name=a_name, b_name=b_name),
        "wins_sign_test": wins_sign_test(a.wins, a.losses, a_name=a_name, b_name=b_name),
    }
