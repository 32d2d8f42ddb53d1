"""goalmine.experiment: Table 2 and its statistics, checked against hand-computed values,
textbook intervals, scipy, and the paper's own Table 2 fed back in."""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from goalmine import experiment as ex
from goalmine.errors import ParamError

pytestmark = pytest.mark.filterwarnings("error")  # no NaN/overflow/scipy warnings anywhere


def frame(matches: list[tuple[int, int, int, int]], seed0: int = 100) -> pd.DataFrame:
    """Rows from (goals_a, goals_b, kicks_a, kicks_b) in schedule order (pair i = rows 2i, 2i+1)."""
    rows = [
        {
            "pair": i // 2,
            "seed": seed0 + i // 2,
            "a_side": "lr"[i % 2],
            "goals_a": ga,
            "goals_b": gb,
            "kicks_a": ka,
            "kicks_b": kb,
        }
        for i, (ga, gb, ka, kb) in enumerate(matches)
    ]
    return pd.DataFrame(rows)


# Four matches whose Table 2 is worked out by hand below.
FOUR = frame([(2, 0, 4, 1), (1, 1, 3, 2), (0, 1, 2, 3), (3, 1, 5, 3)])


def test_table2_four_matches_by_hand() -> None:
    t = ex.table2(FOUR, "mlp", "lda")
    assert t.matches == 4
    # A kicks 4,3,2,5: total 14, mean 3.5, deviations ±0.5, ±1.5 -> s² = 5/3
    assert (t.a.kicks, t.a.kicks_mean) == (14, 3.5)
    assert t.a.kicks_std == pytest.approx(math.sqrt(5 / 3))
    # A goals 2,1,0,3: total 6, mean 1.5, same deviations
    assert (t.a.goals, t.a.goals_mean) == (6, 1.5)
    assert t.a.goals_std == pytest.approx(math.sqrt(5 / 3))
    # B kicks 1,2,3,3: mean 2.25, squared deviations 1.5625+0.0625+0.5625+0.5625 = 2.75
    assert (t.b.kicks, t.b.kicks_mean) == (9, 2.25)
    assert t.b.kicks_std == pytest.approx(math.sqrt(2.75 / 3))
    # B goals 0,1,1,1: mean 0.75, squared deviations 0.5625 + 3 x 0.0625 = 0.75 -> s = 0.5
    assert (t.b.goals, t.b.goals_mean, t.b.goals_std) == (3, 0.75, pytest.approx(0.5))
    assert t.a.effectiveness == pytest.approx(6 / 14)
    assert t.b.effectiveness == pytest.approx(3 / 9)
    # 2-0 win, 1-1 draw, 0-1 loss, 3-1 win
    assert (t.a.wins, t.a.losses, t.a.draws) == (2, 1, 1)
    assert (t.b.wins, t.b.losses, t.b.draws) == (1, 2, 1)
    assert (t.a.name, t.b.name) == ("mlp", "lda")


def test_render_table2_has_the_papers_rows_in_order() -> None:
    md = ex.render_table2(ex.table2(FOUR, "mlp", "lda"), ex.PAPER_TABLE2)
    labels = [line.split("|")[1].strip() for line in md.splitlines()[2:]]
    assert labels == [
        "Kicks to goal",
        "Kicks (average per game)",
        "Kicks (standard deviation)",
        "Goals Scored",
        "Goals Scored (average per game)",
        "Goals Scored (standard deviation)",
        "Effectiveness",
        "Wins",
        "Losses",
        "Draws",
        "Matches",
    ]
    assert "| Effectiveness | 0.429 | 0.333 | 0.344 | 0.208 |" in md
    assert "| Kicks to goal | 14 | 9 | 279 | 259 |" in md


# ---------------------------------------------------------------- the paper's Table 2 fed back


