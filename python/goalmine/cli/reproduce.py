"""``goalmine reproduce``: the paper end to end, with the headline figures next to the paper's."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from goalmine.cli.app import PROFILE_HELP, app, err, out, run
from goalmine.cli.progress import bars


@app.command("reproduce")
def reproduce_cmd(
    output: Annotated[Path, typer.Option("-o", "--output", help="Directory of the run; index.html is the report.")] = Path(
        "out/reproduce"),
    quick: Annotated[bool, typer.Option(help="A smoke run of every step (84 matches, 10-match experiments; CI).")] = False,
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    workers: Annotated[int | None, typer.Option(min=1, help="Matches played at once (default: every core).")] = None,
    seed: Annotated[int, typer.Option(min=0, max=2**31 - 1, help="One seed for every step (tournament, split, models, "
                                      "bootstraps, experiments).")] = 0,
) -> None:
    """The paper end to end: tournament with live shot mining, analysis, four models, evaluation, two experiments."""
    from goalmine import reproduce
    from goalmine.experiment import PAPER_TABLE2

    cfg = (reproduce.ReproduceConfig.quick if quick else reproduce.ReproduceConfig.full)(
        profile=profile, seed=seed, workers=workers)
    with bars() as display:
        def step(description: str, total: int | None) -> Callable[[int], None]:
            if not err.is_terminal:  # a log of the steps instead of the bars
                err.print(f"==> {description}", highlight=False)
            bar = display.add(description, total=total)

            def advance(done: int) -> None:  # a step of unknown length is one unit of work, done when it reports
                bar(done if total is not None else 1, total if total else 1)

            return advance

        result = run(lambda: reproduce.run(cfg, output, progress=step))
    q = result.detection
    table = Table(title=f"goalmine reproduce{' --quick' if quick else ''} (profile {profile}, seed {seed})")
    table.add_column("")
    table.add_column("ours", justify="right")
    table.add_column("paper", justify="right")
    table.add_row("matches / shots", f"{result.matches} / {result.shots}", f"- / ~{reproduce.PAPER['kicks']}")
    table.add_row("shots per match, goal rate", f"{result.shots / max(result.matches, 1):.1f}, {result.goal_rate:.3f}", "")
    table.add_row("detector precision / recall (vs intents)", f"{q.precision:.3f} / {q.recall:.3f}", "")
    table.add_row("variables kept", str(len(result.selected)), f"{reproduce.PAPER['selected']} of "
                                                                 f"{reproduce.PAPER['variables']}")
    for r in result.evaluation:
        if r["name"].endswith("[uncalibrated]"):
            continue
        paper = f"{reproduce.PAPER['auc']} / {reproduce.PAPER['ks2']}" if r["model"] == "paper-mlp" else ""
        table.add_row(f"{r['name']}: test AUC / KS2", f"{r['auc']:.3f} / {r['ks2']:.3f}", paper)
    for key, exp in result.experiments.items():
        a, b = exp["results"]["a"], exp["results"]["b"]
        table.add_row(f"{key}: goals {exp['a_name']} - {exp['b_name']}", f"{a['goals']} - {b['goals']}",
                      f"{PAPER_TABLE2.a.goals} - {PAPER_TABLE2.b.goals}" if key == "experiment1" else "")
    for r in result.kok_sweep[1:]:
        table.add_row(f"experiment1, Kok threshold {r['threshold']:g}: goals/match paper - kok",
                      f"{r['paper_goals_per_match']:.2f} - {r['kok_goals_per_match']:.2f}", "")
    table.add_row("seconds", f"{result.seconds['total']:.0f}", "")
    out.print(table)
    for n in result.notes:
        err.print(f"[yellow]note[/]: {n}", highlight=False)
    err.print(f"report: {result.index}", highlight=False)

