"""The ``goalmine`` command line (typer + rich)."""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, TypeVar, cast

import typer
from rich.console import Console
from rich.progress import (BarColumn, MofNCompleteColumn, Progress, SpinnerColumn, TaskID, TextColumn,
                           TimeElapsedColumn, TimeRemainingColumn)
from rich.table import Table

from goalmine import _core
from goalmine.errors import GoalmineError
from goalmine.selection import MAX_MISSING, MIN_AUC_DISTANCE, MIN_CLASS_ROWS

if TYPE_CHECKING:
    from goalmine import play

# Each command imports the modules it needs (numpy, pandas, pyarrow, matplotlib behind them) when it
# runs, so that `goalmine --help`, `goalmine version` and every command start at once.

app = typer.Typer(help="goalmine: when and where to shoot in RoboCup Soccer 2D.", no_args_is_help=True,
                  add_completion=False, pretty_exceptions_enable=False)
physics = typer.Typer(help="Physics reports from goalmine's rcssserver-faithful engine.", no_args_is_help=True)
app.add_typer(physics, name="physics")
bench_app = typer.Typer(help="Benchmarks of the engine's teams against physical bounds.", no_args_is_help=True)
app.add_typer(bench_app, name="bench")
log_app = typer.Typer(help="Read rcssserver logs (.rcg any version, .rcl; gzip or not).", no_args_is_help=True)
app.add_typer(log_app, name="log")
team_app = typer.Typer(help="goalmine's team outside goalmine's own matches.", no_args_is_help=True)
app.add_typer(team_app, name="team")

out = Console()
err = Console(stderr=True)
T = TypeVar("T")


@contextmanager
def _step(text: str) -> Iterator[None]:
    """A spinner with elapsed time on stderr while a long step runs (terminals only)."""
    if not err.is_terminal:
        yield
        return
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(),
                  console=err, transient=True) as progress:
        progress.add_task(text, total=None)
        yield


def _run(fn: Callable[[], T]) -> T:
    """Runs ``fn``; a goalmine error becomes a one-line message and exit code 2."""
    try:
        return fn()
    except GoalmineError as e:
        err.print(f"[bold red]error[/] ({e.kind}): {e}", highlight=False)
        raise typer.Exit(code=2) from None
    except OSError as e:  # an output directory that cannot be written, a full disk: no traceback
        where = f" ({e.filename})" if e.filename else ""
        err.print(f"[bold red]error[/] (os_error): {e.strerror or e}{where}", highlight=False)
        raise typer.Exit(code=2) from None


@app.command()
def version() -> None:
    """Print goalmine's version and how the Rust core was built."""
    out.print(f"goalmine {_core.__version__} ({_core.build_profile()} build)", highlight=False)


@physics.command("kick-noise")
def kick_noise_cmd(
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    trials: Annotated[int, typer.Option(min=2, help="Number of kicks.")] = 2000,
    seed: Annotated[int, typer.Option(min=0, help="Seed of the engine's RNG (same seed, same numbers).")] = 1,
    source: Annotated[str, typer.Option(
        help="kick: a real (kick 100 0), kick and ball noise; trainer: ball velocity set, ball noise only.")] = "kick",
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON instead of a table.")] = False,
    plot: Annotated[Path | None, typer.Option(help="Write a PNG plot of the curves to this file.")] = None,
) -> None:
    """Lateral spread of a full kick at 5..40 m: engine std vs Kok's sigma(d) and the refit."""
    from goalmine.physics import DEFAULT_DISTANCES, KickSource, kick_noise, plot_kick_noise

    with _step(f"kicking {trials} balls ({profile}, {source})"):
        # `source` is validated in Rust, so that there is one error path; cast only narrows the type.
        report = _run(lambda: kick_noise(profile, trials, seed, DEFAULT_DISTANCES, cast(KickSource, source)))
    if plot is not None:
        with _step(f"plotting to {plot}"):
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
        out.print(f"refit: sigma(d) = -{report.fit_a:.4f} ln(1 - d/{report.d_max:.2f})   (Kok: A = 1.88, D_max = 45)",
                  highlight=False)
    if plot is not None:
        err.print(f"wrote {plot}", highlight=False)


