"""The report of ``goalmine reproduce``: ``index.html`` from ``templates/index.html.j2`` (jinja2).

The page opens as the terminal summary does, with the headline: the paper's figures next to ours
(the models' test AUC and KS2, Table 2 of experiment 1), the verdicts and the two plots that carry
them. The details follow: the run, each step's data, tables and commands, the ROC curves of single
variables small and folded. This module only turns the run's figures into table cells; the
wording and the layout are the template's.
"""

from __future__ import annotations

import platform
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from goalmine import report
from goalmine._format import fmt
from goalmine.analysis import open_play as open_play_shots
from goalmine.selection import MAX_MISSING, MIN_AUC_DISTANCE, MIN_CLASS_ROWS, selection_rule

if TYPE_CHECKING:
    import pandas as pd

    from goalmine import play
    from goalmine.detection import DetectionQuality
    from goalmine.reproduce.pipeline import ReproduceResult

__all__ = ["write_index"]

TEMPLATES = Path(__file__).with_name("templates")
TITLE = "goalmine: the goal-scoring paper, reproduced"


def write_index(res: ReproduceResult, live: play.LiveTournament, analysis_table: pd.DataFrame, out: Path) -> Path:
    """Writes ``out/index.html`` for the steps run so far; returns its path."""
    import jinja2

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=True, trim_blocks=True,
                             lstrip_blocks=True, undefined=jinja2.StrictUndefined)
    page = out / "index.html"
    page.write_text(env.get_template("index.html.j2").render(**_context(res, live, analysis_table, out)))
    return page


def _cells(rows: list[list[Any]]) -> list[list[Any]]:
    """Numbers as report cells (:func:`goalmine._format.fmt`); strings and markup as they are."""
    return [[v if isinstance(v, str) else fmt(v) for v in row] for row in rows]


def _context(res: ReproduceResult, live: play.LiveTournament, analysis_table: pd.DataFrame,
             out: Path) -> dict[str, Any]:
    from markupsafe import Markup

    from goalmine import _core
    from goalmine.experiment import PAPER_TABLE2
    from goalmine.reproduce.pipeline import PAPER

    cfg = res.config
    shots = live.shots
    per_team = []
    for team in cfg.teams:
        mine = shots[((shots.side == "l") & (shots.left_team == team)) | ((shots.side == "r") & (shots.right_team == team))]
        per_team.append([team, len(mine), int(mine.goal.sum()), float(mine.goal.mean()) if len(mine) else float("nan")])
    kept = analysis_table[["variable", "paper", "missing_pct", "auc", "auc_lo", "auc_hi", "direction", "selected"]]
    variables = [[r.variable, "yes" if r.paper else "", r.missing_pct, r.auc, f"{fmt(r.auc_lo)}-{fmt(r.auc_hi)}",
                  r.direction, "yes" if r.selected else "no"]
                 for r in kept.sort_values("auc", ascending=False).itertuples()]
    models, headline_models = [], []
    for r in res.evaluation:
        is_mlp = r["model"] == "paper-mlp" and not r["name"].endswith("[uncalibrated]")
        name = r.get("label", r["name"])
        models.append([name, r["auc"], f"{fmt(r['auc_ci'][0])}-{fmt(r['auc_ci'][1])}", fmt(PAPER["auc"]) if is_mlp else "",
                       r["ks2"], fmt(PAPER["ks2"]) if is_mlp else "", r["brier"], r["log_loss"], r["ece"]])
        if not r["name"].endswith("[uncalibrated]"):
            headline_models.append([f"{name}: test AUC (95% CI)", fmt(PAPER["auc"]) if is_mlp else "",
                                    f"{fmt(r['auc'])} ({fmt(r['auc_ci'][0])}-{fmt(r['auc_ci'][1])})"])
            headline_models.append([f"{name}: test KS2", fmt(PAPER["ks2"]) if is_mlp else "", fmt(r["ks2"])])
    experiments = []
    for key, title, paper in (("experiment1", "Experiment 1: the paper's policy (MLP) vs Kok's LDA policy "
                                              "(the paper's Table 2)", PAPER_TABLE2),
                              ("experiment2", "Experiment 2: the best learner vs the paper's MLP, both in "
                                              "the paper's policy", None)):
        exp = res.experiments.get(key)
        if exp is None:
            continue
        results = exp["results"]
        tests = [[k, fmt(v.get("statistic")), fmt(v.get("p_value"), ".4g"), str(v.get("reading", ""))]
                 for k, v in results.get("tests", {}).items()]
        experiments.append({"key": key, "title": title, "exp": exp, "table2": _table2(exp, paper),
                            "columns": _table2_columns(exp, paper), "tests": tests,
                            "verdict": results.get("verdict", "")})
    sweep = [[f"{r['threshold']:g}", r["kok_kicks_per_match"], r["kok_goals_per_match"], r["kok_effectiveness"],
              r["paper_kicks_per_match"], r["paper_goals_per_match"], r["paper_effectiveness"],
              fmt(r["goals_p_value"], ".3g"), Markup('<a href="{0}/table.md">{0}</a>').format(r["dir"])]
             for r in res.kok_sweep]
    figures = sorted((out / "analysis").glob("roc_*.png"))
    return {
        "title": TITLE, "css": report.CSS, "res": res, "cfg": cfg, "paper": PAPER, "paper_table2": PAPER_TABLE2,
        "version": f"{_core.__version__} ({_core.build_profile()} build)", "python": sys.version.split()[0],
        "platform": platform.platform(), "seconds": _cells([[k, v] for k, v in res.seconds.items()]),
        "goals": int(shots.goal.sum()), "open_play": len(open_play_shots(shots)), "blocked": len(live.blocked),
        "per_team": _cells(per_team), "detection": _detection(res.detection),
        "selection_rule": selection_rule(MIN_AUC_DISTANCE, MAX_MISSING, MIN_CLASS_ROWS),
        "variables": _cells(variables), "n_variables": len(kept), "n_paper": int(kept["paper"].sum()),
        "n_paper_kept": int((kept["paper"] & kept["selected"]).sum()),
        "roc_figures": [f"analysis/{p.name}" for p in figures], "models": _cells(models),
        "headline_models": headline_models, "experiments": experiments, "sweep": _cells(sweep),
        "fmt": fmt,
    }


