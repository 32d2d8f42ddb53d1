"""The verdict: one honest paragraph on what an experiment's headline tests say."""

from __future__ import annotations

from collections.abc import Mapping

from goalmine.experiment.intervals import Interval
from goalmine.experiment.table import Table2
from goalmine.experiment.tests import ALPHA, GOALS_HEADLINE_TEST, SignificanceTest, format_p

__all__ = ["verdict"]


def verdict(table: Table2, tests: Mapping[str, SignificanceTest], paper: Table2 | None = None) -> str:
    """One honest paragraph: what the headline tests say, "no significant difference" included.

    With ``paper`` (A in the paper's role, B in LDA's) it ends by saying whether this
    run confirms, fails to confirm or contradicts the paper's advantage in goals.
    """
    a, b = table.a.name, table.b.name
    goals = tests.get(GOALS_HEADLINE_TEST) or tests["goals_wilcoxon"]  # tests computed before the pair test
    poisson = tests.get("goals_poisson_rate_ratio")
    effect = tests.get("effectiveness_cluster_bootstrap") or tests["effectiveness_two_proportion"]
    naive = tests.get("effectiveness_two_proportion")
    wins = tests["wins_sign_test"]
    sentences = [
        f"Over {table.matches} matches {a} scored {table.a.goals} goals from {table.a.kicks} kicks to goal "
        f"and {b} {table.b.goals} from {table.b.kicks}; "
        f"{a} won {table.a.wins}, lost {table.a.losses} and drew {table.a.draws}."
    ]
    a_leads_goals = goals.details.get("w_plus", 0.0) > goals.details.get("w_minus", 0.0)
    if goals.significant:
        leader = a if a_leads_goals else b
        sentences.append(
            f"Goals: {leader} scores significantly more per match ({_goals_test_label(goals)}, "
            f"{format_p(goals.p_value)})."
        )
    else:
        sentences.append(
            f"Goals: no significant difference per match ({_goals_test_label(goals)}, {format_p(goals.p_value)})."
        )
    per_match = tests.get("goals_wilcoxon")
    if per_match is not None and per_match is not goals and per_match.significant != goals.significant:
        sentences.append(
            f"The per-match Wilcoxon test, which counts the two matches of a seed pair as independent, "
            f"disagrees ({format_p(per_match.p_value)}); the headline uses one value per seed pair, the "
            "design's independent unit."
        )
    if poisson is not None and poisson.significant != goals.significant:
        sentences.append(
            f"The Poisson rate-ratio test disagrees ({format_p(poisson.p_value)}); the headline is the Wilcoxon test, "
            "which respects the pairing and assumes no Poisson goals."
        )
    effect_significant = effect.significant and (
        effect.name != "effectiveness_cluster_bootstrap" or _ci_excludes_zero(effect)
    )
    if effect.p_value is None:
        sentences.append(f"Effectiveness: not comparable ({effect.reading.removeprefix('Not applicable: ')})")
    elif effect_significant:
        leader = a if (effect.statistic or 0.0) > 0 else b
        sentences.append(
            f"Effectiveness: {leader} converts significantly more of its kicks ({_effect_evidence(effect)})."
        )
    else:
        extra = ""
        if naive is not None and naive is not effect and naive.significant:
            extra = f" although the z-test that treats kicks as independent says {format_p(naive.p_value)}"
        sentences.append(f"Effectiveness: no significant difference once kicks are clustered by match{extra}.")
    if wins.significant:
        leader = a if table.a.wins > table.a.losses else b
        sentences.append(f"Wins: {leader} wins significantly more often (sign test, {format_p(wins.p_value)}).")
    else:
        sentences.append(f"Wins: no significant difference (sign test, {format_p(wins.p_value)}).")
    nothing = not (goals.significant or effect_significant or wins.significant)
    if nothing:
        sentences.append(
            f"On these numbers neither shoot policy is shown to be better than the other (alpha = {ALPHA})."
        )
    if paper is not None:
        paper_a, paper_b = paper.a.name.removeprefix("paper: "), paper.b.name.removeprefix("paper: ")
        found = (
            f"The paper found {paper_a} better than {paper_b} "
            f"({paper.a.goals} vs {paper.b.goals} goals, effectiveness {paper.a.effectiveness} vs "
            f"{paper.b.effectiveness}, {paper.a.wins} wins vs {paper.a.losses})"
        )
        if goals.significant and a_leads_goals:
            sentences.append(f"{found}; this run confirms its advantage in goals.")
        elif goals.significant:
            sentences.append(f"{found}; this run contradicts it: {b} scores more.")
        else:
            sentences.append(f"{found}; this run does not confirm that advantage.")
    return " ".join(sentences)


def _goals_test_label(test: SignificanceTest) -> str:
    if test.name == "goals_wilcoxon_pairs":
        return "Wilcoxon signed-rank over seed pairs"
    return "Wilcoxon signed-rank over matches" if test.name == "goals_wilcoxon" else test.name


def _effect_evidence(test: SignificanceTest) -> str:
    ci = test.details.get("ci")
    if test.name == "effectiveness_cluster_bootstrap" and isinstance(ci, Interval):
        interval = f"{ci.level:.0%} CI [{ci.low:+.3f}, {ci.high:+.3f}]"
        return f"difference {ci.estimate:+.3f}, {interval}, bootstrap over seed pairs"
    return f"two-proportion z-test, {format_p(test.p_value)}"


def _ci_excludes_zero(test: SignificanceTest) -> bool:
    ci = test.details.get("ci")
    return isinstance(ci, Interval) and (ci.low > 0.0 or ci.high < 0.0)