@physics.command("replay")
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
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=err, transient=not err.is_terminal,
                  disable=not err.is_terminal) as progress:
        task = progress.add_task(f"replaying {len(pairs)} match(es), {draws} draws per cycle", total=None)

        def advance(done: int, total: int) -> None:
            progress.update(task, completed=done, total=total)

        report = _run(lambda: replay_mod.replay(pairs, draws, seed, threads, all_modes, overrides, advance,
                                                position_rounding))
    for w in report.warnings:
        err.print(f"[yellow]warning[/]: {w}", highlight=False)
    table_md = _replay_markdown(report)
    if output is not None:
        output.mkdir(parents=True, exist_ok=True)
        (output / "report.json").write_text(json.dumps(report.to_dict(), indent=1))
        (output / "table.md").write_text(table_md)
        with _step(f"plotting to {output}"):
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
                      _fmt(g["mean_abs_z"], ".3f"))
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
                      f"{row['predicted']:.4f}", f"{row['std']:.4f}", f"{row['actual']:.4f}", _fmt(row["pit"], ".4f"))
    out.print(worst)


def _fmt(v: float | None, spec: str) -> str:
    return "-" if v is None else format(v, spec)


def _replay_markdown(report: Any) -> str:
    lines = [f"# One-step replay: {report.cycles} cycles, {report.data['draws']} draws, seed {report.data['seed']}", "",
             "| group | samples | KS D | p | outside 99 % | mean err | mean abs err | worst abs err | mean abs z |",
             "|---|---|---|---|---|---|---|---|---|"]
    for g in report.groups:
        lines.append(f"| {g['name']} | {g['samples']} | {g['ks_d']:.4f} | {g['ks_p']:.3g} | "
                     f"{100 * g['outside_99']:.2f} % | {g['mean_error']:+.5f} | {g['mean_abs_error']:.5f} | "
                     f"{g['worst_abs_error']:.4f} | {_fmt(g['mean_abs_z'], '.3f')} |")
    lines += ["", "| check | samples | exact | worst diff |", "|---|---|---|---|"]
    for c in report.checks:
        lines.append(f"| {c['check']} | {c['samples']} | {100 * c['share_exact']:.3f} % | {c['worst_diff']:.4g} |")
    lines += ["", "| match | cycle | object | group | coord | predicted | std | actual | PIT |",
              "|---|---|---|---|---|---|---|---|---|"]
    for w in report.worst:
        lines.append(f"| {w['match']} | {w['time']} | {w['object']} | {w['group']} | {w['quantity']} | "
                     f"{w['predicted']:.4f} | {w['std']:.4f} | {w['actual']:.4f} | {_fmt(w['pit'], '.4f')} |")
    return "\n".join(lines) + "\n"


@bench_app.command("goalie")
def bench_goalie_cmd(
    preset: Annotated[str, typer.Option(help="Comma-separated presets whose goalie faces the shots.")] = "mid",
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    distances: Annotated[str | None, typer.Option(help="Comma-separated ball distances to the goal centre (m); "
                                                  "default: goalmine.bench.DEFAULT_BENCH_DISTANCES.")] = None,
    shots: Annotated[int, typer.Option(min=1, help="Shots per distance.")] = 200,
    seed: Annotated[int, typer.Option(min=0, help="Seed of the shots (same seed, same report).")] = 0,
    workers: Annotated[int | None, typer.Option(min=1, help="Shots run at once (default: every core).")] = None,
    side: Annotated[str, typer.Option(help="The goal the goalie defends: left or right (the same shots, mirrored).")] =
        "left",
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON (one object per preset) instead of tables.")] = False,
    plot: Annotated[Path | None, typer.Option(help="Write a PNG plot of efficiency by distance to this file.")] = None,
) -> None:
    """Full-power shots at a preset's goalie: goals, saves and efficiency against the physics bound of a save."""
    from goalmine import play
    from goalmine.bench import DEFAULT_BENCH_DISTANCES, bench_goalie, plot_goalie_bench

    names = [p.strip() for p in preset.split(",") if p.strip()]
    try:
        ds = list(DEFAULT_BENCH_DISTANCES) if distances is None else [float(d) for d in distances.split(",") if d.strip()]
    except ValueError:
        raise typer.BadParameter(f"expected comma-separated numbers, got {distances!r}", param_hint="--distances")
    n_workers = play.default_workers() if workers is None else workers
    reports = []
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=err, transient=not err.is_terminal,
                  disable=not err.is_terminal) as progress:
        for name in names:
            task = progress.add_task(f"{name}: {shots * len(ds)} shots", total=shots * len(ds))

            def advance(done: int, _total: int, task: TaskID = task) -> None:
                progress.update(task, completed=done)

            reports.append(_run(lambda: bench_goalie(name, distances=ds, shots=shots, seed=seed, profile=profile,
                                                     workers=n_workers, goalie_side=side, progress=advance)))
    if plot is not None:
        plot_goalie_bench(reports, plot)
    for report in reports:
        if as_json:
            typer.echo(json.dumps(report.to_dict()))
            continue
        place = report.goalie_depth().set_index("distance")
        t = Table(title=f"goalie of {report.preset} ({report.profile}, {side} goal), seed {seed}")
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


