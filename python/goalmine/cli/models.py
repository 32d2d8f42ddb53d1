"""``goalmine train``, ``goalmine evaluate`` and ``goalmine export-cpp``: shot models."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from goalmine.cli.app import app, err, out, run
from goalmine.cli.progress import step


@app.command("train")
def train_cmd(
    data: Annotated[Path, typer.Argument(help="Shot dataset (Parquet, goalmine schema 1).")],
    model: Annotated[str, typer.Option(help="paper-mlp, kok-lda, logreg or gbm.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Model file to write (JSON).")],
    features: Annotated[str, typer.Option(
        help="selected (the analysis' list, else the paper's raw set minus time), all, or a comma-separated "
             "list; kok-lda always uses Kok's two variables.")] = "selected",
    seed: Annotated[int, typer.Option(min=0, help="Seed of the test split by match and of training.")] = 0,
    calibration: Annotated[str | None, typer.Option(
        help="none, platt or isotonic (default: none for paper-mlp, kok-lda and gbm; isotonic for logreg).")] = None,
    include_flagged: Annotated[bool, typer.Option(
        help="Also train on own goals, set plays and shoot-out kicks.")] = False,
) -> None:
    """Train a shot model on the training matches (a quarter of the matches is kept out for evaluate)."""
    from goalmine.models import train

    with step(f"training {model} on {data}"):
        est, doc = run(lambda: train(data, model, features=features, seed=seed, calibration=calibration,
                                     include_flagged=include_flagged))
    output.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
    t = doc["training"]
    extra = f", {t['epochs']} epochs (best {t['best_epoch']})" if "epochs" in t else ""
    err.print(f"wrote {output}: {doc['kind']}, {len(doc['features'])} features, {t['rows']} shots "
              f"({t['goals']} goals) from {len(t['train_matches'])} matches, {t['fit_seconds']:.2f} s{extra}",
              highlight=False)


@app.command("evaluate")
def evaluate_cmd(
    models: Annotated[list[Path], typer.Argument(help="Model files (JSON) to compare.")],
    data: Annotated[Path, typer.Option(help="Shot dataset (Parquet).")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Report directory (index.html and PNGs).")],
    seed: Annotated[int, typer.Option(min=0, help="Seed of the test split (the one given to train).")] = 0,
    split: Annotated[str, typer.Option(
        help="match: the held-out quarter of the matches; all: every shot (data no model was trained on).")] = "match",
    n_boot: Annotated[int, typer.Option(min=10, help="Bootstrap resamples for the AUC interval.")] = 1000,
    as_json: Annotated[bool, typer.Option("--json", help="Print the metrics as JSON.")] = False,
) -> None:
    """Compare models on one independent test set: AUC (95% CI), KS2, Brier, log loss, ECE; figures."""
    from rich.markup import escape

    from goalmine.models._evaluate import evaluate, write_report

    with step("scoring the test set"):
        ev = run(lambda: evaluate([str(m) for m in models], data, seed=seed, split=split, n_boot=n_boot))
    page = write_report(ev, output)
    for w in ev.warnings:
        err.print(f"[yellow]warning[/]: {w}", highlight=False)
    if as_json:
        typer.echo(json.dumps(ev.to_json()))
        return
    table = Table(title=f"{ev.n_test} test shots, {ev.n_test_matches} matches ({ev.split} split, seed {ev.seed})")
    for col in ("model", "AUC", "95% CI", "KS2", "Brier", "log loss", "ECE"):
        table.add_column(col, justify="right")
    for r in ev.results:
        table.add_row(escape(r.label), f"{r.auc:.3f}", f"{r.auc_ci[0]:.3f}-{r.auc_ci[1]:.3f}", f"{r.ks2:.3f}",
                      f"{r.brier:.4f}", f"{r.log_loss:.4f}", f"{r.ece:.4f}")
    out.print(table)
    err.print(f"wrote {page}", highlight=False)


@app.command("export-cpp")
def export_cpp_cmd(
    model: Annotated[Path, typer.Argument(help="Model file (JSON).")],
    output: Annotated[Path, typer.Option("-o", "--output", help="C++17 header to write.")],
    namespace: Annotated[str, typer.Option(help="C++ namespace of the constants.")] = "goalmine_shot_model",
) -> None:
    """Write a model as one self-contained C++17 header: goalmine_shot_score(const double* features)."""
    from goalmine.models import export_cpp, load_model

    doc = run(lambda: load_model(model))
    try:
        text = export_cpp(doc, namespace=namespace)
    except ValueError as e:
        err.print(f"[bold red]error[/]: {e}", highlight=False)
        raise typer.Exit(code=2) from None
    output.write_text(text)
    err.print(f"wrote {output} ({len(doc['features'])} features, {doc['kind']})", highlight=False)
