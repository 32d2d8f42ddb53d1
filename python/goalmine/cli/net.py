"""``goalmine team connect`` and the server options of ``match``, ``tournament`` and ``experiment``:
goalmine's team as rcssserver clients, and matches through server and team processes."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from goalmine import _core
from goalmine.cli.app import app, err, out, run
from goalmine.cli.progress import bars, step

team_app = typer.Typer(help="goalmine's team outside goalmine's own matches.", no_args_is_help=True)
app.add_typer(team_app, name="team")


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
    with step(f"{team_name} ({preset}) playing on {host}:{port}"):
        report = run(lambda: net.connect_team(preset, team_name, host, port, unums, policy, seed, init_timeout,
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


# Matches through a server (`--server serve`, `--server-cmd`): goalmine-play's external runner.
ServerOpt = Annotated[str, typer.Option(
    help="inproc: the engine in this process (default); serve: `goalmine serve` in a child process, "
         "its players as UDP clients.")]
ServerCmdOpt = Annotated[str | None, typer.Option(
    help="Any server program instead, e.g. 'rcssserver server::synch_mode=true'. Placeholders {port} "
         "{coach_port} {olcoach_port} {log_dir} {seed} {world_seed} {half_time} {kick_off_wait}; without {port}, "
         "rcssserver's options are appended (ports, auto_mode, log dirs, fullstate for goalmine's sides).")]
TeamCmdOpt = Annotated[str | None, typer.Option(
    help="Start command of any team, placeholders {host} {port} {coach_port} {olcoach_port} {team} {seed} (the "
         "three ports are consecutive), e.g. '~/helios-base/build/bin/start.sh -h {host} -p {port} -t {team}' "
         "(default: goalmine team connect).")]
TimeoutOpt = Annotated[float, typer.Option(min=1.0, help="Seconds a match through a server may take.")]


def standings_table(table: Any, title: str) -> Table:
    """A tournament's standings (``goalmine.play.standings``) as a table."""
    t = Table(title=title)
    for col in ("team", "played", "W", "D", "L", "GF", "GA", "GD", "shots", "catches", "points"):
        t.add_column(col, justify="left" if col == "team" else "right")
    for row in table.itertuples(index=False):
        t.add_row(str(row.team), str(row.played), str(row.won), str(row.drawn), str(row.lost), str(row.goals_for),
                  str(row.goals_against), str(row.goal_diff), str(row.shots), str(row.catches), str(row.points))
    return t


def through_server(server: str, server_cmd: str | None, left_cmd: str | None, right_cmd: str | None) -> bool:
    """Whether the matches go through a server process (any option other than --server inproc)."""
    from goalmine import net

    if server not in net.SERVER_CHOICES:
        raise typer.BadParameter(f"{server!r}: expected one of {', '.join(net.SERVER_CHOICES)}", param_hint="--server")
    if server == "inproc" and server_cmd is None and (left_cmd or right_cmd):
        raise typer.BadParameter("team commands need a server: --server serve or --server-cmd", param_hint="--left-cmd")
    return server != "inproc" or server_cmd is not None


def print_server_failures(rows: list[Any]) -> None:
    for r in rows:
        if r.ok:
            continue
        err.print(f"[bold red]match {r.index}[/] (seed {r.seed}) {r.status}: {r.detail}", highlight=False)
        for who, text in (("server", r.server_output), ("left", r.left_output), ("right", r.right_output)):
            lines = [ln for ln in text.splitlines() if ln.strip()][-5:]
            for ln in lines:
                err.print(f"    {who}| {ln}", highlight=False, markup=False)


def server_match(left: str, right: str, seed: int, profile: str, log: Path | None, as_json: bool,
                  cycles: int | None, server: str, server_cmd: str | None, left_cmd: str | None,
                  right_cmd: str | None, timeout: float) -> None:
    """`goalmine match` through a server: one row, the shots mined from its logs."""
    from dataclasses import asdict

    from goalmine import net

    directory = net.server_log_dir(log)
    spec = net.match_spec(server, server_cmd, left, right, seed, directory, profile=profile, left_cmd=left_cmd,
                          right_cmd=right_cmd, cycles=cycles, timeout=timeout)
    with step(f"playing {spec.teams[0]} vs {spec.teams[1]} through a server (seed {seed})"):
        row = run(lambda: net.play_server_matches([spec])[0])
    shots = run(lambda: net.mined_shots([row], workers=1))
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
    print_server_failures([row])
    err.print(f"logs in {directory}", highlight=False)
    if not row.ok:
        raise typer.Exit(code=2)


def server_tournament(names: list[str], output: Path, rounds: int, workers: int, seed: int, profile: str,
                       log: Path | None, as_json: bool, cycles: int | None, shots_out: Path | None, server: str,
                       server_cmd: str | None, timeout: float) -> None:
    """`goalmine tournament` through servers: the in-process schedule, each match in its own directory."""
    from goalmine import data, net, play

    directory = net.server_log_dir(log)
    schedule = _core.tournament_schedule(len(names), rounds, seed)
    specs = [net.match_spec(server, server_cmd, names[li], names[ri], s, directory / f"match-{i:04d}",
                            profile=profile, cycles=cycles, timeout=timeout) for i, _, li, ri, s in schedule]
    with bars() as display:
        advance = display.add(f"{len(specs)} matches through servers, {workers} at once", total=len(specs))
        rows = run(lambda: net.play_server_matches(specs, workers, advance))
    shots = run(lambda: net.mined_shots(rows))
    frame = net.tournament_rows(names, schedule, rows, shots)
    output.parent.mkdir(parents=True, exist_ok=True)
    frame.to_parquet(output, index=False)
    table = play.standings_of_rows(frame[frame.status == "ok"], names)
    if as_json:
        typer.echo(table.to_json(orient="records"))
    else:
        ok = int((frame.status == "ok").sum())
        out.print(standings_table(table, f"{ok}/{len(frame)} matches through a server, base seed {seed}"))
    print_server_failures(rows)
    err.print(f"wrote {output} ({len(frame)} matches); logs in {directory}", highlight=False)
    if shots_out is not None and shots is not None:
        shots_path, _ = data.write_shots(shots, shots_out)
        err.print(f"wrote {shots_path} ({len(shots)} shots mined from the logs)", highlight=False)