@log_app.command("info")
def log_info_cmd(
    files: Annotated[list[Path], typer.Argument(help="Game logs (.rcg or .rcg.gz).")],
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object per file, one per line.")] = False,
    lenient: Annotated[bool, typer.Option(help="Skip malformed records with a warning instead of failing.")] = False,
) -> None:
    """Version, teams, score, frames, cycles, goals, kicks, catches, tackles and warnings of each log."""
    from goalmine import logs

    failed = False
    for path in files:
        try:
            summary = logs.info(path, lenient=lenient)
        except GoalmineError as e:
            err.print(f"[bold red]error[/] ({e.kind}) {path}: {e}", highlight=False)
            failed = True
            continue
        if as_json:
            typer.echo(json.dumps(summary))
            continue
        goals = ", ".join(f"{g['cycle']}{g['side']}{' (own goal)' if g['own_goal'] else ''}" for g in summary["goals"])
        teams = summary["teams"]
        score = summary["score"]
        out.print(f"[bold]{summary['file']}[/]", highlight=False)
        out.print(f"  format {summary['version']} ({summary['server_hint']}), {teams[0]} {score[0]}-{score[1]} {teams[1]}",
                  highlight=False)
        out.print(f"  {summary['frames']} frames, cycles {summary['first_cycle']}..{summary['last_cycle']}; "
                  f"kicks {summary['kicks']}, catches {summary['catches']}, tackles {summary['tackles']}", highlight=False)
        out.print(f"  goals: {goals or 'none'}", highlight=False)
        for w in summary["warnings"]:
            out.print(f"  [yellow]warning[/]: {w}", highlight=False)
    if failed:
        raise typer.Exit(code=2)


@app.command("presets")
def presets_cmd(
    as_json: Annotated[bool, typer.Option("--json", help='Print [{"name":..,"description":..}] instead of a table.')] = False,
) -> None:
    """The team presets, weakest first, with a one-line description each."""
    from goalmine import play

    all_presets = play.presets()
    if as_json:
        typer.echo(json.dumps([{"name": p.name, "description": p.description} for p in all_presets]))
        return
    table = Table(title="team presets, weakest first")
    table.add_column("preset")
    table.add_column("shoot policy")
    table.add_column("description")
    for p in all_presets:
        table.add_row(p.name, str(p.shoot.get("kind", "")), p.description)
    out.print(table)


def _stats_table(result: play.MatchResult) -> Table:
    left, right = result.stats
    table = Table(title=f"{result.cycles} cycles, seed {result.seed}")
    table.add_column("")
    table.add_column(result.teams[0], justify="right")
    table.add_column(result.teams[1], justify="right")
    rows: list[tuple[str, str, str]] = [
        ("goals", str(left.goals), str(right.goals)),
        ("shots", str(left.shots), str(right.shots)),
        ("goalie catches", str(left.goalie_catches), str(right.goalie_catches)),
        ("possession", f"{left.possession:.0%}", f"{right.possession:.0%}"),
        ("passes", str(left.passes), str(right.passes)),
        ("kicks", str(left.kicks), str(right.kicks)),
        ("tackles", str(left.tackles), str(right.tackles)),
        ("corner kicks", str(left.corner_kicks), str(right.corner_kicks)),
        ("kick-ins", str(left.kick_ins), str(right.kick_ins)),
        ("goal kicks", str(left.goal_kicks), str(right.goal_kicks)),
        ("offsides", str(left.offsides), str(right.offsides)),
        ("fouls", str(left.fouls), str(right.fouls)),
    ]
    for row in rows:
        table.add_row(*row)
    return table


# Matches through a server (`--server serve`, `--server-cmd`): goalmine-play's external runner.
_ServerOpt = Annotated[str, typer.Option(
    help="inproc: the engine in this process (default); serve: `goalmine serve` in a child process, "
         "its players as UDP clients.")]
_ServerCmdOpt = Annotated[str | None, typer.Option(
    help="Any server program instead, e.g. 'rcssserver server::synch_mode=true'. Placeholders {port} "
         "{coach_port} {olcoach_port} {log_dir} {seed} {world_seed} {half_time}; without {port}, rcssserver's "
         "options are appended (ports, auto_mode, log dirs, fullstate for goalmine's sides).")]
_TeamCmdOpt = Annotated[str | None, typer.Option(
    help="Start command of any team, placeholders {host} {port} {team} {seed}, e.g. "
         "'cd ~/helios-base/src && ./start.sh -h {host} -p {port} -t {team}' (default: goalmine team connect).")]
