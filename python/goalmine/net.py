"""goalmine's team on an rcssserver (or on ``goalmine serve``): eleven UDP clients in one process.

The players speak the rcssserver protocol version 19 and play from ``fullstate`` (switch it on for
their side: ``server::fullstate_l=true`` / ``fullstate_r``, ``goalmine serve --fullstate-l/-r``).
"""

from __future__ import annotations

from dataclasses import dataclass

from goalmine import _core

__all__ = ["ConnectReport", "connect_team", "parse_players"]


@dataclass(frozen=True)
class ConnectReport:
    """How a team's connection went.

    ``score`` is [left, right]; ``commands_sent`` counts body commands and turn_necks of all players;
    ``server_replies`` are the server's ``(error ...)``/``(warning ...)`` replies after init, with counts.
    """

    side: str
    team_name: str
    unums: list[int]
    synch: bool
    time: int
    cycles_answered: int
    commands_sent: int
    score: list[int]
    finished: bool
    server_replies: list[tuple[str, int]]
    shots: int
    passes: int


def parse_players(spec: str) -> list[int]:
    """``"1-11"``, ``"1,3-5"`` -> uniform numbers in the given order (each 1-11, no repeats)."""
    out: list[int] = []
    for part in (p.strip() for p in spec.split(",")):
        if not part:
            continue
        lo, _, hi = part.partition("-")
        try:
            a, b = int(lo), int(hi or lo)
        except ValueError:
            raise ValueError(f"players {spec!r}: expected numbers or ranges like 1-11") from None
        if not (1 <= a <= b <= 11):
            raise ValueError(f"players {spec!r}: uniform numbers are 1-11, ranges low-high")
        out.extend(u for u in range(a, b + 1) if u not in out)
    if not out:
        raise ValueError(f"players {spec!r}: no uniform number")
    return out


def connect_team(preset: str, team_name: str, host: str = "127.0.0.1", port: int = 6000,
                 players: list[int] | None = None, policy: str | None = None, seed: int = 1,
                 init_timeout: float = 5.0, silence_timeout: float = 30.0) -> ConnectReport:
    """Plays preset ``preset`` (shoot policy ``policy`` when given) on the server at ``host:port`` until time over."""
    d = _core.connect_team(preset, team_name, host, port, players, policy, seed, init_timeout, silence_timeout)
    return ConnectReport(**d)