def paper_like_rows() -> pd.DataFrame:
    """100 matches whose every Table 2 entry, printed as the paper prints it, is the paper's.

    Score lines (50 wins, 24 losses, 26 draws for the neural team A): 0-1 x14, 0-2 x10,
    0-0 x16, 1-1 x10, 1-0 x14, 2-1 x10, 2-0 x26. A's goals are then 24 ones and 36 twos
    (sum 96, sum of squares 168), B's 34 ones and 10 twos (54, 74). Kicks per goal level
    (goals: (base, rows with base + 1)) were solved for the sums and sums of squares the
    paper's means and sample standard deviations imply: A 279 and 1065, B 259 and 917.
    """
    lines = (
        [(0, 1)] * 14 + [(0, 2)] * 10 + [(0, 0)] * 16 + [(1, 1)] * 10 + [(1, 0)] * 14 + [(2, 1)] * 10 + [(2, 0)] * 26
    )
    kicks_rule = {"a": {0: (0, 31), 1: (3, 23), 2: (4, 9)}, "b": {0: (1, 16), 1: (3, 32), 2: (5, 3)}}
    goals = {"a": [ga for ga, _ in lines], "b": [gb for _, gb in lines]}
    kicks: dict[str, list[int]] = {}
    for side in ("a", "b"):
        seen = {0: 0, 1: 0, 2: 0}
        out = []
        for g in goals[side]:
            base, bumped = kicks_rule[side][g]
            out.append(base + (1 if seen[g] < bumped else 0))
            seen[g] += 1
        kicks[side] = out
    return frame([(goals["a"][i], goals["b"][i], kicks["a"][i], kicks["b"][i]) for i in range(100)])


def test_papers_rows_reproduce_the_papers_table2() -> None:
    t = ex.table2(paper_like_rows(), "neural", "lda")
    p = ex.PAPER_TABLE2
    for mine, theirs in ((t.a, p.a), (t.b, p.b)):
        assert (mine.kicks, mine.goals, mine.wins, mine.losses, mine.draws) == (
            theirs.kicks,
            theirs.goals,
            theirs.wins,
            theirs.losses,
            theirs.draws,
        )
        assert round(mine.kicks_mean, 2) == theirs.kicks_mean
        assert round(mine.goals_mean, 2) == theirs.goals_mean
        assert mine.kicks_std is not None and mine.goals_std is not None
        assert round(mine.kicks_std, 3) == theirs.kicks_std
        assert round(mine.goals_std, 3) == theirs.goals_std
        assert mine.effectiveness is not None and round(mine.effectiveness, 3) == theirs.effectiveness
    # the paper's percentages are its own totals divided: 96/279 and 54/259
    assert round(96 / 279, 3) == p.a.effectiveness and round(54 / 259, 3) == p.b.effectiveness


@pytest.mark.parametrize(
    ("total", "n", "std"), [(279, 100, 1.701), (259, 100, 1.577), (96, 100, 0.875), (54, 100, 0.673)]
)
def test_papers_standard_deviations_are_sample_ones(total: int, n: int, std: float) -> None:
    """Counts have an integer sum of squares; only n - 1 in the denominator admits one for
    every standard deviation the paper prints (to 3 decimals), so our convention is the paper's."""

    def integer_sums_of_squares(ddof: int) -> list[int]:
        low = (std - 5e-4) ** 2 * (n - ddof) + total**2 / n
        high = (std + 5e-4) ** 2 * (n - ddof) + total**2 / n
        return list(range(math.ceil(low), math.floor(high) + 1))

    assert integer_sums_of_squares(ddof=0) == []
    assert len(integer_sums_of_squares(ddof=1)) == 1


def test_papers_totals_tested() -> None:
    tests = ex.paper_totals_tests()
    z = tests["effectiveness_two_proportion"]
    pooled = 150 / 538
    z_hand = (96 / 279 - 54 / 259) / math.sqrt(pooled * (1 - pooled) * (1 / 279 + 1 / 259))
    assert z.statistic == pytest.approx(z_hand)
    assert z.p_value == pytest.approx(math.erfc(z_hand / math.sqrt(2)))
    assert tests["wins_sign_test"].p_value == pytest.approx(stats.binomtest(50, 74, 0.5).pvalue)
    assert tests["goals_poisson_rate_ratio"].p_value == pytest.approx(stats.binomtest(96, 150, 0.5).pvalue)
    assert all(t.significant for t in tests.values())