_TimeoutOpt = Annotated[float, typer.Option(min=1.0, help="Seconds a match through a server may take.")]


def _through_server(server: str, server_cmd: str | None, left_cmd: str | None, right_cmd: str | None) -> bool:
    """Whether the matches go through a server process (any option other than --server inproc)."""
    from goalmine import net

    if server not in net.SERVER_CHOICES:
        raise typer.BadParameter(f"{server!r}: expected one of {', '.join(net.SERVER_CHOICES)}", param_hint="--server")
    if server == "inproc" and server_cmd is None and (left_cmd or right_cmd):
        raise typer.BadParameter("team commands need a server: --server serve or --server-cmd", param_hint="--left-cmd")
    return server != "inproc" or server_cmd is not None


def _server_progress() -> Progress:
    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                    TimeRemainingColumn(), console=err, transient=not err.is_terminal, disable=not err.is_terminal)


def _print_server_failures(rows: list[Any]) -> None:
    for r in rows:
        if r.ok:
            continue
        err.print(f"[bold red]match {r.index}[/] (seed {r.seed}) {r.status}: {r.detail}", highlight=False)
        for who, text in (("server", r.server_output), ("left", r.left_output), ("right", r.right_output)):
            lines = [ln for ln in text.splitlines() if ln.strip()][-5:]
            for ln in lines:
                err.print(f"    {who}| {ln}", highlight=False, markup=False)


@app.command("match")
def match_cmd(
    left: Annotated[str, typer.Option(help="Preset of the left team (see `goalmine presets`).")],
    right: Annotated[str, typer.Option(help="Preset of the right team.")],
    seed: Annotated[int, typer.Option(min=0, help="Match seed (same seed, same match).")] = 1,
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    log: Annotated[Path | None, typer.Option(help="Write rcssserver's rcg and rcl logs to this directory.")] = None,
    gzip: Annotated[bool, typer.Option(help="gzip the logs.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON: score, shots, catches, cycles, seed and more.")] = False,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
    server: _ServerOpt = "inproc",
    server_cmd: _ServerCmdOpt = None,
    left_cmd: _TeamCmdOpt = None,
    right_cmd: _TeamCmdOpt = None,
    timeout: _TimeoutOpt = 600.0,
) -> None:
    """Play a full match (6000 cycles, two halves) and print the score and team statistics."""
    from goalmine import play

    if _through_server(server, server_cmd, left_cmd, right_cmd):
        _server_match(left, right, seed, profile, log, as_json, cycles, server, server_cmd, left_cmd, right_cmd,
                      timeout)
        return
    with _step(f"playing {left} vs {right} (seed {seed})"):
        result = _run(lambda: play.play_match(left, right, seed, profile, log, gzip, cycles))
    if as_json:
        typer.echo(json.dumps(result.to_json_dict()))
        return
    out.print(f"[bold]{result.teams[0]} {result.score[0]} - {result.score[1]} {result.teams[1]}[/]", highlight=False)
    out.print(_stats_table(result))
    if result.rcg is not None:
        err.print(f"wrote {result.rcg}" + (f" and {result.rcl}" if result.rcl else ""), highlight=False)


def _server_match(left: str, right: str, seed: int, profile: str, log: Path | None, as_json: bool,
                  cycles: int | None, server: str, server_cmd: str | None, left_cmd: str | None,
                  right_cmd: str | None, timeout: float) -> None:
    """`goalmine match` through a server: one row, the shots mined from its logs."""
    from dataclasses import asdict

    from goalmine import net

    directory = net.server_log_dir(log)
    spec = net.match_spec(server, server_cmd, left, right, seed, directory, profile=profile, left_cmd=left_cmd,
                          right_cmd=right_cmd, cycles=cycles, timeout=timeout)
    with _step(f"playing {spec.teams[0]} vs {spec.teams[1]} through a server (seed {seed})"):
        row = _run(lambda: net.play_server_matches([spec])[0])
    shots = _run(lambda: net.mined_shots([row], workers=1))
    if as_json:
        d = asdict(row)
        d["shots"] = None if shots is None else [int((shots.side == s).sum()) for s in ("l", "r")]
        typer.echo(json.dumps(d))
    elif row.score is not None:
        out.print(f"[bold]{row.teams[0]} {row.score[0]} - {row.score[1]} {row.teams[1]}[/] ({row.status}, "
                  f"{row.cycles} cycles, {row.seconds:.1f} s)", highlight=False)
        if shots is not None:
            out.print(f"shots (mined from the log): {int((shots.side == 'l').sum())} - "
                      f"{int((shots.side == 'r').sum())}", highlight=False)
    _print_server_failures([row])
    err.print(f"logs in {directory}", highlight=False)
    if not row.ok:
        raise typer.Exit(code=2)


