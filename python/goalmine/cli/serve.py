"""``goalmine serve``: the engine as an rcssserver that any rcssserver client can join."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from goalmine.cli.app import PROFILE_HELP, app, err, out, run


@app.command("serve")
def serve_cmd(
    port: Annotated[int, typer.Option(min=0, max=65535, help="Players and monitors (0 = any free port).")] = 6000,
    coach_port: Annotated[int, typer.Option(min=0, max=65535, help="The trainer (offline coach).")] = 6001,
    olcoach_port: Annotated[int, typer.Option(min=0, max=65535, help="Online coaches.")] = 6002,
    host: Annotated[str, typer.Option(help="The address to listen on.")] = "0.0.0.0",
    synch: Annotated[bool, typer.Option(help="Synchronous mode: a cycle ends when every player sent (done).")] = False,
    profile: Annotated[str, typer.Option(help=PROFILE_HELP)] = "v19",
    fullstate_l: Annotated[bool, typer.Option("--fullstate-l", help="Send fullstate to the left players.")] = False,
    fullstate_r: Annotated[bool, typer.Option("--fullstate-r", help="Send fullstate to the right players.")] = False,
    seed: Annotated[int, typer.Option(min=0, help="Seeds the world: player types and noise.")] = 1,
    log: Annotated[Path | None, typer.Option(help="Write the rcg and rcl logs to this directory.")] = None,
    auto: Annotated[bool, typer.Option(help="Kick off when 22 players are in; quit after full time.")] = False,
    half_time: Annotated[int | None, typer.Option(min=1, help="Half length in seconds of game time (300 = 3000 cycles).")] = None,
    kick_off_wait: Annotated[int | None, typer.Option(min=0, help="Cycles before an automatic kick-off (default 100).")] = None,
    coach: Annotated[bool, typer.Option(help="Trainer mode: the offline coach may connect on --coach-port.")] = False,
    players: Annotated[int, typer.Option(min=1, max=22, help="--auto kicks off when this many players are in.")] = 22,
    extra_halves: Annotated[int, typer.Option(min=0, help="Extra halves when level after normal time "
                                              "(rcssserver's nr_extra_halfs, 2).")] = 2,
    penalty_shoot_outs: Annotated[bool, typer.Option(help="A penalty shoot-out when still level after extra time "
                                                     "(rcssserver's penalty_shoot_outs, on).")] = True,
) -> None:
    """Serve a match as rcssserver 19 does: any rcssserver client (helios-base, agent2d, goalmine's
    team) can join on --port, rcssmonitor can watch. Ctrl-C stops it and closes the logs."""
    from goalmine.serve import serve

    def ready(player: int, trainer: int, olcoach: int) -> None:
        mode = "synch" if synch else "real time"
        err.print(f"goalmine serve ({mode}, {profile}): players and monitors on {host}:{player}, "
                  f"trainer on {trainer}, online coaches on {olcoach}", highlight=False)

    try:
        report = run(lambda: serve(host=host, port=port, coach_port=coach_port, olcoach_port=olcoach_port,
                                   synch=synch, profile=profile, fullstate_l=fullstate_l, fullstate_r=fullstate_r,
                                   seed=seed, log_dir=log, auto=auto, half_time=half_time,
                                   kick_off_wait=kick_off_wait, coach_mode=coach, players=players,
                                   extra_halves=extra_halves, penalty_shoot_outs=penalty_shoot_outs, on_ready=ready))
    except KeyboardInterrupt:
        # The server has stopped and closed its logs before the interrupt reached Python.
        err.print("stopped (Ctrl-C); the logs are closed", highlight=False)
        raise typer.Exit(code=130) from None
    left, right = (t or "null" for t in report.teams)
    out.print(f"[bold]{left} {report.score[0]} - {report.score[1]} {right}[/] after {report.cycles} cycles"
              f" ({report.steps} steps, {report.missed_cycles} missed synch cycles)", highlight=False)
    if report.rcg is not None:
        err.print(f"wrote {report.rcg}" + (f" and {report.rcl}" if report.rcl else ""), highlight=False)
