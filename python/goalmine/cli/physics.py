"""``goalmine physics`` and ``goalmine bench``: the engine measured against physics and real logs."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, cast

import typer
from rich.table import Table

from goalmine import _core
from goalmine._format import fmt
from goalmine.cli.app import PROFILE_HELP, bench_app, comma_list, err, out, physics_app, run, workers_or_default
from goalmine.cli.progress import bars, step


@physics_app.command("kick-noise")
def kick_noise_cmd(
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    trials: Annotated[int, typer.Option(min=2, help="Number of kicks.")] = 2000,
    seed: Annotated[int, typer.Option(min=0, help="Seed of the engine's RNG (same seed, same numbers).")] = 1,
    source: Annotated[str, typer.Option(
        help="kick: a real (kick 100 0), kick and ball noise; trainer: ball velocity set, ball noise only.")] = "kick",
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON instead of a table.")] = False,
    plot: Annotated[Path | None, typer.Option(help="Write a PNG plot of the curves to this file.")] = None,
) -> None:
    """Lateral spread of a full kick at 5..40 m: engine std vs Kok's sigma(d) and the refit."""
    from goalmine.physics import DEFAULT_DISTANCES, KickSource, kick_noise, plot_kick_noise

    with step(f"kicking {trials} balls ({profile}, {source})"):
        # `source` is validated in Rust, so that there is one error path; cast only narrows the type.
        report = run(lambda: kick_noise(profile, trials, seed, DEFAULT_DISTANCES, cast(KickSource, source)))
    if plot is not None:
        with step(f"plotting to {plot}"):
            plot_kick_noise([report], plot)
    if as_json:
        typer.echo(json.dumps(report.to_dict()))
    else:
        table = Table(title=f"kick noise, profile {report.profile}, {report.trials} trials, source {report.source}")
        for col in ("d (m)", "engine std (m)", "Kok sigma (m)", "refit (m)", "reached"):
            table.add_column(col, justify="right")
        for d, s, k, f, n in zip(report.distances, report.std, report.kok, report.refit(), report.reached):
            table.add_row(f"{d:g}", f"{s:.3f}", f"{k:.3f}", f"{f:.3f}", str(n))
        out.print(table)
        out.print(f"refit: sigma(d) = -{report.fit_a:.4f} ln(1 - d/{report.d_max:.2f})   "
                  f"(Kok: A = {_core.KOK_SIGMA_A:g}, D_max = {_core.KOK_SIGMA_D_MAX:g})",
                  highlight=False)
    if plot is not None:
        err.print(f"wrote {plot}", highlight=False)