def test_papers_rows_through_every_test_and_the_verdict() -> None:
    rows = paper_like_rows()
    tests = ex.run_tests(rows, a_name="neural", b_name="lda", bootstrap_resamples=2000)
    assert set(tests) == {
        "effectiveness_two_proportion",
        "effectiveness_cluster_bootstrap",
        "goals_wilcoxon",
        "goals_wilcoxon_pairs",
        "goals_poisson_rate_ratio",
        "wins_sign_test",
    }
    assert all(t.significant for t in tests.values())
    ci = tests["effectiveness_cluster_bootstrap"].details["ci"]
    assert ci.low > 0 and ci.estimate == pytest.approx(96 / 279 - 54 / 259)
    text = ex.verdict(ex.table2(rows, "neural", "lda"), tests)
    assert "neural scores significantly more per match" in text
    assert "no significant difference" not in text.lower()


# ---------------------------------------------------------------- intervals


@pytest.mark.parametrize(
    ("successes", "trials", "low", "high"),
    # Newcombe (1998), "Two-sided confidence intervals for the single proportion", Stat. Med. 17:857-872,
    # Table II, method 3 (Wilson score, no continuity correction).
    [(81, 263, 0.2553, 0.3662), (15, 148, 0.0624, 0.1605), (0, 20, 0.0, 0.1611), (1, 29, 0.0061, 0.1718)],
)
def test_wilson_interval_matches_newcombe(successes: int, trials: int, low: float, high: float) -> None:
    interval = ex.wilson_interval(successes, trials)
    assert interval is not None
    assert (round(interval.low, 4), round(interval.high, 4)) == (low, high)
    assert interval.estimate == successes / trials and interval.method == "wilson"


def test_wilson_interval_edges() -> None:
    assert ex.wilson_interval(0, 0) is None
    full = ex.wilson_interval(20, 20)
    assert full is not None and full.high == 1.0 and full.low == pytest.approx(1 - 0.1611, abs=1e-4)
    with pytest.raises(ParamError):
        ex.wilson_interval(5, 3)
    with pytest.raises(ParamError):
        ex.wilson_interval(1, 3, level=1.5)


def test_t_interval_by_hand() -> None:
    # 1, 2, 3, 4: mean 2.5, s = sqrt(5/3), t(0.975, 3) = 3.182446
    interval = ex.t_interval([1.0, 2.0, 3.0, 4.0])
    assert interval is not None
    half = 3.182446305284263 * math.sqrt(5 / 3) / 2
    assert (interval.low, interval.high) == (pytest.approx(2.5 - half), pytest.approx(2.5 + half))
    assert ex.t_interval([1.0]) is None


def test_confidence_intervals_per_side() -> None:
    ci = ex.confidence_intervals(FOUR)
    assert ci["a"]["effectiveness"] == ex.wilson_interval(6, 14)
    assert ci["b"]["win_rate"] == ex.wilson_interval(1, 4)
    goals_a = ci["a"]["goals_per_match"]
    assert goals_a is not None and goals_a.estimate == 1.5 and goals_a.method == "student_t"


# ---------------------------------------------------------------- tests


def test_two_proportion_z_by_hand() -> None:
    # 30/100 vs 20/100: pooled 0.25, se = sqrt(0.25 * 0.75 * 0.02), z = 0.1 / se = 1.63299
    result = ex.effectiveness_two_proportion(30, 100, 20, 100)
    z = 0.1 / math.sqrt(0.25 * 0.75 * 0.02)
    assert result.statistic == pytest.approx(z)
    assert result.p_value == pytest.approx(0.1024704, abs=1e-6)
    assert not result.significant and result.reading.startswith("No significant difference")
    assert "independent" in result.method


def test_two_proportion_degenerate() -> None:
    none = ex.effectiveness_two_proportion(0, 0, 1, 5, a_name="mlp")
    assert none.p_value is None and none.statistic is None and "mlp made no kicks" in none.reading
    zero = ex.effectiveness_two_proportion(0, 7, 0, 9)
    assert (zero.statistic, zero.p_value) == (0.0, 1.0)
    deflection = ex.effectiveness_two_proportion(3, 2, 1, 4)  # more goals than kicks to goal
    assert deflection.p_value is None and "more goals than" in deflection.reading