@app.command("tournament")
def tournament_cmd(
    teams: Annotated[str, typer.Option(help="Comma-separated presets, e.g. weak,mid,strong.")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Parquet file of the per-match rows.")],
    rounds: Annotated[int, typer.Option(min=1, help="Each pair meets this many times on each side.")] = 1,
    workers: Annotated[int | None, typer.Option(min=1, help="Matches played at once (default: every core).")] = None,
    seed: Annotated[int, typer.Option(min=0, help="Base seed; each match's seed follows from it and its index.")] = 1,
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    log: Annotated[Path | None, typer.Option(help="Write every match's logs to this directory.")] = None,
    gzip: Annotated[bool, typer.Option(help="gzip the logs.")] = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print the standings as JSON instead of a table.")] = False,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
    shots: Annotated[Path | None, typer.Option(
        help="Mine the shots live (no logs needed) and write them here (Parquet, schema 1; blocked kicks "
             "beside it as <stem>-blocked.parquet); prints the detector's precision and recall against the "
             "teams' shot intents.")] = None,
    server: _ServerOpt = "inproc",
    server_cmd: _ServerCmdOpt = None,
    timeout: _TimeoutOpt = 600.0,
) -> None:
    """Round robin between presets in parallel: progress, standings, per-match rows to Parquet."""
    from goalmine import data, play

    names = [t.strip() for t in teams.split(",") if t.strip()]
    n_workers = play.default_workers() if workers is None else workers
    if _through_server(server, server_cmd, None, None):
        _server_tournament(names, output, rounds, n_workers, seed, profile, log, as_json, cycles, shots, server,
                           server_cmd, timeout)
        return
    total = rounds * len(names) * (len(names) - 1)
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=err, transient=not err.is_terminal,
                  disable=not err.is_terminal) as progress:
        task = progress.add_task(f"{total} matches on {n_workers} workers", total=total)

        def advance(done: int, _total: int) -> None:
            progress.update(task, completed=done)

        live: play.LiveTournament | None = None
        if shots is None:
            matches = _run(lambda: play.play_tournament(names, rounds, seed, n_workers, profile, log, gzip, advance,
                                                        cycles))
        else:
            live = _run(lambda: play.play_tournament_shots(names, rounds, seed, n_workers, profile, advance, cycles,
                                                           log, gzip))
            matches = live.matches
    frame = play.matches_frame(matches)
    output.parent.mkdir(parents=True, exist_ok=True)
    frame.to_parquet(output, index=False)
    table = play.standings(matches, names)
    if as_json:
        typer.echo(table.to_json(orient="records"))
    else:
        t = Table(title=f"{len(matches)} matches, {rounds} round(s), base seed {seed}")
        for col in ("team", "played", "W", "D", "L", "GF", "GA", "GD", "shots", "catches", "points"):
            t.add_column(col, justify="left" if col == "team" else "right")
        for row in table.itertuples(index=False):
            t.add_row(str(row.team), str(row.played), str(row.won), str(row.drawn), str(row.lost), str(row.goals_for),
                      str(row.goals_against), str(row.goal_diff), str(row.shots), str(row.catches), str(row.points))
        out.print(t)
    err.print(f"wrote {output} ({len(frame)} matches)", highlight=False)
    if shots is not None and live is not None:
        shots_path, blocked_path = data.write_shots(live.shots, shots, live.blocked)
        quality = play.detection_quality(live.live, live.shots, live.blocked)
        n, goals = len(live.shots), int(live.shots.goal.sum())
        rate = f"{goals / n:.3f}" if n else "-"
        err.print(f"{n} shots ({n / max(len(matches), 1):.1f} per match), {goals} goals (goal rate {rate}), "
                  f"{len(live.blocked)} blocked kicks", highlight=False)
        err.print(quality.line(), highlight=False, soft_wrap=True)
        err.print(f"wrote {shots_path} and {blocked_path}", highlight=False)