@physics_app.command("replay")
def replay_cmd(
    logs_in: Annotated[list[Path], typer.Argument(
        metavar="RCG [RCL] ...", help="Game logs, each followed by its command log or with the .rcl[.gz] beside it; "
                                      "directories of logs.")],
    draws: Annotated[int, typer.Option(min=2, help="Engine draws per cycle.")] = 200,
    seed: Annotated[int, typer.Option(min=0, help="Seed of the draws (same seed, same report).")] = 1,
    threads: Annotated[int, typer.Option(min=0, help="Worker threads (0 = every core).")] = 0,
    all_modes: Annotated[bool, typer.Option(help="Replay every play mode, not only play_on.")] = False,
    set_param: Annotated[list[str] | None, typer.Option(
        "--set", help="NAME=VALUE: change an engine parameter against the log's (repeatable).")] = None,
    position_rounding: Annotated[bool, typer.Option(
        help="Draw the printed rounding of positions afresh in every draw (off: printed positions taken as exact).")] = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON instead of tables.")] = False,
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Write report.json, table.md and PIT "
                                                                        "histograms (PNG) to this directory.")] = None,
) -> None:
    """Every cycle of real matches replayed through the engine: where the recorded next frame falls in its draws."""
    from goalmine import replay as replay_mod

    pairs, skipped = replay_mod.pair_logs(logs_in)
    for w in skipped:
        err.print(f"[yellow]warning[/]: {w}", highlight=False)
    if not pairs:
        err.print("[bold red]error[/] (no_logs): no game log with its command log", highlight=False)
        raise typer.Exit(code=2)
    overrides: list[tuple[str, str]] = []
    for kv in set_param or []:
        name, sep, value = kv.partition("=")
        if not sep:
            raise typer.BadParameter(f"--set {kv}: expected NAME=VALUE")
        overrides.append((name.strip(), value.strip()))
    with bars() as display:
        bar = display.add(f"replaying {len(pairs)} match(es), {draws} draws per cycle")
        report = run(lambda: replay_mod.replay(pairs, draws, seed, threads, all_modes, overrides, bar,
                                               position_rounding))
    for w in report.warnings:
        err.print(f"[yellow]warning[/]: {w}", highlight=False)
    table_md = _replay_markdown(report)
    if output is not None:
        output.mkdir(parents=True, exist_ok=True)
        (output / "report.json").write_text(json.dumps(report.to_dict(), indent=1))
        (output / "table.md").write_text(table_md)
        with step(f"plotting to {output}"):
            replay_mod.plot_pit_histograms(report, output)
        err.print(f"wrote {output}/report.json, table.md, pit_*.png", highlight=False)
    if as_json:
        typer.echo(json.dumps(report.to_dict()))
        return
    table = Table(title=f"one-step replay: {report.cycles} cycles of {len(pairs)} match(es), {draws} draws")
    for col in ("group", "samples", "KS D", "p", "outside 99 %", "mean err", "mean |err|", "worst |err|", "mean |z|"):
        table.add_column(col, justify="right")
    for g in report.groups:
        bad = g["samples"] >= 500 and (g["ks_d"] > replay_mod.CALIBRATED_KS_D
                                       or g["outside_99"] > replay_mod.CALIBRATED_OUTSIDE_99)
        name = f"[red]{g['name']}[/]" if bad else g["name"]
        table.add_row(name, str(g["samples"]), f"{g['ks_d']:.4f}", f"{g['ks_p']:.3g}", f"{100 * g['outside_99']:.2f} %",
                      f"{g['mean_error']:+.5f}", f"{g['mean_abs_error']:.5f}", f"{g['worst_abs_error']:.4f}",
                      fmt(g["mean_abs_z"], ".3f", missing="-"))
    out.print(table)
    checks = Table(title="deterministic quantities (exact to the printed precision)")
    for col in ("check", "samples", "exact", "worst diff", "worst case"):
        checks.add_column(col, justify="right")
    for c in report.checks:
        case = c["worst"]
        where = (f"{case['match']} t={case['time']} {case['object']}: {case['predicted']:.4f} vs {case['actual']:.4f}"
                 if case else "")
        checks.add_row(c["check"], str(c["samples"]), f"{100 * c['share_exact']:.3f} %", f"{c['worst_diff']:.4g}",
                       where)
    out.print(checks)
    worst = Table(title="most surprising cycles")
    for col in ("match", "cycle", "object", "group", "coord", "predicted", "std", "actual", "PIT"):
        worst.add_column(col, justify="right")
    for row in report.worst[:15]:
        worst.add_row(row["match"], str(row["time"]), row["object"], row["group"], row["quantity"],
                      f"{row['predicted']:.4f}", f"{row['std']:.4f}", f"{row['actual']:.4f}",
                      fmt(row["pit"], ".4f", missing="-"))
    out.print(worst)


