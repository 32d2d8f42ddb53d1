"""The statistics of a match experiment: the paper's Table 2 and the tests it did not give.

Two teams, A and B, built from one preset and differing only in their shoot
policy, play ``n`` matches. Each seed pair is played twice with the sides
swapped (:func:`paired_seeds`), so that side and luck cancel. The match runner
hands this module one row per match (:data:`REQUIRED_COLUMNS`):

=========== ======================================================================
``pair``    int, the seed pair index (both matches of a pair share ``seed``)
``seed``    int, the match seed
``a_side``  ``"l"`` or ``"r"``: the side team A played on
``goals_a`` goals team A scored (``goals_b`` likewise for B)
``kicks_a`` kicks to goal (shots) team A's players made (``kicks_b`` for B)
=========== ======================================================================

Other ``<name>_a`` / ``<name>_b`` integer columns (``catches_a``...) are summed
as extras; any other column (``penalties``...) is kept in the Parquet file.

:func:`table2` gives the paper's Table 2 for both sides (Oliveira et al.,
section V); the statistics the paper did not give are:

* 95% confidence intervals: Student-t for the goals (and kicks) per match mean,
  Wilson for effectiveness (goals / kicks) and for the win rate;
* :func:`effectiveness_two_proportion`: the pooled two-proportion z-test, which
  assumes every kick is an independent trial;
  :func:`effectiveness_cluster_bootstrap`: the honest version, a bootstrap that
  resamples whole seed pairs (kicks within a match are not independent);
* :func:`goals_wilcoxon_pairs` (**the headline goals test**): Wilcoxon signed-rank
  on the per-seed-pair sums of the goal differences A - B. The two matches of a
  pair share the world seed (only the sides are swapped), so they are not two
  independent observations; their sum is one, and it cancels the side
  advantage. Paired and free of any distributional assumption.
  :func:`goals_wilcoxon`: the same test on the per-match differences, kept for
  comparison (it counts every pair twice as if independent, which overstates the
  evidence when a seed favours one policy in both its matches);
  :func:`goals_poisson_rate_ratio`: the exact conditional test of two
  Poisson rates (goals A given the total, binomial with p = 1/2), which also gives
  the rate ratio with an exact interval but assumes Poisson goals;
* :func:`wins_sign_test`: the sign test on wins vs losses (draws excluded).

Why those two lead: in 400 simulated 100-match experiments with equal policies
where each team's conversion rate varies from match to match, the z-test rejected
in 15% and the Poisson test in 12%, the pair bootstrap in 5.0%, the Wilcoxon test
in 4.75% and the sign test in 4.0% (`pytest -m slow tests/test_experiment.py`).
With independent kicks all five hold their 5% level. When, in addition, a seed
favours one policy in both of its matches (a per-pair effect with mean zero),
the per-match Wilcoxon test over-rejects (11.5%) and the per-pair one keeps its
level (6.0%) (`test_null_rejection_rates_with_a_seed_effect`, slow).

:func:`write_results` writes ``table.md``, ``results.json`` and
``matches.parquet``; :func:`paired_seeds` gives the runner its schedule.

The package, by job: :mod:`~goalmine.experiment.schedule` (the paired seeds, from Rust),
:mod:`~goalmine.experiment.table` (the rows checked, Table 2), :mod:`~goalmine.experiment.intervals`,
:mod:`~goalmine.experiment.tests`, :mod:`~goalmine.experiment.verdict`,
:mod:`~goalmine.experiment.results` (the files) and :mod:`~goalmine.experiment.run` (the matches,
played by goalmine-play). Everything public is importable from here.
"""

from __future__ import annotations

from goalmine.experiment.intervals import Interval, confidence_intervals, t_interval, wilson_interval
from goalmine.experiment.results import render_markdown, results_dict, write_results
from goalmine.experiment.run import ROW_COLUMNS, policy_label, run_and_write, run_experiment
from goalmine.experiment.schedule import paired_seeds
from goalmine.experiment.table import PAPER_TABLE2, REQUIRED_COLUMNS, SideSummary, Table2, render_table2, table2, \
    validate_matches
from goalmine.experiment.tests import (ALPHA, GOALS_HEADLINE_TEST, SignificanceTest, effectiveness_cluster_bootstrap,
                                       effectiveness_two_proportion, goals_poisson_rate_ratio, goals_wilcoxon,
                                       goals_wilcoxon_pairs, paper_totals_tests, run_tests, wins_sign_test)
from goalmine.experiment.verdict import verdict

__all__ = [
    "ALPHA",
    "GOALS_HEADLINE_TEST",
    "PAPER_TABLE2",
    "REQUIRED_COLUMNS",
    "ROW_COLUMNS",
    "Interval",
    "SideSummary",
    "SignificanceTest",
    "Table2",
    "confidence_intervals",
    "effectiveness_cluster_bootstrap",
    "effectiveness_two_proportion",
    "goals_poisson_rate_ratio",
    "goals_wilcoxon",
    "goals_wilcoxon_pairs",
    "paired_seeds",
    "paper_totals_tests",
    "policy_label",
    "render_markdown",
    "render_table2",
    "results_dict",
    "run_and_write",
    "run_experiment",
    "run_tests",
    "t_interval",
    "table2",
    "validate_matches",
    "verdict",
    "wilson_interval",
    "wins_sign_test",
    "write_results",
]
