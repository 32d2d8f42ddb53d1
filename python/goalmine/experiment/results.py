"""An experiment's files: ``results.json`` (every figure, JSON-ready), ``table.md`` (Table 2, the
intervals, the tests and the verdict) and ``matches.parquet`` (the per-match rows)."""

from __future__ import annotations

import json
from collections.abc import Mapping
from os import PathLike
from pathlib import Path
from typing import Any

import pandas as pd

from goalmine._format import fmt, jsonable
from goalmine.errors import ParamError
from goalmine.experiment.intervals import Interval, confidence_intervals
from goalmine.experiment.table import PAPER_TABLE2, SideSummary, Table2, extra_names, md_row, render_table2, table2, \
    validate_matches
from goalmine.experiment.tests import ALPHA, GOALS_HEADLINE_TEST, SignificanceTest, paper_totals_tests, run_tests
from goalmine.experiment.verdict import verdict

__all__ = ["render_markdown", "results_dict", "write_results"]


def _side_dict(summary: SideSummary, intervals: Mapping[str, Interval | None], matches: int) -> dict[str, Any]:
    return {
        "name": summary.name,
        "kicks": summary.kicks,
        "goals": summary.goals,
        "effectiveness": summary.effectiveness,
        "wins": summary.wins,
        "losses": summary.losses,
        "draws": summary.draws,
        "kicks_mean": summary.kicks_mean,
        "kicks_std": summary.kicks_std,
        "goals_mean": summary.goals_mean,
        "goals_std": summary.goals_std,
        "win_rate": summary.wins / matches,
        "ci95": {key: interval for key, interval in intervals.items()},
        "extras": summary.extras,
    }


def results_dict(
    rows: pd.DataFrame,
    a_name: str,
    b_name: str,
    seeds_info: Any,
    *,
    tests: Mapping[str, SignificanceTest] | None = None,
    paper: Table2 | None = None,
    bootstrap_resamples: int = 10_000,
    bootstrap_seed: int = 0,
) -> dict[str, Any]:
    """The content of ``results.json`` (see :func:`write_results`), JSON-ready; with
    ``paper``, its Table 2 under ``"paper_table2"`` and a sentence on it in the verdict."""
    rows = validate_matches(rows)
    table = table2(rows, a_name, b_name)
    if tests is None:
        tests = run_tests(
            rows, a_name=a_name, b_name=b_name, bootstrap_resamples=bootstrap_resamples, bootstrap_seed=bootstrap_seed
        )
    intervals = confidence_intervals(rows)
    complete_pairs, pairs = _pair_completeness(rows)
    results: dict[str, Any] = jsonable(
        {
            "a": _side_dict(table.a, intervals["a"], table.matches),
            "b": _side_dict(table.b, intervals["b"], table.matches),
            "tests": {key: test.to_dict() for key, test in tests.items()},
            "headline": {"goals": GOALS_HEADLINE_TEST, "effectiveness": "effectiveness_cluster_bootstrap"},
            "alpha": ALPHA,
            "verdict": verdict(table, tests, paper),
            "matches": table.matches,
            "pairs": pairs,
            "complete_pairs": complete_pairs,
            "seeds": seeds_info,
            "schedule": [
                [int(p), int(s), str(side)] for p, s, side in rows[["pair", "seed", "a_side"]].itertuples(index=False)
            ],
            "std_convention": "sample (n - 1)",
        }
    )
    if paper is not None:
        results["paper_table2"] = jsonable(paper)
    return results


def _pair_completeness(rows: pd.DataFrame) -> tuple[int, int]:
    """(seed pairs played exactly once with A left and once with A right, all seed pairs)."""
    groups = rows.groupby("pair")["a_side"]
    return sum(1 for _, sides in groups if sorted(sides) == ["l", "r"]), groups.ngroups


def _is_paper_comparison(a_name: str, b_name: str) -> bool:
    return a_name.lower().startswith("paper") and b_name.lower().startswith("kok")