@team_app.command("connect")
def team_connect_cmd(
    preset: Annotated[str, typer.Option(help="Team preset (see `goalmine presets`).")],
    team_name: Annotated[str, typer.Option(help="Team name sent in init (1-15 characters).")],
    policy: Annotated[str | None, typer.Option(
        help="Shoot policy instead of the preset's: naive, reach, paper:MODEL[?options], kok:MODEL[?options].")] = None,
    host: Annotated[str, typer.Option(help="Server host.")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=1, max=65535, help="Server player port (rcssserver's port).")] = 6000,
    players: Annotated[str, typer.Option(help="Uniform numbers to connect, e.g. 1-11 or 2-5,9; 1 is the goalie.")]
    = "1-11",
    seed: Annotated[int, typer.Option(min=0, help="Seed of the team's own decision noise.")] = 1,
    init_timeout: Annotated[float, typer.Option(min=0.01, help="Seconds to wait for each init reply.")] = 5.0,
    silence_timeout: Annotated[float, typer.Option(min=0.01, help="Seconds of server silence before giving up.")]
    = 30.0,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON.")] = False,
) -> None:
    """Join an rcssserver (or goalmine serve) as eleven clients and play until time over.

    The players play from fullstate: switch it on for their side (rcssserver server::fullstate_l=true or
    server::fullstate_r=true; goalmine serve --fullstate-l/--fullstate-r).
    """
    from dataclasses import asdict

    from goalmine import net

    try:
        unums = net.parse_players(players)
    except ValueError as e:
        raise typer.BadParameter(str(e), param_hint="--players") from None
    with _step(f"{team_name} ({preset}) playing on {host}:{port}"):
        report = _run(lambda: net.connect_team(preset, team_name, host, port, unums, policy, seed, init_timeout,
                                               silence_timeout))
    if as_json:
        typer.echo(json.dumps(asdict(report)))
        return
    out.print(f"{report.team_name} on the {'left' if report.side == 'l' else 'right'}: players {report.unums}, "
              f"{report.cycles_answered} cycles answered, {report.commands_sent} commands, "
              f"score {report.score[0]}-{report.score[1]}, {'time over' if report.finished else 'not finished'}",
              highlight=False)
    for reply, count in report.server_replies:
        err.print(f"  server replied ({reply}) x{count}", highlight=False)


def _server_tournament(names: list[str], output: Path, rounds: int, workers: int, seed: int, profile: str,
                       log: Path | None, as_json: bool, cycles: int | None, shots_out: Path | None, server: str,
                       server_cmd: str | None, timeout: float) -> None:
    """`goalmine tournament` through servers: the in-process schedule, each match in its own directory."""
    from goalmine import data, net, play

    directory = net.server_log_dir(log)
    schedule = _core.tournament_schedule(len(names), rounds, seed)
    specs = [net.match_spec(server, server_cmd, names[li], names[ri], s, directory / f"match-{i:04d}",
                            profile=profile, cycles=cycles, timeout=timeout) for i, _, li, ri, s in schedule]
    with _server_progress() as progress:
        task = progress.add_task(f"{len(specs)} matches through servers, {workers} at once", total=len(specs))
        rows = _run(lambda: net.play_server_matches(specs, workers,
                                                    lambda done, _t: progress.update(task, completed=done)))
    shots = _run(lambda: net.mined_shots(rows))
    frame = net.tournament_rows(names, schedule, rows, shots)
    output.parent.mkdir(parents=True, exist_ok=True)
    frame.to_parquet(output, index=False)
    table = play.standings_of_rows(frame[frame.status == "ok"], names)
    if as_json:
        typer.echo(table.to_json(orient="records"))
    else:
        t = Table(title=f"{int((frame.status == 'ok').sum())}/{len(frame)} matches through a server, base seed {seed}")
        for col in ("team", "played", "W", "D", "L", "GF", "GA", "GD", "shots", "catches", "points"):
            t.add_column(col, justify="left" if col == "team" else "right")
        for row in table.itertuples(index=False):
            t.add_row(str(row.team), str(row.played), str(row.won), str(row.drawn), str(row.lost), str(row.goals_for),
                      str(row.goals_against), str(row.goal_diff), str(row.shots), str(row.catches), str(row.points))
        out.print(t)
    _print_server_failures(rows)
    err.print(f"wrote {output} ({len(frame)} matches); logs in {directory}", highlight=False)
    if shots_out is not None and shots is not None:
        shots_path, _ = data.write_shots(shots, shots_out)
        err.print(f"wrote {shots_path} ({len(shots)} shots mined from the logs)", highlight=False)


