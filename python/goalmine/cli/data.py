"""``goalmine extract``, ``goalmine analyze`` and ``goalmine log``: from logs to a shot table and its statistics."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from goalmine import _core
from goalmine.cli.app import app, err, log_app, out, run
from goalmine.cli.progress import bars, step
from goalmine.selection import MAX_MISSING, MIN_AUC_DISTANCE, MIN_CLASS_ROWS


@app.command("extract")
def extract_cmd(
    logs_: Annotated[list[Path], typer.Argument(metavar="LOGS...", help="Game logs (.rcg, .rcg.gz) or directories of them.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Shot table (Parquet); blocked kicks go beside it "
                                         "as <stem>-blocked.parquet.")] = Path("shots.parquet"),
    workers: Annotated[int, typer.Option(min=0, help="Rust threads (0: one per core).")] = 0,
    margin: Annotated[float, typer.Option(min=0.0, help="A kick is goal-directed when its straight path crosses "
                                          "the goal line within the posts plus this margin (m).")] = _core.DEFAULT_MARGIN,
    sigma: Annotated[str, typer.Option(help="Kick-noise model of p_inside_posts: kok (A="
                                       f"{_core.KOK_SIGMA_A:g}, D_max={_core.KOK_SIGMA_D_MAX:g}) or refit "
                                       "(to each log's physics in goalmine's engine).")] = "kok",
    lenient: Annotated[bool, typer.Option(help="Skip malformed records with a warning instead of failing.")] = False,
    min_goal_line_speed: Annotated[float, typer.Option(
        help="A kick at the goal counts only if its noise-free ball would still move this fast (m/cycle) when it "
             "reaches the goal line (speed - 0.06 x distance): drops passes and long balls that merely head at "
             "the goal. 0: the paper's rule as written.")] = _core.DEFAULT_MIN_GOAL_LINE_SPEED,
) -> None:
    """Find the shots of game logs (the paper's rule) and write them, with their variables, as Parquet."""
    from goalmine import analysis as analysis_mod
    from goalmine import data

    paths = data.expand_log_paths(logs_)
    if not paths:
        err.print("[bold red]error[/]: no game logs (.rcg, .rcg.gz) found", highlight=False)
        raise typer.Exit(code=2)
    with bars(transient=True) as display:
        bar = display.add("extracting shots", total=len(paths))

        def tick(done: int, total: int, path: str) -> None:
            bar(done)
            bar.describe(f"extracting shots ({Path(path).name})")

        ex = run(lambda: data.extract(paths, margin=margin, workers=workers, progress=tick, lenient=lenient,
                                      sigma=sigma, min_goal_line_speed=min_goal_line_speed))
    shots_path, blocked_path = data.write_shots(ex.shots, output, ex.blocked)
    shots = ex.shots
    open_play = analysis_mod.open_play(shots)
    warnings = sum(len(f["warnings"]) for f in ex.files)
    table = Table(title=f"shots in {len(paths)} log(s)")
    table.add_column("")
    table.add_column("count", justify="right")
    rate = f"{shots.goal.mean():.3f}" if len(shots) else "-"
    rate_open = f"{open_play.goal.mean():.3f}" if len(open_play) else "-"
    for name, value in (
        ("files", len(paths)), ("frames", sum(int(f["frames"]) for f in ex.files)), ("shots", len(shots)),
        ("goals (label 1)", int(shots.goal.sum())), ("goal rate", rate), ("open-play shots", len(open_play)),
        ("open-play goal rate", rate_open), ("set-play shots", int(shots.set_play.sum())),
        ("shoot-out kicks", int(shots.penalty_shootout.sum())), ("own goals", int(shots.own_goal.sum())),
        ("blocked kicks", len(ex.blocked)),
        ("kicks confirmed by an rcl", f"{sum(int(f['rcl_confirmed']) for f in ex.files)}/"
                                      f"{sum(int(f['shots']) + int(f['blocked']) for f in ex.files if f['rcl'])}"),
        ("warnings", warnings), ("files with errors", len(ex.errors)),
    ):
        table.add_row(name, str(value))
    out.print(table)
    for f in ex.errors:
        err.print(f"[bold red]error[/] {f['path']}: {f['error']}", highlight=False)
    for f in ex.files:
        for w in f["warnings"]:
            err.print(f"[yellow]warning[/] {f['path']}: {w}", highlight=False)
    err.print(f"wrote {shots_path} and {blocked_path}", highlight=False)
    if len(ex.errors) == len(paths):
        raise typer.Exit(code=2)


@app.command("analyze")
def analyze_cmd(
    shots: Annotated[Path, typer.Argument(help="Shot table written by `goalmine extract`.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Directory for summary.md, summary.csv, PNGs, "
                                         "index.html.")] = Path("analysis"),
    min_auc_distance: Annotated[float, typer.Option(min=0.0, max=0.5, help="Keep a variable when |AUC - 0.5| is at "
                                                    "least this.")] = MIN_AUC_DISTANCE,
    bootstrap: Annotated[int, typer.Option(min=0, help="Bootstrap resamples for the AUC's 95% CI.")] = 1000,
    seed: Annotated[int, typer.Option(min=0, help="Seed of the bootstrap.")] = 0,
    include_set_plays: Annotated[bool, typer.Option(help="Also analyse set-play kicks.")] = False,
    max_missing: Annotated[float, typer.Option(min=0.0, max=1.0, help="A variable with more than this fraction of "
                                               "its values missing is not selectable.")] = MAX_MISSING,
    min_class_rows: Annotated[int, typer.Option(min=0, help="A variable with fewer non-missing rows than this in "
                                                "either class is not selectable.")] = MIN_CLASS_ROWS,
) -> None:
    """Univariate analysis (the paper's III.B): statistics, oriented ROC AUC with CI, ROC figures, selection."""
    from goalmine import analysis as analysis_mod
    from goalmine import data

    try:
        df = data.read_shots(shots)
    except (OSError, ValueError) as e:
        err.print(f"[bold red]error[/]: {e}", highlight=False)
        raise typer.Exit(code=2) from None
    with step(f"analysing {len(df)} shots"):
        result = analysis_mod.analyze(df, output, min_auc_distance=min_auc_distance, n_boot=bootstrap, seed=seed,
                                      include_set_plays=include_set_plays, max_missing=max_missing,
                                      min_class_rows=min_class_rows)
    table = Table(title=f"{result.shots} shots, {result.goals} goals; {len(result.selected)} of "
                        f"{len(result.table)} variables kept (|AUC - 0.5| >= {min_auc_distance}, <= "
                        f"{100 * max_missing:g}% missing, >= {min_class_rows} rows per class)")
    for col in ("variable", "missing %", "median", "AUC", "95% CI", "dir", "kept"):
        table.add_column(col, justify="right")
    for _, r in result.table.iterrows():
        ci = "" if r["auc_lo"] != r["auc_lo"] else f"{r['auc_lo']:.3f}-{r['auc_hi']:.3f}"
        table.add_row(str(r["variable"]), f"{r['missing_pct']:.1f}", f"{r['median']:.3g}",
                      "" if r["auc"] != r["auc"] else f"{r['auc']:.3f}", ci, str(r["direction"]),
                      "yes" if r["selected"] else "no")
    out.print(table)
    err.print(f"wrote {output}/summary.md, summary.csv, index.html and {len(result.figures)} figure(s)", highlight=False)


@log_app.command("info")
def log_info_cmd(
    files: Annotated[list[Path], typer.Argument(help="Game logs (.rcg or .rcg.gz).")],
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object per file, one per line.")] = False,
    lenient: Annotated[bool, typer.Option(help="Skip malformed records with a warning instead of failing.")] = False,
) -> None:
    """Version, teams, score, frames, cycles, goals, kicks, catches, tackles and warnings of each log."""
    from goalmine.cli.log_info import print_log_info

    code = print_log_info(files, as_json=as_json, lenient=lenient)
    if code:
        raise typer.Exit(code=code)