def test_sign_test_by_hand_and_against_scipy() -> None:
    # 8 wins, 2 losses: P = 2 (C(10,8) + C(10,9) + C(10,10)) / 2^10 = 112 / 1024
    result = ex.wins_sign_test(8, 2, a_name="mlp", b_name="lda")
    assert result.p_value == pytest.approx(112 / 1024)
    assert result.p_value == pytest.approx(stats.binomtest(8, 10, 0.5).pvalue)
    assert result.statistic == 8.0 and not result.significant
    strong = ex.wins_sign_test(15, 2, a_name="mlp", b_name="lda")
    assert strong.significant and strong.reading.startswith("mlp wins significantly more often than lda")


def test_poisson_rate_ratio_known_case() -> None:
    # 10 vs 2 goals: P = 2 (C(12,10) + C(12,11) + C(12,12)) / 2^12 = 158 / 4096
    result = ex.goals_poisson_rate_ratio(10, 2, a_name="mlp", b_name="lda")
    assert result.p_value == pytest.approx(158 / 4096)
    assert result.details["rate_ratio"] == 5.0
    ci = result.details["rate_ratio_ci"]
    cp = stats.binomtest(10, 12).proportion_ci(method="exact")
    assert (ci.low, ci.high) == (pytest.approx(cp.low / (1 - cp.low)), pytest.approx(cp.high / (1 - cp.high)))
    assert (
        ci.low > 1.0 and result.significant and result.reading.startswith("mlp scores at a significantly higher rate")
    )
    assert ex.goals_poisson_rate_ratio(0, 0).p_value == 1.0
    assert ex.goals_poisson_rate_ratio(3, 0).details["rate_ratio"] is None  # infinite


def test_wilcoxon_exact_by_hand() -> None:
    # differences 1, 2, -3, 4, 5 (no ties): W- = 3; subsets of {1..5} summing to <= 3 are
    # {}, {1}, {2}, {3}, {1,2}: P(W <= 3) = 5/32, two-sided 10/32.
    rows = frame([(1, 0, 1, 1), (2, 0, 2, 1), (0, 3, 1, 3), (4, 0, 4, 1), (5, 0, 5, 1), (0, 0, 1, 1)])
    result = ex.goals_wilcoxon(rows)
    assert result.statistic == 3.0
    assert result.p_value == pytest.approx(10 / 32)
    assert (result.details["w_plus"], result.details["w_minus"]) == (12.0, 3.0)
    assert result.details["matches_level"] == 1 and result.details["p_method"] == "exact"


def test_wilcoxon_four_matches_with_ties() -> None:
    # differences 2, 0, -1, 2: zero dropped, |d| ranks 1 -> 1, 2 and 2 -> 2.5 each
    result = ex.goals_wilcoxon(FOUR)
    assert (result.details["w_plus"], result.details["w_minus"]) == (5.0, 1.0)
    assert result.p_value is not None and 0.0 < result.p_value <= 1.0
    assert result.details["mean_difference"] == 0.75 and result.details["p_method"].startswith("normal")
    # normal approximation by hand: W+ = 5 of n = 3, mean n(n+1)/4 = 3, tie-corrected variance
    # n(n+1)(2n+1)/24 - sum(t^3 - t)/48 = 3.5 - 6/48 = 3.375; two-sided p of z = 2/sqrt(3.375)
    assert result.p_value == pytest.approx(math.erfc(2 / math.sqrt(3.375) / math.sqrt(2)))


def test_wilcoxon_pairs_by_hand() -> None:
    # per-match differences (1, 0), (1, 1), (-1, -2), (3, 1), (2, 3), (1, -1): pair sums 1, 2, -3, 4, 5, 0,
    # the sums of test_wilcoxon_exact_by_hand: W- = 3, exact two-sided p = 10/32, one level pair
    rows = frame([(1, 0, 1, 1), (0, 0, 1, 1), (1, 0, 1, 1), (1, 0, 1, 1), (0, 1, 1, 1), (0, 2, 1, 2),
                  (3, 0, 3, 1), (1, 0, 1, 1), (2, 0, 2, 1), (3, 0, 3, 1), (1, 0, 1, 1), (0, 1, 1, 1)])
    result = ex.goals_wilcoxon_pairs(rows)
    assert result.statistic == 3.0 and result.p_value == pytest.approx(10 / 32)
    assert (result.details["w_plus"], result.details["w_minus"]) == (12.0, 3.0)
    assert (result.details["pairs_a_more"], result.details["pairs_b_more"], result.details["pairs_level"]) == (4, 1, 1)
    assert result.details["p_method"] == "exact" and result.details["mean_difference"] == pytest.approx(9 / 6)
    # the per-match test sees 12 differences instead of 6 pairs, and another p
    assert ex.goals_wilcoxon(rows).p_value != pytest.approx(10 / 32)