def _detection(q: DetectionQuality) -> dict[str, Any]:
    rows = [
        ["precision: detected shots that were intended shots", fmt(q.precision), f"{q.matched}/{q.detected}"],
        ["recall over intents whose ball reached goal / catch / goal line untouched", fmt(q.recall),
         f"{q.outcome_intents} intents"],
        ["... of those whose path at the kick crossed the goal line within the posts + 2 m",
         fmt(q.recall_goal_directed), "the paper's rule"],
        *[[f"precision among the detected shots with outcome {k}", fmt(v), ""]
          for k, v in q.precision_by_outcome.items()],
        ["raw recall over every intent", fmt(q.raw_recall), f"{q.intents} intents"],
        ["outcome agreement (goal / caught / out) on matched shots", fmt(q.outcome_agreement), ""],
        ["|target_y - intended y| mean (m)", fmt(q.target_error_mean, ".2f"), "kick noise"],
        ["|target_y - intended y| p95 (m)", fmt(q.target_error_p95, ".2f"), "kick noise"],
        ["max |target_y - kicked ball's straight path| (m)", f"{q.path_error_max:.1e}", "the detector's geometry"],
    ]
    return {"rows": rows, "fates": _cells([[k, v] for k, v in sorted(q.fates.items(), key=lambda kv: -kv[1])]),
            "missed": _cells([[k, v] for k, v in q.missed.items()]),
            "unmatched": _cells([[k, v] for k, v in q.unmatched.items()])}


def _side(side: Any, key: str) -> Any:
    return side[key] if isinstance(side, dict) else getattr(side, key)


def _table2_columns(exp: dict[str, Any], paper: Any) -> list[str]:
    a, b = exp["table2"]["a"], exp["table2"]["b"]
    return ["Metrics", a["name"], b["name"]] + ([paper.a.name, paper.b.name] if paper is not None else [])


def _table2(exp: dict[str, Any], paper: Any) -> list[list[str]]:
    """Table 2's rows: ours (A, B), then the paper's (A, B) when given."""
    t = exp["table2"]
    sides = [t["a"], t["b"]] + ([paper.a, paper.b] if paper is not None else [])
    rows = [[label] + [fmt(_side(s, key)) for s in sides]
            for label, key in (("Kicks to goal", "kicks"), ("Goals", "goals"), ("Effectiveness", "effectiveness"),
                               ("Wins", "wins"), ("Losses", "losses"), ("Draws", "draws"))]
    rows += [[label] + [f"{fmt(_side(s, mean), '.2f')} ± {fmt(_side(s, std), '.3f')}" for s in sides]
             for label, mean, std in (("Kicks per match", "kicks_mean", "kicks_std"),
                                      ("Goals per match", "goals_mean", "goals_std"))]
    rows.append(["Matches", str(t["matches"]), str(t["matches"])] + ([str(paper.matches)] * 2 if paper else []))
    return rows
