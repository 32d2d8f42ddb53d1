"""``goalmine serve``: the engine as an rcssserver that any rcssserver client can join.

The server speaks rcssserver 19's client protocol on its three UDP ports (players and monitors,
trainer, online coaches), runs the match with goalmine's engine and writes the same rcg/rcl logs
as in-process matches. It runs in Rust without the GIL; Ctrl-C stops it and closes its logs.

>>> report = serve(port=0, synch=True, auto=True, on_ready=print)  # doctest: +SKIP
6000 6001 6002
>>> report.score, report.cycles  # doctest: +SKIP
((1, 0), 6000)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from os import PathLike

from goalmine import _core

__all__ = ["ServeReport", "serve"]


@dataclass(frozen=True)
class ServeReport:
    """How a served match ended.

    Attributes
    ----------
    teams, score : the two team names (empty when no team came) and the goals.
    cycles, steps : the game time at the end and the simulation steps taken.
    finished : the referee called time over.
    missed_cycles : synch-mode cycles that ended by timeout (someone did not send ``(done)``).
    datagrams : client datagrams received.
    rcg, rcl : the logs written, when ``log_dir`` was given.
    """

    teams: tuple[str, str]
    score: tuple[int, int]
    cycles: int
    steps: int
    finished: bool
    missed_cycles: int
    datagrams: int
    rcg: str | None
    rcl: str | None


def serve(
    *,
    host: str = "0.0.0.0",
    port: int = 6000,
    coach_port: int = 6001,
    olcoach_port: int = 6002,
    synch: bool = False,
    profile: str = "v19",
    fullstate_l: bool = False,
    fullstate_r: bool = False,
    seed: int = 1,
    log_dir: str | PathLike[str] | None = None,
    auto: bool = False,
    half_time: int | None = None,
    kick_off_wait: int | None = None,
    coach_mode: bool = False,
    players: int = 22,
    extra_halves: int = 2,
    penalty_shoot_outs: bool = True,
    on_ready: Callable[[int, int, int], None] | None = None,
) -> ServeReport:
    """Serves one match and returns how it ended.

    Parameters
    ----------
    host, port, coach_port, olcoach_port : where to listen (port 0 = any free port).
    synch : synchronous mode (a cycle ends when every player has sent ``(done)``).
    profile : the parameter profile (v19 or v11).
    fullstate_l, fullstate_r : send ``fullstate`` to that side's players.
    seed : seeds the world (player types, noise).
    log_dir : write the rcg and rcl there.
    auto : rcssserver's auto mode (kick off when 22 players are in, end after full time).
    half_time : half length in seconds of game time (default 300 = 3000 cycles).
    kick_off_wait : cycles before an automatic kick-off (default 100).
    coach_mode : let the trainer connect on ``coach_port``.
    players : auto mode kicks off when this many players are in (rcssserver: 22).
    extra_halves, penalty_shoot_outs : a match level after normal time goes to this many extra halves,
        then (still level) to a penalty shoot-out; rcssserver's defaults (``nr_extra_halfs`` 2,
        ``penalty_shoot_outs`` 1).
    on_ready : called with the three ports once they are bound.
    """
    d = _core.serve(host, port, coach_port, olcoach_port, synch, profile, fullstate_l, fullstate_r, seed,
                    None if log_dir is None else str(log_dir), auto, half_time, kick_off_wait, coach_mode, players,
                    extra_halves, penalty_shoot_outs, on_ready)
    log = d["log"]
    return ServeReport(teams=d["teams"], score=d["score"], cycles=d["cycles"], steps=d["steps"],
                       finished=d["finished"], missed_cycles=d["missed_cycles"], datagrams=d["datagrams"],
                       rcg=None if log is None else log["rcg"], rcl=None if log is None else log["rcl"])