def test_pairs_are_the_headline_goals_test(tmp_path: Path) -> None:
    # three pairs where A wins both matches 1-0, two level pairs: 6 per-match wins (W+ = 21 of n = 6, all
    # tied: z = 10.5 / sqrt(22.75 - 210/48), p = 0.014) but only 3 pair wins (z = 3 / sqrt(3.5 - 0.5), p = 0.083)
    rows = frame([(1, 0, 2, 1)] * 6 + [(0, 0, 1, 1)] * 4)
    assert ex.GOALS_HEADLINE_TEST == "goals_wilcoxon_pairs"
    tests = ex.run_tests(rows, a_name="mlp", b_name="lda", bootstrap_resamples=500)
    per_match, pairs = tests["goals_wilcoxon"], tests["goals_wilcoxon_pairs"]
    assert per_match.p_value == pytest.approx(math.erfc(10.5 / math.sqrt(22.75 - 210 / 48) / math.sqrt(2)))
    assert pairs.p_value == pytest.approx(math.erfc(3 / math.sqrt(3.0) / math.sqrt(2)))
    assert per_match.significant and not pairs.significant
    text = ex.verdict(ex.table2(rows, "mlp", "lda"), tests)
    assert "Goals: no significant difference per match (Wilcoxon signed-rank over seed pairs" in text
    assert "The per-match Wilcoxon test, which counts the two matches of a seed pair as independent" in text
    results = ex.write_results(rows, tmp_path, "mlp", "lda", 1, bootstrap_resamples=500)
    assert results["headline"]["goals"] == "goals_wilcoxon_pairs"
    assert {"goals_wilcoxon", "goals_wilcoxon_pairs"} <= set(results["tests"])
    assert "goals_wilcoxon_pairs (headline)" in (tmp_path / "table.md").read_text()


def test_cluster_bootstrap_is_deterministic_and_clusters_by_pair() -> None:
    rows = paper_like_rows()
    first = ex.effectiveness_cluster_bootstrap(rows, n_resamples=1000, seed=3)
    again = ex.effectiveness_cluster_bootstrap(rows, n_resamples=1000, seed=3)
    other = ex.effectiveness_cluster_bootstrap(rows, n_resamples=1000, seed=4)
    assert first == again and first.details["ci"] != other.details["ci"]
    assert first.details["clusters"] == 50 and first.details["resamples_used"] == 1000
    with pytest.raises(ParamError):
        ex.effectiveness_cluster_bootstrap(rows, n_resamples=10)


# ---------------------------------------------------------------- symmetric and degenerate inputs


def mirrored_rows() -> pd.DataFrame:
    """Each pair's second match is its first with the teams' numbers swapped: no difference at all."""
    firsts = [(2, 0, 4, 1), (1, 1, 3, 2), (0, 3, 2, 5), (1, 2, 2, 2), (3, 1, 5, 3), (0, 0, 1, 0)]
    return frame([m for ga, gb, ka, kb in firsts for m in ((ga, gb, ka, kb), (gb, ga, kb, ka))])


def test_symmetric_input_gives_p_one_and_no_difference() -> None:
    rows = mirrored_rows()
    tests = ex.run_tests(rows, a_name="mlp", b_name="lda", bootstrap_resamples=1000)
    for name in ("effectiveness_two_proportion", "goals_wilcoxon", "goals_poisson_rate_ratio", "wins_sign_test"):
        assert tests[name].p_value == pytest.approx(1.0), name
        assert tests[name].reading.startswith("No significant difference"), name
    boot = tests["effectiveness_cluster_bootstrap"]  # every pair is itself symmetric: no spread
    assert (boot.details["ci"].low, boot.details["ci"].high, boot.p_value) == (0.0, 0.0, 1.0)
    text = ex.verdict(ex.table2(rows, "mlp", "lda"), tests)
    assert "no significant difference" in text.lower()
    assert "neither shoot policy is shown to be better" in text


