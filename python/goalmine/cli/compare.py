"""``goalmine compare`` and ``goalmine view``: the engine next to real logs, and one match replayed in a page."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from goalmine._format import fmt
from goalmine.cli.app import PROFILE_HELP, app, comma_list, err, out, run, workers_or_default
from goalmine.cli.progress import bars, step


@app.command("compare")
def compare_cmd(
    real: Annotated[list[Path], typer.Argument(help="Real rcssserver game logs or directories of them.")],
    engine_teams: Annotated[str | None, typer.Option(
        help="Play a round robin of these presets (comma-separated; one name: it plays itself) with logs, "
             "as the engine side.")] = None,
    rounds: Annotated[int, typer.Option(min=1, help="With --engine-teams: each pair meets this many times a side.")] = 5,
    engine_logs: Annotated[list[Path] | None, typer.Option(help="Engine logs already written (repeatable).")] = None,
    engine_shots: Annotated[Path | None, typer.Option(
        help="An engine shots table (Parquet) instead of engine logs; the match and goalie sections are left out.")] = None,
    model: Annotated[Path | None, typer.Option(help="A model file whose calibration on the real shots to report.")] = None,
    output: Annotated[Path | None, typer.Option("--output", "-o", help="Write index.html, compare.json and "
                                                "PNG plots here (and the engine logs under engine-logs/).")] = None,
    seed: Annotated[int, typer.Option(min=0, help="Base seed of the engine tournament and the bootstraps.")] = 1,
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    workers: Annotated[int | None, typer.Option(min=1, help="Threads (default: every core).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the comparison as JSON.")] = False,
    replays: Annotated[bool, typer.Option(help="With -o: a replay page (goalmine view) of each side's match with "
                                          "the most shots, linked side by side.")] = True,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
) -> None:
    """The engine next to real logs: P(goal) by reach margin and distance, shot distances, AUCs,
    the goalie's position, per-match statistics, a model's calibration."""
    from goalmine import compare, play

    n_workers = workers_or_default(workers)
    engine_paths: list[Path] = list(engine_logs or [])
    with bars() as display:
        if engine_teams:
            names = comma_list(engine_teams)
            names = names * 2 if len(names) == 1 else names
            total = rounds * len(names) * (len(names) - 1)
            bar = display.add(f"engine: {total} matches of {', '.join(sorted(set(names)))}", total=total)
            if output is not None:
                log_dir = output / "engine-logs"
            else:
                import tempfile

                log_dir = Path(tempfile.mkdtemp(prefix="goalmine-compare-"))
            matches = run(lambda: play.play_tournament(names, rounds, seed, n_workers, profile, log_dir, True, bar,
                                                       cycles))
            # This run's logs only: a directory reused with -o still holds an earlier run's matches.
            engine_paths += [Path(m.result.rcg) for m in matches if m.result.rcg is not None]
        comparing = display.add("comparing")
        result = run(lambda: compare.compare(
            real, engine_logs=engine_paths, engine_shots=engine_shots, model=model, out_dir=output,
            workers=n_workers, seed=seed, replays=replays, progress=comparing.describe))
    if as_json:
        typer.echo(json.dumps(result.to_json_dict(), default=float))
        return
    t = Table(title="P(goal) by the goalie's reach margin (open play; 95% Wilson intervals)")
    for col in ("reach margin", "real", "95% interval", "engine", "95% interval "):
        t.add_column(col, justify="left" if col == "reach margin" else "right")
    for row in result.reach_coarse.itertuples():
        cells = []
        for who in ("real", "engine"):
            shots, goals = getattr(row, f"{who}_shots"), getattr(row, f"{who}_goals")
            if shots == 0:  # no shot in the bin: no rate, no interval
                cells += [f"{goals}/{shots}", "-"]
            else:
                cells += [f"{goals}/{shots} = {getattr(row, f'{who}_rate'):.2f}",
                          f"{getattr(row, f'{who}_low'):.2f}-{getattr(row, f'{who}_high'):.2f}"]
        t.add_row(str(row.bin), *cells)
    out.print(t)
    for check in result.checks:
        mark = "[green]inside[/]" if check["passed"] else "[red]outside[/]"
        out.print(f"{check['check']}: engine {check['engine']} {mark} the real 95% interval, {check['real']}",
                  highlight=False)
    summary = result.to_json_dict()
    for who in ("real", "engine"):
        s = summary[who]
        out.print(f"{who}: {s['open_play_shots']} open-play shots, goal rate "
                  f"{fmt(s['goal_rate'], '.2f', missing='-')}, {fmt(s['share_within_15m'], '.2f', missing='-')} "
                  f"within 15 m, median {fmt(s['median_distance'], '.1f', missing='-')} m",
                  highlight=False)
    for who in ("real", "engine"):
        byline = result.angle.iloc[-1]
        shots, goals = int(byline[f"{who}_shots"]), int(byline[f"{who}_goals"])
        moving = summary[who]["goalie_moving_when_held_within_25m"]
        out.print(f"{who}: {fmt(byline[f'{who}_share'], '.0%', missing='-')} of the shots from the byline "
                  f"({byline['bin']} deg off the goal axis), {goals}/{shots} scored; goalie on the move in "
                  f"{fmt(moving, '.0%', missing='-')} of the cycles an opponent has the ball within 25 m",
                  highlight=False)
    if result.calibration is not None:
        c = result.calibration
        out.print(f"model {c['model']} on {c['shots']} real shots: mean predicted {c['mean_predicted']:.3f} vs observed "
                  f"{c['observed_rate']:.3f}; ECE {c['ece']:.3f} (a calibrated model: <= {c['ece_chance_95']:.3f} in "
                  f"95% of draws); AUC {c['auc']:.3f}", highlight=False)
    if output is not None:
        err.print(f"wrote {output / 'index.html'} and {output / 'compare.json'}", highlight=False)




@app.command("view")
def view_cmd(
    file: Annotated[Path, typer.Argument(help="Game log (.rcg or .rcg.gz, any version; real or engine).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="HTML file to write (default: FILE's name + .html, here).")] = None,
    shots: Annotated[Path | None, typer.Option(help="Shot table (Parquet) to show; default: mine the log's shots now.")] = None,
    model: Annotated[Path | None, typer.Option(help="Model file: score the targets and shots; the paper's policy decides.")] = None,
    lenient: Annotated[bool, typer.Option(help="Skip malformed records and show what a truncated log holds.")] = False,
    open_page: Annotated[bool, typer.Option("--open", help="Open the page in the default browser.")] = False,
) -> None:
    """One self-contained HTML replay of a match with its shots and the paper policy's view of each."""
    from goalmine import view

    name = file.name.removesuffix(".gz").removesuffix(".rcg")
    target = output or Path(f"{name}.html")
    with step(f"building the replay of {file.name}"):
        replay = run(lambda: view.write_replay(file, target, shots=shots, model=model, lenient=lenient))
    for w in replay.warnings:
        err.print(f"[yellow]warning[/]: {w}", highlight=False)
    size = target.stat().st_size
    out.print(f"{target}: {replay.frames} frames, {replay.shots} shots, {size / 1e6:.2f} MB", highlight=False)
    if open_page:
        import webbrowser
        webbrowser.open(target.resolve().as_uri())
