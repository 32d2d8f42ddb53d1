"""``goalmine presets``, ``match``, ``tournament`` and ``experiment``: the engine's teams at play."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.table import Table

from goalmine.cli.app import PROFILE_HELP, app, comma_list, err, out, run, workers_or_default
from goalmine.cli.net import (ServerCmdOpt, ServerOpt, TeamCmdOpt, TimeoutOpt, server_match, server_tournament,
                              standings_table, through_server)
from goalmine.cli.progress import bars, step

if TYPE_CHECKING:
    from goalmine import play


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


@app.command("match")
def match_cmd(
    left: Annotated[str, typer.Option(help="Preset of the left team (see `goalmine presets`).")],
    right: Annotated[str, typer.Option(help="Preset of the right team.")],
    seed: Annotated[int, typer.Option(min=0, help="Match seed (same seed, same match).")] = 1,
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    log: Annotated[Path | None, typer.Option(help="Write rcssserver's rcg and rcl logs to this directory.")] = None,
    gzip: Annotated[bool, typer.Option(help="gzip the logs.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON: score, shots, catches, cycles, seed and more.")] = False,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
    server: ServerOpt = "inproc",
    server_cmd: ServerCmdOpt = None,
    left_cmd: TeamCmdOpt = None,
    right_cmd: TeamCmdOpt = None,
    timeout: TimeoutOpt = 600.0,
) -> None:
    """Play a full match (6000 cycles, two halves) and print the score and team statistics."""
    from goalmine import play

    if through_server(server, server_cmd, left_cmd, right_cmd):
        server_match(left, right, seed, profile, log, as_json, cycles, server, server_cmd, left_cmd, right_cmd, timeout)
        return
    with step(f"playing {left} vs {right} (seed {seed})"):
        result = run(lambda: play.play_match(left, right, seed, profile, log, gzip, cycles))
    if as_json:
        typer.echo(json.dumps(result.to_json_dict()))
        return
    out.print(f"[bold]{result.teams[0]} {result.score[0]} - {result.score[1]} {result.teams[1]}[/]", highlight=False)
    out.print(_stats_table(result))
    if result.rcg is not None:
        err.print(f"wrote {result.rcg}" + (f" and {result.rcl}" if result.rcl else ""), highlight=False)


@app.command("tournament")
def tournament_cmd(
    teams: Annotated[str, typer.Option(help="Comma-separated presets, e.g. weak,mid,strong.")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Parquet file of the per-match rows.")],
    rounds: Annotated[int, typer.Option(min=1, help="Each pair meets this many times on each side.")] = 1,
    workers: Annotated[int | None, typer.Option(min=1, help="Matches played at once (default: every core).")] = None,
    seed: Annotated[int, typer.Option(min=0, help="Base seed; each match's seed follows from it and its index.")] = 1,
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    log: Annotated[Path | None, typer.Option(help="Write every match's logs to this directory.")] = None,
    gzip: Annotated[bool, typer.Option(help="gzip the logs.")] = True,
    as_json: Annotated[bool, typer.Option("--json", help="Print the standings as JSON instead of a table.")] = False,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
    shots: Annotated[Path | None, typer.Option(
        help="Mine the shots live (no logs needed) and write them here (Parquet, schema 1; blocked kicks "
             "beside it as <stem>-blocked.parquet); prints the detector's precision and recall against the "
             "teams' shot intents.")] = None,
    server: ServerOpt = "inproc",
    server_cmd: ServerCmdOpt = None,
    timeout: TimeoutOpt = 600.0,
) -> None:
    """Round robin between presets in parallel: progress, standings, per-match rows to Parquet."""
    from goalmine import data, detection, play

    names = comma_list(teams)
    n_workers = workers_or_default(workers)
    if through_server(server, server_cmd, None, None):
        server_tournament(names, output, rounds, n_workers, seed, profile, log, as_json, cycles, shots, server,
                          server_cmd, timeout)
        return
    total = rounds * len(names) * (len(names) - 1)
    with bars() as display:
        advance = display.add(f"{total} matches on {n_workers} workers", total=total)
        live: play.LiveTournament | None = None
        if shots is None:
            matches = run(lambda: play.play_tournament(names, rounds, seed, n_workers, profile, log, gzip, advance,
                                                       cycles))
        else:
            live = run(lambda: play.play_tournament_shots(names, rounds, seed, n_workers, profile, advance, cycles,
                                                          log, gzip))
            matches = live.matches
    frame = play.matches_frame(matches)
    output.parent.mkdir(parents=True, exist_ok=True)
    frame.to_parquet(output, index=False)
    table = play.standings(matches, names)
    if as_json:
        typer.echo(table.to_json(orient="records"))
    else:
        out.print(standings_table(table, f"{len(matches)} matches, {rounds} round(s), base seed {seed}"))
    err.print(f"wrote {output} ({len(frame)} matches)", highlight=False)
    if shots is not None and live is not None:
        shots_path, blocked_path = data.write_shots(live.shots, shots, live.blocked)
        quality = detection.detection_quality(live.live, live.shots, live.blocked)
        n, goals = len(live.shots), int(live.shots.goal.sum())
        rate = f"{goals / n:.3f}" if n else "-"
        err.print(f"{n} shots ({n / max(len(matches), 1):.1f} per match), {goals} goals (goal rate {rate}), "
                  f"{len(live.blocked)} blocked kicks", highlight=False)
        err.print(quality.line(), highlight=False, soft_wrap=True)
        err.print(f"wrote {shots_path} and {blocked_path}", highlight=False)


@app.command("experiment")
def experiment_cmd(
    a: Annotated[str, typer.Option("--a", help="Team A's shoot policy: naive, reach, paper:MODEL or kok:MODEL "
                                               "(options as paper:MODEL?p_min=0.7&score_min=0.5).")],
    b: Annotated[str, typer.Option("--b", help="Team B's shoot policy (the same forms).")],
    output: Annotated[Path, typer.Option("--output", "-o", help="Directory for table.md, results.json, "
                                                                  "matches.parquet.")],
    team: Annotated[str, typer.Option(help="The preset both teams play (only the shoot policy differs).")] = "mid",
    matches: Annotated[int, typer.Option(min=2, help="Matches (even: each seed is played twice, sides swapped).")] = 100,
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    workers: Annotated[int | None, typer.Option(min=1, help="Matches played at once (default: every core).")] = None,
    seed: Annotated[int, typer.Option(min=0, help="Base seed of the paired schedule.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print results.json instead of Table 2.")] = False,
    cycles: Annotated[int | None, typer.Option(hidden=True, min=20, help="Normal time in cycles (tests).")] = None,
    server: ServerOpt = "inproc",
    server_cmd: ServerCmdOpt = None,
    timeout: TimeoutOpt = 600.0,
) -> None:
    """The paper's experiment: A vs B on paired seeds; Table 2, 95% CIs and tests, per-match rows."""
    from goalmine import experiment
    from goalmine.experiment import policy_label, run_and_write

    through_server(server, server_cmd, None, None)
    n_workers = workers_or_default(workers)
    with bars() as display:
        advance = display.add(f"{policy_label(a)} vs {policy_label(b)}: {matches} matches on {n_workers} workers",
                              total=matches)
        rows, results = run(lambda: run_and_write(a, b, output, team=team, matches=matches, profile=profile,
                                                  workers=n_workers, seed=seed, progress=advance, cycles=cycles,
                                                  server=server, server_cmd=server_cmd, timeout=timeout))
    if as_json:
        typer.echo(json.dumps(results, indent=2, allow_nan=False))
    else:
        table = experiment.table2(rows, policy_label(a), policy_label(b))
        out.print(experiment.render_table2(table), highlight=False, markup=False)
        out.print(results["verdict"], highlight=False, markup=False)
    err.print(f"wrote {output}/table.md, results.json, matches.parquet ({len(rows)} matches)", highlight=False)