def test_symmetric_across_pairs_bootstrap_straddles_zero() -> None:
    firsts = [(2, 0, 4, 1), (1, 1, 3, 2), (0, 3, 2, 5), (1, 2, 2, 2), (3, 1, 5, 3), (0, 0, 1, 0)]
    rows = frame(firsts + [(gb, ga, kb, ka) for ga, gb, ka, kb in firsts])  # mirrored in other pairs
    boot = ex.effectiveness_cluster_bootstrap(rows, n_resamples=2000)
    assert boot.statistic == 0.0 and boot.details["ci"].low < 0 < boot.details["ci"].high
    assert boot.p_value is not None and boot.p_value > 0.5 and not boot.significant


def test_all_draws_without_kicks(tmp_path: Path) -> None:
    rows = frame([(0, 0, 0, 0)] * 4)
    results = ex.write_results(rows, tmp_path, "paper:mlp", "kok:lda", {"base_seed": 1}, bootstrap_resamples=200)
    assert results["a"]["effectiveness"] is None and results["a"]["draws"] == 4
    tests = results["tests"]
    assert tests["effectiveness_two_proportion"]["p_value"] is None
    assert "no kicks" in tests["effectiveness_two_proportion"]["reading"]
    assert tests["effectiveness_cluster_bootstrap"]["p_value"] is None
    assert tests["wins_sign_test"]["p_value"] == 1.0 and "drawn" in tests["wins_sign_test"]["reading"]
    assert tests["goals_wilcoxon"]["p_value"] == 1.0
    assert tests["goals_poisson_rate_ratio"]["p_value"] == 1.0
    assert "neither shoot policy is shown to be better" in results["verdict"]
    assert "this run does not confirm that advantage" in results["verdict"]
    text = (tmp_path / "results.json").read_text()
    assert "NaN" not in text and "Infinity" not in text
    assert "| Effectiveness | – | – |" in (tmp_path / "table.md").read_text()


def test_single_pair_and_all_draws_with_goals() -> None:
    rows = frame([(1, 1, 2, 3), (2, 2, 2, 2)])
    tests = ex.run_tests(rows, bootstrap_resamples=200)
    assert tests["wins_sign_test"].p_value == 1.0
    assert tests["goals_wilcoxon"].p_value == 1.0 and tests["goals_wilcoxon"].statistic == 0.0
    assert tests["goals_poisson_rate_ratio"].p_value == pytest.approx(1.0)
    boot = tests["effectiveness_cluster_bootstrap"]  # one seed pair: nothing to resample
    assert boot.p_value is None and "one seed pair" in boot.reading
    few = ex.effectiveness_cluster_bootstrap(frame([(1, 0, 2, 2), (0, 0, 1, 3)] * 3), n_resamples=200)
    assert few.details["clusters"] == 3 and "only 3 seed pairs: rough" in few.reading


def test_count_intervals_stop_at_zero() -> None:
    ci = ex.confidence_intervals(frame([(3, 0, 3, 1), (0, 0, 0, 1)]))
    goals_a = ci["a"]["goals_per_match"]
    assert goals_a is not None and goals_a.low == 0.0 and goals_a.high > 3.0
    unclipped = ex.t_interval([3.0, 0.0])
    assert unclipped is not None and unclipped.low < 0.0 and unclipped.high == goals_a.high


# ---------------------------------------------------------------- files and schedule