def render_markdown(
    rows: pd.DataFrame,
    a_name: str,
    b_name: str,
    tests: Mapping[str, SignificanceTest],
    *,
    paper: Table2 | None = None,
) -> str:
    """``table.md``: Table 2 (and the paper's beside it), 95% intervals, the tests, the verdict."""
    rows = validate_matches(rows)
    table = table2(rows, a_name, b_name)
    intervals = confidence_intervals(rows)
    parts = [f"# {a_name} vs {b_name}: {table.matches} matches", "", "## Table 2 (the paper's layout)", ""]
    parts.append(render_table2(table, paper))
    complete, pairs = _pair_completeness(rows)
    pairing = (
        f"All {pairs} seed pairs were played with A on each side."
        if complete == pairs
        else f"Only {complete} of {pairs} seed pairs were played once with A on each side: "
        "side and luck do not fully cancel."
    )
    parts += ["", f"Standard deviations are sample ones (n - 1). Effectiveness = goals / kicks to goal. {pairing}", ""]
    extras = extra_names(rows)
    if extras:
        parts += [md_row(["Other totals", a_name, b_name]), md_row(["---", "---:", "---:"])]
        parts += [md_row([extra, str(table.a.extras[extra]), str(table.b.extras[extra])]) for extra in extras]
        parts.append("")
    parts += [
        "## 95% confidence intervals",
        "",
        md_row(["Quantity (method)", a_name, b_name]),
        md_row(["---", "---:", "---:"]),
    ]
    for key, label in (
        ("goals_per_match", "Goals per match (Student t)"),
        ("kicks_per_match", "Kicks per match (Student t)"),
        ("effectiveness", "Effectiveness (Wilson)"),
        ("win_rate", "Win rate, wins / matches (Wilson)"),
    ):
        parts.append(md_row([label, _fmt_interval(intervals["a"][key]), _fmt_interval(intervals["b"][key])]))
    parts += [
        "",
        "## Tests (two-sided)",
        "",
        md_row(["Test", "Statistic", "p-value", "Reading"]),
        md_row(["---", "---:", "---:", "---"]),
    ]
    for key, test in tests.items():
        label = key + (" (headline)" if key == GOALS_HEADLINE_TEST else "")
        parts.append(md_row([label, fmt(test.statistic, ".3f"), fmt(test.p_value, ".4g"), test.reading]))
    parts += ["", "Methods:", ""]
    parts += [f"- `{key}`: {test.method}." for key, test in tests.items()]
    if paper is not None and paper is PAPER_TABLE2:
        parts += ["", "The paper's own totals, tested (it reported no tests):", ""]
        parts += [f"- `{key}`: {test.reading}" for key, test in paper_totals_tests().items()]
    parts += ["", "## Verdict", "", verdict(table, tests, paper), ""]
    return "\n".join(parts)


def _fmt_interval(interval: Interval | None) -> str:
    if interval is None:
        return "–"
    return f"{interval.estimate:.3f} [{interval.low:.3f}, {interval.high:.3f}]"


def write_results(
    rows: pd.DataFrame,
    out_dir: str | PathLike[str],
    a_name: str,
    b_name: str,
    seeds_info: Any,
    *,
    paper_reference: bool | None = None,
    bootstrap_resamples: int = 10_000,
    bootstrap_seed: int = 0,
) -> dict[str, Any]:
    """Write ``DIR/table.md``, ``DIR/results.json`` and ``DIR/matches.parquet``; return the results.

    ``results.json`` holds at least ``{"a": {"name", "kicks", "goals",
    "effectiveness", "wins", "losses", "draws", ...}, "b": {...}, "tests":
    {"effectiveness_two_proportion", "effectiveness_cluster_bootstrap",
    "goals_wilcoxon", "goals_wilcoxon_pairs", "goals_poisson_rate_ratio", "wins_sign_test"},
    "headline": {"goals": "goals_wilcoxon_pairs", ...}, "matches": n,
    "seeds": seeds_info}``, each test with ``statistic``, ``p_value`` (``null``
    when it does not apply), ``reading``, ``method`` and ``details``; plus the 95%
    intervals per side (``ci95``), the ``verdict``, the ``schedule`` (``[pair, seed,
    a_side]`` per match), ``pairs`` and ``complete_pairs`` (played with A on each side).
    ``seeds_info`` must be JSON-serialisable (e.g. ``{"base_seed": 7}``).
    ``paper_reference`` puts the paper's Table 2 beside ours in ``table.md``
    (default: when A is a ``paper`` policy and B a ``kok`` one).
    """
    rows = validate_matches(rows)
    try:
        json.dumps(seeds_info)
    except (TypeError, ValueError) as exc:
        raise ParamError(
            f"seeds_info must be JSON-serialisable: {exc}", kind="invalid_seeds_info", loc=("seeds_info",)
        ) from exc
    tests = run_tests(
        rows, a_name=a_name, b_name=b_name, bootstrap_resamples=bootstrap_resamples, bootstrap_seed=bootstrap_seed
    )
    if paper_reference is None:
        paper_reference = _is_paper_comparison(a_name, b_name)
    paper = PAPER_TABLE2 if paper_reference else None
    results = results_dict(rows, a_name, b_name, seeds_info, tests=tests, paper=paper)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / "table.md").write_text(render_markdown(rows, a_name, b_name, tests, paper=paper), encoding="utf-8")
        (out / "results.json").write_text(json.dumps(results, indent=2, allow_nan=False) + "\n", encoding="utf-8")
        rows.to_parquet(out / "matches.parquet", index=False)
    except OSError as exc:
        raise OSError(f"cannot write the experiment results to {out}: {exc}") from exc
    return results