# -- models (train, evaluate, export-cpp) -----------------------------------------------------------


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

    with _step(f"training {model} on {data}"):
        est, doc = _run(lambda: train(data, model, features=features, seed=seed, calibration=calibration,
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

    with _step("scoring the test set"):
        ev = _run(lambda: evaluate([str(m) for m in models], data, seed=seed, split=split, n_boot=n_boot))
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

    doc = _run(lambda: load_model(model))
    try:
        text = export_cpp(doc, namespace=namespace)
    except ValueError as e:
        err.print(f"[bold red]error[/]: {e}", highlight=False)
        raise typer.Exit(code=2) from None
    output.write_text(text)
    err.print(f"wrote {output} ({len(doc['features'])} features, {doc['kind']})", highlight=False)
@app.command("extract")
def extract_cmd(
    logs_: Annotated[list[Path], typer.Argument(metavar="LOGS...", help="Game logs (.rcg, .rcg.gz) or directories of them.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Shot table (Parquet); blocked kicks go beside it "
                                         "as <stem>-blocked.parquet.")] = Path("shots.parquet"),
    workers: Annotated[int, typer.Option(min=0, help="Rust threads (0: one per core).")] = 0,
    margin: Annotated[float, typer.Option(min=0.0, help="A kick is goal-directed when its straight path crosses "
                                          "the goal line within the posts plus this margin (m).")] = 2.0,
    sigma: Annotated[str, typer.Option(help="Kick-noise model of p_inside_posts: kok (A=1.88, D_max=45) or refit "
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
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                  TimeElapsedColumn(), console=err, transient=True, disable=not err.is_terminal) as progress:
        task = progress.add_task("extracting shots", total=len(paths))

        def tick(done: int, total: int, path: str) -> None:
            progress.update(task, completed=done, description=f"extracting shots ({Path(path).name})")

        ex = _run(lambda: data.extract(paths, margin=margin, workers=workers, progress=tick, lenient=lenient,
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
    with _step(f"analysing {len(df)} shots"):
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

# -- the paper's experiment ----------------------------------------------------------------------------


@app.command("experiment")
def experiment_cmd(
    a: Annotated[str, typer.Option("--a", help="Team A's shoot policy: naive, reach, paper:MODEL or kok:MODEL "
                                               "(options as paper:MODEL?p_min=0.7&score_min=0.5).")],
    b: Annotated[str, typer.Option("--b", help="Team B's shoot policy (the same forms).")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Directory for table.md, results.json, "
                                                                  "matches.parquet.")],
    team: Annotated[str, typer.Option(help="The preset both teams play (only the shoot policy differs).")] = "mid",
    matches: Annotated[int, typer.Option(min=2, help="Matches (even: each seed is played twice, sides swapped).")] = 100,
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    workers: Annotated[int | None, typer.Option(min=1, help="Matches played at once (default: every core).")] = None,
    seed: Annotated[int, typer.Option(min=0, help="Base seed of the paired schedule.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print results.json instead of Table 2.")] = False,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
    server: _ServerOpt = "inproc",
    server_cmd: _ServerCmdOpt = None,
    timeout: _TimeoutOpt = 600.0,
) -> None:
    """The paper's experiment: A vs B on paired seeds; Table 2, 95% CIs and tests, per-match rows."""
    from goalmine import play

    from goalmine import experiment
    from goalmine.experiment_run import policy_label, run_and_write

    _through_server(server, server_cmd, None, None)
    n_workers = play.default_workers() if workers is None else workers
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=err, transient=not err.is_terminal,
                  disable=not err.is_terminal) as progress:
        task = progress.add_task(f"{policy_label(a)} vs {policy_label(b)}: {matches} matches on {n_workers} workers",
                                 total=matches)

        def advance(done: int, _total: int) -> None:
            progress.update(task, completed=done)

        rows, results = _run(lambda: run_and_write(a, b, output, team=team, matches=matches, profile=profile,
                                                   workers=n_workers, seed=seed, progress=advance, cycles=cycles,
                                                   server=server, server_cmd=server_cmd, timeout=timeout))
    if as_json:
        typer.echo(json.dumps(results, indent=2, allow_nan=False))
    else:
        table = experiment.table2(rows, policy_label(a), policy_label(b))
        out.print(experiment.render_table2(table), highlight=False, markup=False)
        out.print(results["verdict"], highlight=False, markup=False)
    err.print(f"wrote {output}/table.md, results.json, matches.parquet ({len(rows)} matches)", highlight=False)




# -- reproduce: the paper end to end --------------------------------------------------------------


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
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    workers: Annotated[int | None, typer.Option(min=1, help="Threads (default: every core).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the comparison as JSON.")] = False,
    replays: Annotated[bool, typer.Option(help="With -o: a replay page (goalmine view) of each side's match with "
                                          "the most shots, linked side by side.")] = True,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
) -> None:
    """The engine next to real logs: P(goal) by reach margin and distance, shot distances, AUCs,
    the goalie's position, per-match statistics, a model's calibration."""
    from goalmine import play
    from goalmine import compare

    n_workers = play.default_workers() if workers is None else workers
    engine_paths: list[Path] = list(engine_logs or [])
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                  TimeElapsedColumn(), console=err, transient=not err.is_terminal,
                  disable=not err.is_terminal) as progress:
        if engine_teams:
            names = [t.strip() for t in engine_teams.split(",") if t.strip()]
            names = names * 2 if len(names) == 1 else names
            total = rounds * len(names) * (len(names) - 1)
            task = progress.add_task(f"engine: {total} matches of {', '.join(sorted(set(names)))}", total=total)
            if output is not None:
                log_dir = output / "engine-logs"
            else:
                import tempfile

                log_dir = Path(tempfile.mkdtemp(prefix="goalmine-compare-"))
            _run(lambda: play.play_tournament(names, rounds, seed, n_workers, profile, log_dir, True,
                                              lambda done, _t: progress.update(task, completed=done), cycles))
            engine_paths.append(log_dir)
        step = progress.add_task("comparing", total=None)
        result = _run(lambda: compare.compare(
            real, engine_logs=engine_paths, engine_shots=engine_shots, model=model, out_dir=output,
            workers=n_workers, seed=seed, replays=replays,
            progress=lambda text: progress.update(step, description=text)))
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
        out.print(f"{who}: {s['open_play_shots']} open-play shots, goal rate {_fmt_or_dash(s['goal_rate'])}, "
                  f"{_fmt_or_dash(s['share_within_15m'])} within 15 m, median {_fmt_or_dash(s['median_distance'], 1)} m",
                  highlight=False)
    if result.calibration is not None:
        c = result.calibration
        out.print(f"model {c['model']} on {c['shots']} real shots: mean predicted {c['mean_predicted']:.3f} vs observed "
                  f"{c['observed_rate']:.3f}; ECE {c['ece']:.3f} (a calibrated model: <= {c['ece_chance_95']:.3f} in "
                  f"95% of draws); AUC {c['auc']:.3f}", highlight=False)
    if output is not None:
        err.print(f"wrote {output / 'index.html'} and {output / 'compare.json'}", highlight=False)


def _fmt_or_dash(v: float | None, digits: int = 2) -> str:
    return "-" if v is None else f"{v:.{digits}f}"


@app.command("reproduce")
def reproduce_cmd(
    output: Annotated[Path, typer.Option("-o", "--output", help="Directory of the run; index.html is the report.")] = Path(
        "out/reproduce"),
    quick: Annotated[bool, typer.Option(help="A smoke run of every step (84 matches, 10-match experiments; CI).")] = False,
    profile: Annotated[str, typer.Option(help=f"Parameter profile: {', '.join(_core.profile_names())}.")] = "v19",
    workers: Annotated[int | None, typer.Option(min=1, help="Matches played at once (default: every core).")] = None,
    seed: Annotated[int, typer.Option(min=0, max=2**31 - 1, help="One seed for every step (tournament, split, models, "
                                      "bootstraps, experiments).")] = 0,
) -> None:
    """The paper end to end: tournament with live shot mining, analysis, four models, evaluation, two experiments."""
    from goalmine import reproduce
    from goalmine.experiment import PAPER_TABLE2

    cfg = (reproduce.ReproduceConfig.quick if quick else reproduce.ReproduceConfig.full)(
        profile=profile, seed=seed, workers=workers)
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                  TimeElapsedColumn(), console=err, disable=not err.is_terminal) as bars:
        def step(description: str, total: int | None) -> Callable[[int], None]:
            if not err.is_terminal:
                err.print(f"==> {description}", highlight=False)
            task = bars.add_task(description, total=total)

            def advance(done: int) -> None:
                bars.update(task, completed=done if total is not None else 1, total=total if total else 1)

            return advance

        result = _run(lambda: reproduce.run(cfg, output, progress=step))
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
    with _step(f"building the replay of {file.name}"):
        replay = _run(lambda: view.write_replay(file, target, shots=shots, model=model, lenient=lenient))
    for w in replay.warnings:
        err.print(f"[yellow]warning[/]: {w}", highlight=False)
    size = target.stat().st_size
    out.print(f"{target}: {replay.frames} frames, {replay.shots} shots, {size / 1e6:.2f} MB", highlight=False)
    if open_page:
        import webbrowser
        webbrowser.open(target.resolve().as_uri())


def main() -> None:
    """Entry point of the ``goalmine`` console script: an OS error (an output path that cannot
    be written, a full disk) is a one-line message and exit code 2, not a traceback."""
    try:
        app()
    except OSError as e:
        where = f" ({e.filename})" if e.filename else ""
        err.print(f"[bold red]error[/] (os_error): {e.strerror or e}{where}", highlight=False)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()
