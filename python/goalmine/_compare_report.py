"""The files of ``goalmine compare -o DIR``: ``index.html``, ``compare.json`` and the PNG plots."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from goalmine import report

if TYPE_CHECKING:
    from goalmine.compare import Comparison

REAL_COLOUR, ENGINE_COLOUR = "#1f6fb4", "#d9541e"


def _rate_plot(df: pd.DataFrame, xlabel: str, title: str, path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    x = np.arange(len(df))
    for offset, who, colour in ((-0.12, "real", REAL_COLOUR), (0.12, "engine", ENGINE_COLOUR)):
        rate = df[f"{who}_rate"].to_numpy(dtype=float)
        err = np.vstack([rate - df[f"{who}_low"].to_numpy(dtype=float), df[f"{who}_high"].to_numpy(dtype=float) - rate])
        ax.errorbar(x + offset, rate, yerr=err, fmt="o", color=colour, capsize=3,
                    label=f"{who} ({int(df[f'{who}_shots'].sum())} shots)")
    ax.set_xticks(x, df["bin"].tolist())
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("P(goal), 95% Wilson interval")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    return report.save_figure(fig, path)


def _distance_histogram(c: Comparison, path: Path) -> Path:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 3.5))
    bins = [2.5 * k for k in range(19)]
    for side, colour in ((c.real, REAL_COLOUR), (c.engine, ENGINE_COLOUR)):
        d = side.open_play_shots["dist_ball_goal_centre"].to_numpy(dtype=float)
        if d.size == 0:  # a side without open-play shots has no density to draw
            continue
        ax.hist(np.clip(d, 0, 45), bins=bins, density=True, histtype="step", linewidth=2, color=colour,
                label=f"{side.name} ({d.size} shots, median {np.median(d) if d.size else math.nan:.1f} m)")
    ax.set_xlabel("shot distance to the goal centre (m)")
    ax.set_ylabel("density")
    ax.grid(alpha=0.3)
    ax.legend()
    return report.save_figure(fig, path)


def _goalie_plot(c: Comparison, path: Path) -> Path:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
    for ax, col, label in zip(axes, ("depth", "goalie_abs_y", "ball_abs_y", "moving_when_held"),
                              ("goalie depth off its line (m)", "goalie |y| (m)", "ball |y| (m)",
                               "goalie moving, opponent on the ball")):
        for side, colour in ((c.real, REAL_COLOUR), (c.engine, ENGINE_COLOUR)):
            if side.goalie is not None:
                ax.plot(side.goalie["ball_dist"], side.goalie[col], "o-", color=colour, label=side.name)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("ball distance to the goal (m)")
        ax.tick_params(axis="x", labelsize=7)
        ax.grid(alpha=0.3)
    axes[0].legend()
    return report.save_figure(fig, path)


def _reliability_plot(cal: dict[str, Any], path: Path) -> Path:
    import matplotlib.pyplot as plt

    rel = cal["reliability"]
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    ax.plot([0, 1], [0, 1], color="#999", linestyle="--")
    mean_prob = np.asarray(rel["mean_prob"], dtype=float)
    goal_rate = np.asarray(rel["goal_rate"], dtype=float)
    count = np.asarray(rel["count"], dtype=float)
    ok = count > 0
    ax.scatter(mean_prob[ok], goal_rate[ok], s=20 + 200 * count[ok] / max(count.max(), 1), color=REAL_COLOUR)
    ax.set_xlabel("mean predicted P(goal)")
    ax.set_ylabel("observed goal rate (real shots)")
    ax.set_title(f"{cal['model']}: ECE {cal['ece']:.3f} (chance 95%: {cal['ece_chance_95']:.3f})", fontsize=10)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    return report.save_figure(fig, path)


def _table(df: pd.DataFrame, caption: str) -> str:
    def cell(v: Any) -> Any:
        return "–" if isinstance(v, float) and math.isnan(v) else v

    rows = [[cell(v) for v in row] for row in df.itertuples(index=False, name=None)]
    return report.html_table(list(df.columns), rows, caption=caption, digits=2)


def write_report(c: Comparison, out: Path) -> list[Path]:
    """Writes the page, the JSON and the plots into ``out``; returns the files written."""
    from goalmine.compare import GOALIE_MOVING_SPEED

    out.mkdir(parents=True, exist_ok=True)
    files = [
        _rate_plot(c.reach_fine, "goalie reach margin (cycles; < 0: the goalie gets there first)",
                   "P(goal) by the goalie's reach margin", out / "p_goal_by_reach_margin.png"),
        _rate_plot(c.distance, "shot distance to the goal centre (m)", "P(goal) by distance",
                   out / "p_goal_by_distance.png"),
        _distance_histogram(c, out / "shot_distances.png"),
        _rate_plot(c.angle, "shot angle off the goal axis (degrees; 90: on the goal line)",
                   "P(goal) by the angle off the goal axis", out / "p_goal_by_angle.png"),
    ]
    summary = c.to_json_dict()
    real, engine = summary["real"], summary["engine"]
    def num(v: float | None, spec: str) -> str:
        return "–" if v is None else format(v, spec)

    headline = _table(pd.DataFrame([
        {"": "logs", "real": str(real["logs"]), "engine": str(engine["logs"])},
        {"": "open-play shots", "real": str(real["open_play_shots"]), "engine": str(engine["open_play_shots"])},
        {"": "goal rate", "real": num(real["goal_rate"], ".2f"), "engine": num(engine["goal_rate"], ".2f")},
        {"": "share within 15 m", "real": num(real["share_within_15m"], ".0%"),
         "engine": num(engine["share_within_15m"], ".0%")},
        {"": "median distance (m)", "real": num(real["median_distance"], ".1f"),
         "engine": num(engine["median_distance"], ".1f")},
    ]), "Shots (open play: no own goals, set plays or shoot-outs)")
    checks = (_table(pd.DataFrame(c.checks), "Reach-margin bins with >= 10 real shots: is the engine's P(goal) "
                     "inside the real 95% interval?") if c.checks else
              report.note("No reach-margin bin has 10 real shots: nothing to check."))
    replays = []
    if c.replays:
        links = [[r["side"], r["teams"], r["shots"], f"<a href='{report.esc(r['page'])}'>{report.esc(r['page'])}</a>"]
                 for r in c.replays]
        frames = "".join(f"<iframe src='{report.esc(r['page'])}' title='{report.esc(r['side'])} replay' "
                         "style='width:49%;height:34em;border:1px solid #ccc'></iframe>" for r in c.replays)
        replays.append(report.section(
            "Replays side by side (goalmine view)",
            "<p>Each side's match with the most shots; press n / p for the next or previous shot.</p>",
            "<table><thead><tr><th>side</th><th>match</th><th>shots</th><th>replay</th></tr></thead><tbody>"
            + "".join("<tr>" + "".join(f"<td>{v if k == 3 else report.esc(v)}</td>" for k, v in enumerate(row))
                      + "</tr>" for row in links) + "</tbody></table>",
            f"<div>{frames}</div>"))
    parts = [
        report.section("P(goal) by the goalie's reach margin", checks,
                       _table(c.reach_coarse, "Coarse bins"), _table(c.reach_fine, "Fine bins"),
                       report.figure(files[0].name, "P(goal) by reach margin, real vs engine")),
        report.section("Where shots come from", headline, _table(c.distance, "P(goal) by distance (m)"),
                       report.figure(files[1].name, "P(goal) by distance"),
                       report.figure(files[2].name, "Histogram of shot distances"),
                       _table(c.angle, "P(goal) and share of shots by the angle off the goal axis (degrees; "
                              "75..90: from the byline beside the goal)"),
                       report.figure(files[3].name, "P(goal) by the angle off the goal axis")),
        *replays,
    ]
    if c.real.goalie is not None or c.engine.goalie is not None:
        files.append(_goalie_plot(c, out / "goalie_position.png"))
        tables = [_table(s.goalie, f"{s.name}: medians in play_on") for s in (c.real, c.engine) if s.goalie is not None]
        parts.append(report.section("Where the goalie stands, where the ball is",
                                    report.note("moving_when_held: the share of the held_frames (an opponent has the "
                                                "ball at its feet) in which the goalie's logged speed is above "
                                                f"{GOALIE_MOVING_SPEED:g} m/cycle: it is running rather than set "
                                                "for the shot."),
                                    *tables,
                                    report.figure(files[-1].name, "Goalie depth and |y|, ball |y|")))
    means = {s.name: s.matches.drop(columns=["log", "teams"]).mean() for s in (c.real, c.engine)
             if s.matches is not None and not s.matches.empty}
    if means:
        per_match = pd.DataFrame(means).reset_index().rename(columns={"index": "per match"})
        parts.append(report.section("Per match", _table(per_match, "Means over the logs")))
    parts.append(report.section("Univariate AUC (oriented, bootstrap 95% CI)",
                                _table(c.auc, "Each variable alone, open-play shots")))
    if c.calibration is not None:
        files.append(_reliability_plot(c.calibration, out / "reliability.png"))
        cal = {k: v for k, v in c.calibration.items() if k != "reliability"}
        parts.append(report.section(
            "Calibration of the model on the real shots",
            _table(pd.DataFrame([cal]), "ece_chance_95: the 95th percentile of the ECE of a perfectly calibrated "
                   "model on this many shots"), report.figure(files[-1].name, "Reliability on the real shots")))
    page = out / "index.html"
    page.write_text(report.html_page("goalmine compare: the engine next to real logs", parts))
    js = out / "compare.json"
    js.write_text(json.dumps(summary, indent=1, default=float) + "\n")
    return [page, js, *files]