def test_write_results_files_and_shape(tmp_path: Path) -> None:
    rows = paper_like_rows()
    rows["catches_a"] = 2
    rows["catches_b"] = 3
    rows["penalties"] = 0
    seeds = {"base_seed": 7, "schedule": "paired_seeds"}
    results = ex.write_results(rows, tmp_path / "exp", "paper:mlp", "kok:lda", seeds, bootstrap_resamples=500)
    on_disk = json.loads((tmp_path / "exp" / "results.json").read_text())
    assert on_disk == results
    for side, name in (("a", "paper:mlp"), ("b", "kok:lda")):
        assert {"name", "kicks", "goals", "effectiveness", "wins", "losses", "draws"} <= set(results[side])
        assert results[side]["name"] == name
    assert (results["a"]["kicks"], results["a"]["goals"], results["a"]["wins"]) == (279, 96, 50)
    assert results["a"]["extras"] == {"catches": 200} and results["b"]["extras"] == {"catches": 300}
    assert {"effectiveness_two_proportion", "goals_wilcoxon", "goals_poisson_rate_ratio", "wins_sign_test"} <= set(
        results["tests"]
    )
    for test in results["tests"].values():
        assert {"statistic", "p_value", "reading"} <= set(test)
    assert results["matches"] == 100 and results["seeds"] == seeds and results["complete_pairs"] == 50
    assert results["paper_table2"]["a"]["effectiveness"] == 0.344
    assert "this run confirms its advantage in goals" in results["verdict"]
    table = (tmp_path / "exp" / "table.md").read_text()
    assert "paper: Neural Based Solution" in table and "## Verdict" in table and "(headline)" in table
    assert "| catches | 200 | 300 |" in table and "All 50 seed pairs were played with A on each side." in table
    back = pd.read_parquet(tmp_path / "exp" / "matches.parquet")
    pd.testing.assert_frame_equal(back, ex.validate_matches(rows))


def test_write_results_without_paper_reference(tmp_path: Path) -> None:
    results = ex.write_results(FOUR, tmp_path, "gbt", "paper:mlp", 5, bootstrap_resamples=200)
    assert "paper_table2" not in results
    assert "paper: LDA" not in (tmp_path / "table.md").read_text()
    lopsided = FOUR.assign(a_side="l")
    results = ex.write_results(lopsided, tmp_path, "gbt", "paper:mlp", 5, bootstrap_resamples=200)
    assert (results["complete_pairs"], results["pairs"]) == (0, 2)
    assert "Only 0 of 2 seed pairs" in (tmp_path / "table.md").read_text()
    with pytest.raises(ParamError, match="JSON"):
        ex.write_results(FOUR, tmp_path, "a", "b", {1, 2})


def test_validation_lists_problems() -> None:
    with pytest.raises(ParamError, match="missing columns") as err:
        ex.table2(FOUR.drop(columns=["kicks_b"]))
    assert err.value.kind == "invalid_matches"
    bad = FOUR.copy()
    bad.loc[1, "goals_a"] = -1
    bad.loc[2, "a_side"] = "x"
    with pytest.raises(ParamError) as err:
        ex.table2(bad)
    assert "'goals_a'" in str(err.value) and "'a_side'" in str(err.value)
    with pytest.raises(ParamError, match="no matches"):
        ex.table2(FOUR.iloc[:0])
    fractional = FOUR.astype({"kicks_a": float})
    fractional.loc[0, "kicks_a"] = 1.5
    with pytest.raises(ParamError, match="kicks_a"):
        ex.table2(fractional)


