"""Univariate analysis of a shot table (the paper's section III.B).

For each shot variable: count, mean, standard deviation, median, 1st and
99th percentiles, percentage missing, and its ROC AUC as a classifier by
itself, oriented (a variable whose low values mean goals gets AUC
1 - AUC, with direction ``-``) with a bootstrap 95 % confidence interval;
ROC curves several variables per figure (the paper's Fig. 1); and a
selection step that keeps the variables whose oriented AUC lies at least
``min_auc_distance`` from 0.5 (the paper's 25 -> 22) and that have data
enough for that AUC to mean something: at most ``max_missing`` of their
values missing and at least ``min_class_rows`` non-missing rows in each
class (a variable present in 50 of 10,000 shots can show AUC 1.0 by chance).

Handling, stated in every summary:

* rows: open-play shots only by default (own goals, shoot-out kicks and,
  unless ``include_set_plays``, set-play kicks are left out);
* missing values (NaN: no goalie, fewer defenders, no target) are counted,
  then left out variable by variable: each statistic and AUC uses the rows
  where that variable exists;
* outliers: the median and percentiles use every value; the mean and
  standard deviation are taken after winsorising at the 1st and 99th
  percentiles; the AUC is rank-based, so outliers weigh no more than any
  other value.

>>> result = analyze(read_shots("shots.parquet"), "out/analysis")  # doctest: +SKIP
>>> result.selected                                                # doctest: +SKIP
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from goalmine._format import fmt
from goalmine import metrics
from goalmine.data import feature_names, paper_feature_names
from goalmine.selection import MAX_MISSING, MIN_AUC_DISTANCE, MIN_CLASS_ROWS, selection_rule

__all__ = ["Analysis", "analyze", "open_play", "oriented_auc", "univariate"]

#: How missing values and outliers are handled (written into every summary).
HANDLING = (
    "Missing values (NaN: no goalie, fewer than k defenders in the zone, a ball moving away from the goal line) are "
    "counted in `missing_pct` and then left out variable by variable: each statistic and AUC uses the rows where that "
    "variable exists. Outliers: median and 1st/99th percentiles use all values; mean and std are computed after "
    "winsorising at the 1st and 99th percentiles; the AUC is rank-based (Mann-Whitney), so an outlier weighs like any "
    "other value. AUC is oriented: direction `+` means larger values go with goals; for `-` the AUC of the negated "
    "variable is reported. The 95% CI is the percentile bootstrap resampling goals and misses separately (the "
    "evaluation's interval, goalmine.metrics.bootstrap_auc_ci), with the full-sample orientation."
)


def oriented_auc(scores: np.ndarray, labels: np.ndarray) -> tuple[float, str]:
    """(max(AUC, 1 - AUC), ``"+"`` if larger values mean goals else ``"-"``); (NaN, "+") without both classes.

    The AUC is :func:`goalmine.metrics.roc_auc`, the one every report uses."""
    y = np.asarray(labels)
    if y.size == 0 or y.min() == y.max():
        return float("nan"), "+"
    auc = metrics.roc_auc(y, scores)
    return (auc, "+") if auc >= 0.5 else (1.0 - auc, "-")


def _bootstrap_ci(x: np.ndarray, y: np.ndarray, direction: str, n_boot: int,
                  rng: np.random.Generator) -> tuple[float, float]:
    """The evaluation's interval (:func:`goalmine.metrics.bootstrap_auc_ci`, resampling within each class)
    of the oriented variable; its seed is drawn from ``rng``, so a whole table is one seed."""
    if n_boot < 10 or min(int(y.sum()), int(y.size - y.sum())) < 2:
        return float("nan"), float("nan")
    s = x if direction == "+" else -x
    return metrics.bootstrap_auc_ci(y, s, n_boot=n_boot, seed=int(rng.integers(0, 2**63)))


def open_play(df: pd.DataFrame, include_set_plays: bool = False) -> pd.DataFrame:
    """The shots of open play: no own goals, no shoot-out kicks and, unless asked, no set plays."""
    keep = ~df["own_goal"].astype(bool) & ~df["penalty_shootout"].astype(bool)
    if not include_set_plays:
        keep &= ~df["set_play"].astype(bool)
    return df[keep]


def univariate(df: pd.DataFrame, *, n_boot: int = 1000, seed: int = 0,
               min_auc_distance: float = MIN_AUC_DISTANCE, include_set_plays: bool = False,
               max_missing: float = MAX_MISSING, min_class_rows: int = MIN_CLASS_ROWS) -> pd.DataFrame:
    """One row per shot variable: statistics, oriented AUC with its CI, and
    whether the selection keeps it (see :func:`selection_rule`; ``dropped_why``
    is empty for a kept variable). Deterministic for a `seed`."""
    if not 0.0 <= max_missing <= 1.0:
        raise ValueError(f"max_missing must be in [0, 1], got {max_missing}")
    if min_class_rows < 0:
        raise ValueError(f"min_class_rows must be >= 0, got {min_class_rows}")
    rows = open_play(df, include_set_plays)
    y_all = rows["goal"].to_numpy(dtype=np.int8)
    paper = set(paper_feature_names())
    rng = np.random.default_rng(seed)
    out = []
    for name in feature_names(df):
        x_all = rows[name].to_numpy(dtype=float)
        ok = np.isfinite(x_all)
        x, y = x_all[ok], y_all[ok]
        rec: dict[str, object] = {"variable": name, "paper": name in paper, "n": int(ok.sum()),
                                  "missing_pct": 100.0 * (1.0 - ok.mean()) if x_all.size else float("nan")}
        if x.size:
            p1, med, p99 = np.percentile(x, [1, 50, 99])
            w = np.clip(x, p1, p99)
            rec.update(mean=float(w.mean()), std=float(w.std(ddof=1)) if x.size > 1 else float("nan"),
                       median=float(med), p1=float(p1), p99=float(p99))
        else:
            rec.update(mean=np.nan, std=np.nan, median=np.nan, p1=np.nan, p99=np.nan)
        auc, direction = oriented_auc(x, y) if x.size else (float("nan"), "+")
        lo, hi = _bootstrap_ci(x, y, direction, n_boot, rng) if np.isfinite(auc) else (np.nan, np.nan)
        n_goal = int(y.sum())
        missing = 1.0 - ok.mean() if x_all.size else 1.0
        why = ("no AUC (a class is absent)" if not np.isfinite(auc) else
               f"{100 * missing:.1f}% missing > {100 * max_missing:g}%" if missing > max_missing else
               f"{min(n_goal, x.size - n_goal)} rows in a class < {min_class_rows}"
               if min(n_goal, x.size - n_goal) < min_class_rows else
               f"|AUC - 0.5| < {min_auc_distance}" if abs(auc - 0.5) < min_auc_distance else "")
        rec.update(auc=auc, auc_lo=lo, auc_hi=hi, direction=direction, n_goal=n_goal, n_no_goal=x.size - n_goal,
                   selected=why == "", dropped_why=why)
        out.append(rec)
    return pd.DataFrame(out)


@dataclass(frozen=True)
class Analysis:
    """What :func:`analyze` wrote."""

    table: pd.DataFrame
    selected: list[str]
    dropped: list[str]
    shots: int
    goals: int
    figures: list[Path]
    out_dir: Path


def _roc_figures(df: pd.DataFrame, table: pd.DataFrame, out_dir: Path, per_plot: int,
                 include_set_plays: bool) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = open_play(df, include_set_plays)
    y_all = rows["goal"].to_numpy(dtype=np.int8)
    ranked = table[np.isfinite(table["auc"])].sort_values("auc", ascending=False)
    paths = []
    names = list(ranked["variable"])
    for k in range(0, len(names), per_plot):
        fig, ax = plt.subplots(figsize=(6, 6))
        ax.plot([0, 1], [0, 1], color="grey", linestyle="--", linewidth=1, label="random (AUC 0.5)")
        for name in names[k:k + per_plot]:
            r = ranked[ranked["variable"] == name].iloc[0]
            x = rows[name].to_numpy(dtype=float)
            ok = np.isfinite(x)
            s = x[ok] if r["direction"] == "+" else -x[ok]
            fpr, tpr, _ = metrics.roc_curve_points(y_all[ok], s)
            ax.plot(fpr, tpr, linewidth=1.5, label=f"{name} ({r['direction']}) AUC {r['auc']:.3f}")
        ax.set_xlabel("false positive rate")
        ax.set_ylabel("true positive rate")
        ax.set_title(f"ROC curve of each variable as a classifier ({k // per_plot + 1})")
        ax.legend(loc="lower right", fontsize=7)
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        path = out_dir / f"roc_{k // per_plot + 1:02d}.png"
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def _cell(v: object) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    return fmt(v, ".4g", missing="")


_COLUMNS = ["variable", "paper", "n", "missing_pct", "mean", "std", "median", "p1", "p99", "auc", "auc_lo", "auc_hi",
            "direction", "n_goal", "n_no_goal", "selected", "dropped_why"]


def analyze(df: pd.DataFrame, out_dir: str | Path, *, min_auc_distance: float = MIN_AUC_DISTANCE, n_boot: int = 1000,
            seed: int = 0, per_plot: int = 6, include_set_plays: bool = False, max_missing: float = MAX_MISSING,
            min_class_rows: int = MIN_CLASS_ROWS) -> Analysis:
    """Writes ``summary.csv``, ``summary.md``, ``roc_NN.png`` and ``index.html`` into `out_dir`."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    table = univariate(df, n_boot=n_boot, seed=seed, min_auc_distance=min_auc_distance,
                       include_set_plays=include_set_plays, max_missing=max_missing, min_class_rows=min_class_rows)
    rows = open_play(df, include_set_plays)
    shots, goals = len(rows), int(rows["goal"].sum())
    table[_COLUMNS].to_csv(out / "summary.csv", index=False)
    figures = _roc_figures(df, table, out, per_plot, include_set_plays) if 0 < goals < shots else []
    selected = list(table.loc[table["selected"], "variable"])
    dropped = list(table.loc[~table["selected"], "variable"])
    n_all = len(table)
    excluded = len(df) - shots
    head = [
        "# Univariate analysis of the shot variables",
        "",
        f"Shots analysed: {shots} ({goals} goals, {shots - goals} not goals; goal rate "
        f"{(goals / shots if shots else float('nan')):.3f}). Left out: {excluded} rows (own goals, shoot-out kicks"
        f"{'' if include_set_plays else ', set-play kicks'}).",
        "",
        selection_rule(min_auc_distance, max_missing, min_class_rows)
        + f" {len(selected)} of {n_all} kept (the paper: 25 -> 22).",
        f"Dropped: {', '.join(dropped) if dropped else 'none'}.",
        "",
        HANDLING,
        "",
    ]
    if shots - goals < 30 or goals < 30:
        head += [f"Caution: with {min(goals, shots - goals)} shots in the smaller class, AUCs and their CIs are rough.", ""]
    md_rows = ["| " + " | ".join(_COLUMNS) + " |", "|" + "---|" * len(_COLUMNS)]
    for _, r in table.iterrows():
        md_rows.append("| " + " | ".join(_cell(r[c]) for c in _COLUMNS) + " |")
    figs_md = [f"![ROC curves {i + 1}]({p.name})" for i, p in enumerate(figures)]
    (out / "summary.md").write_text("\n".join(head + md_rows + [""] + figs_md) + "\n")
    cells = "".join(f"<th>{html.escape(c)}</th>" for c in _COLUMNS)
    body = "".join(
        "<tr" + ("" if r["selected"] else ' class="dropped"') + ">"
        + "".join(f"<td>{html.escape(_cell(r[c]))}</td>" for c in _COLUMNS) + "</tr>"
        for _, r in table.iterrows())
    imgs = "".join(f'<img src="{html.escape(p.name)}" alt="ROC curves {i + 1}">' for i, p in enumerate(figures))
    paras = "".join(f"<p>{html.escape(line)}</p>" for line in head[2:] if line)
    (out / "index.html").write_text(
        "<!doctype html><html><head><meta charset='utf-8'><title>goalmine: univariate analysis</title>"
        "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;font-size:13px}"
        "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}tr.dropped{color:#999}"
        "img{max-width:45%;margin:4px}</style></head><body><h1>Univariate analysis of the shot variables</h1>"
        f"{paras}<table><tr>{cells}</tr>{body}</table><div>{imgs}</div></body></html>\n")
    return Analysis(table=table, selected=selected, dropped=dropped, shots=shots, goals=goals, figures=figures,
                    out_dir=out)