def _replay_markdown(report: Any) -> str:
    lines = [f"# One-step replay: {report.cycles} cycles, {report.data['draws']} draws, seed {report.data['seed']}", "",
             "| group | samples | KS D | p | outside 99 % | mean err | mean abs err | worst abs err | mean abs z |",
             "|---|---|---|---|---|---|---|---|---|"]
    for g in report.groups:
        lines.append(f"| {g['name']} | {g['samples']} | {g['ks_d']:.4f} | {g['ks_p']:.3g} | "
                     f"{100 * g['outside_99']:.2f} % | {g['mean_error']:+.5f} | {g['mean_abs_error']:.5f} | "
                     f"{g['worst_abs_error']:.4f} | {fmt(g['mean_abs_z'], '.3f', missing='-')} |")
    lines += ["", "| check | samples | exact | worst diff |", "|---|---|---|---|"]
    for c in report.checks:
        lines.append(f"| {c['check']} | {c['samples']} | {100 * c['share_exact']:.3f} % | {c['worst_diff']:.4g} |")
    lines += ["", "| match | cycle | object | group | coord | predicted | std | actual | PIT |",
              "|---|---|---|---|---|---|---|---|---|"]
    for w in report.worst:
        lines.append(f"| {w['match']} | {w['time']} | {w['object']} | {w['group']} | {w['quantity']} | "
                     f"{w['predicted']:.4f} | {w['std']:.4f} | {w['actual']:.4f} | {fmt(w['pit'], '.4f', missing='-')} |")
    return "\n".join(lines) + "\n"


@bench_app.command("goalie")
def bench_goalie_cmd(
    preset: Annotated[str, typer.Option(help="Comma-separated presets whose goalie faces the shots.")] = "mid",
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    distances: Annotated[str | None, typer.Option(help="Comma-separated ball distances to the goal centre (m); "
                                                  "default: goalmine.bench.DEFAULT_BENCH_DISTANCES.")] = None,
    shots: Annotated[int, typer.Option(min=1, help="Shots per distance.")] = 200,
    seed: Annotated[int, typer.Option(min=0, help="Seed of the shots (same seed, same report).")] = 0,
    workers: Annotated[int | None, typer.Option(min=1, help="Shots run at once (default: every core).")] = None,
    side: Annotated[str, typer.Option(help="The goal the goalie defends: left or right (the same shots, mirrored).")] =
        "left",
    max_angle: Annotated[float, typer.Option(min=0.0, max=89.0, help="Shots come from within this angle (deg) of the "
                                             "goal axis; 80-85 adds the tight-angle shots from beside the goal "
                                             "that real attacks end with.")] = 50.0,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON (one object per preset) instead of tables.")] = False,
    plot: Annotated[Path | None, typer.Option(help="Write a PNG plot of efficiency by distance to this file.")] = None,
) -> None:
    """Full-power shots at a preset's goalie: goals, saves and efficiency against the physics bound of a save."""
    from goalmine.bench import DEFAULT_BENCH_DISTANCES, bench_goalie, plot_goalie_bench

    names = comma_list(preset)
    try:
        ds = list(DEFAULT_BENCH_DISTANCES) if distances is None else [float(d) for d in distances.split(",") if d.strip()]
    except ValueError:
        raise typer.BadParameter(f"expected comma-separated numbers, got {distances!r}", param_hint="--distances")
    n_workers = workers_or_default(workers)
    reports = []
    with bars() as display:
        for name in names:
            bar = display.add(f"{name}: {shots * len(ds)} shots", total=shots * len(ds))
            reports.append(run(lambda: bench_goalie(name, distances=ds, shots=shots, seed=seed, profile=profile,
                                                    workers=n_workers, goalie_side=side, max_angle_deg=max_angle,
                                                    progress=bar)))
    if plot is not None:
        plot_goalie_bench(reports, plot)
    for report in reports:
        if as_json:
            typer.echo(json.dumps(report.to_dict()))
            continue
        place = report.goalie_depth().set_index("distance")
        t = Table(title=f"goalie of {report.preset} ({report.profile}, {side} goal, within {max_angle:g} deg), seed {seed}")
        for col in ("d (m)", "shots", "on target", "saveable", "saved", "goals", "caught", "cleared", "out",
                    "efficiency", "goalie depth / |y| (m)"):
            t.add_column(col, justify="right")
        for r in report.rows.itertuples(index=False):
            where = place.loc[r.distance]
            t.add_row(f"{r.distance:g}", str(r.shots), str(r.on_target), str(r.saveable), str(r.saved), str(r.goals),
                      str(r.caught), str(r.cleared), str(r.out), f"{r.efficiency:.3f}",
                      f"{where.depth:.1f} / {where.abs_y:.1f}")
        out.print(t)
    if plot is not None:
        err.print(f"wrote {plot}", highlight=False)