def test_paired_seeds_schedule() -> None:
    schedule = ex.paired_seeds(100, base_seed=7)
    assert len(schedule) == 100
    assert [p for p, _, _ in schedule] == [i // 2 for i in range(100)]
    assert [s for _, _, s in schedule] == ["l", "r"] * 50
    seeds = [seed for _, seed, _ in schedule]
    assert all(seeds[2 * i] == seeds[2 * i + 1] for i in range(50))
    assert len(set(seeds)) == 50 and all(0 <= s < 2**63 for s in seeds)
    assert ex.paired_seeds(100, 7) == schedule
    assert not set(seeds) & {seed for _, seed, _ in ex.paired_seeds(100, 8)}
    # Pair 0 of base seed 0 has seed splitmix64(0) (SplitMix64's published first output for state 0,
    # 0xE220A8397B1DCDAF) without its top bit.
    assert ex.paired_seeds(2, 0)[0][1] == 0xE220A8397B1DCDAF & (2**63 - 1)
    for bad in (0, 3, -2):
        with pytest.raises(ParamError, match="even"):
            ex.paired_seeds(bad, 1)
    with pytest.raises(ParamError):
        ex.paired_seeds(10, -1)


def test_schedule_feeds_table2() -> None:
    schedule = ex.paired_seeds(4, base_seed=1)
    rows = pd.DataFrame(schedule, columns=["pair", "seed", "a_side"])
    rows[["goals_a", "goals_b", "kicks_a", "kicks_b"]] = [[1, 0, 2, 1], [0, 0, 1, 1], [2, 2, 3, 3], [0, 1, 0, 2]]
    table = ex.table2(rows)
    assert (table.a.wins, table.a.losses, table.a.draws) == (1, 1, 2)


@pytest.mark.benchmark
def test_fast() -> None:
    """100 matches, 10,000 bootstrap resamples: well under a second (a timing, so not in the default suite)."""
    import time

    rows = paper_like_rows()
    start = time.perf_counter()
    with warnings.catch_warnings():
        ex.run_tests(rows)
    assert time.perf_counter() - start < 2.0


@pytest.mark.slow
@pytest.mark.parametrize("overdispersed", [False, True])
def test_null_rejection_rates(overdispersed: bool) -> None:
    """Equal policies, 400 simulated 100-match experiments: the headline tests reject in ~5%.

    With independent kicks every test holds its level. When each team's conversion rate
    varies from match to match (kicks in one match are not independent), the z-test and the
    Poisson test reject far too often (~15% and ~12% measured), while the pair bootstrap,
    the Wilcoxon and the sign test keep ~5%: why they are the verdict's tests.
    """
    rng = np.random.default_rng(11)
    names = (
        "effectiveness_two_proportion",
        "effectiveness_cluster_bootstrap",
        "goals_wilcoxon",
        "goals_wilcoxon_pairs",
        "goals_poisson_rate_ratio",
        "wins_sign_test",
    )
    rejections = dict.fromkeys(names, 0)
    runs = 400
    for _ in range(runs):
        kicks = rng.poisson(2.7, size=(100, 2))
        rate = rng.beta(0.5, 1.3, size=(100, 2)) if overdispersed else np.full((100, 2), 0.28)
        goals = rng.binomial(kicks, rate)
        rows = frame([(int(g[0]), int(g[1]), int(k[0]), int(k[1])) for g, k in zip(goals, kicks, strict=True)])
        tests = ex.run_tests(rows, bootstrap_resamples=1000)
        for name in names:
            rejections[name] += tests[name].significant
    rates = {name: count / runs for name, count in rejections.items()}
    for name in ("effectiveness_cluster_bootstrap", "goals_wilcoxon", "goals_wilcoxon_pairs", "wins_sign_test"):
        assert rates[name] < 0.09, rates
    if overdispersed:
        assert rates["effectiveness_two_proportion"] > 0.09, rates
    else:
        assert rates["effectiveness_two_proportion"] < 0.09 and rates["goals_poisson_rate_ratio"] < 0.09, rates


@pytest.mark.slow
def test_null_rejection_rates_with_a_seed_effect() -> None:
    """Equal policies on average, but each seed's world favours one of them in both its matches.

    The two matches of a pair then move together, so the per-match Wilcoxon test, which
    counts them as independent, rejects too often (11.5% measured); the per-pair test keeps
    its level (6.0%).
    """
    rng = np.random.default_rng(12)
    runs = 400
    rejections = {"goals_wilcoxon": 0, "goals_wilcoxon_pairs": 0}
    for _ in range(runs):
        effect = np.repeat(rng.normal(0.0, 0.2, size=50), 2)  # one per seed pair, mean zero
        rate_a = np.clip(0.35 + effect, 0.0, 1.0)
        rate_b = np.clip(0.35 - effect, 0.0, 1.0)
        kicks = rng.poisson(2.7, size=(100, 2))
        goals_a, goals_b = rng.binomial(kicks[:, 0], rate_a), rng.binomial(kicks[:, 1], rate_b)
        rows = frame([(int(ga), int(gb), int(k[0]), int(k[1])) for ga, gb, k in zip(goals_a, goals_b, kicks,
                                                                                        strict=True)])
        rejections["goals_wilcoxon"] += ex.goals_wilcoxon(rows).significant
        rejections["goals_wilcoxon_pairs"] += ex.goals_wilcoxon_pairs(rows).significant
    rates = {name: count / runs for name, count in rejections.items()}
    assert rates["goals_wilcoxon_pairs"] < 0.08, rates
    assert rates["goals_wilcoxon"] > 0.09, rates
