"""How corners come about: the last touch before the ball crossed a goal line, in real or engine logs.

Usage: python scripts/corner_origins.py DIR_OR_RCG... [--json]

For each change of play mode into ``corner_kick_*`` (and, for comparison, into ``goal_kick_*``),
the script walks back from the restart to the last *touch* of the ball: a frame in which some
player's kick, tackle or catch counter rose while the ball was within its reach, or the ball's
velocity broke from its decayed course (ball_decay 0.94) with a player beside it (rcssserver's
ball-player collision, a deflection off a body). The touch is classified by who made it (the
defending side, which concedes the corner, or the attacking side), how (kick, tackle, catch,
body = collision without a command) and where (the defenders' own box or not), and by what came
before it: the attacking side's previous kick, called a shot when it headed inside the posts
(+2 m) at the goal line, a cross when it was kicked from |y| > 14 m into the box, else a pass.

Only the rcg is needed: the counters are in every v4+ show record, engine logs included.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys
from pathlib import Path

import numpy as np

from goalmine import _core, logs
from wing_play import WING_Y

_SP, _PITCH = _core.server_params("v19"), dict(_core.pitch_geometry())
HALF_LENGTH = _PITCH["half_length"]
GOAL_HALF_WIDTH = float(_SP["goal_width"]) / 2.0
#: The penalty area: |x| beyond BOX_X, |y| within BOX_Y.
BOX_X = HALF_LENGTH - _PITCH["penalty_area_length"]
BOX_Y = _PITCH["penalty_area_width"] / 2.0
DECAY = float(_SP["ball_decay"])
#: How near the ball (m) a player whose kick, tackle or catch counter rose must have been for the touch to be
#: his: generous bounds over the heterogeneous types (kickable 1.0-1.4 m, tackle_dist 2.0 m ahead, the
#: goalie's catch reach with its stretch ~2.3 m), plus 0.3 m at the check below.
KICKABLE, TACKLE_REACH, CATCH_REACH = 1.4, 2.1, 2.3


def _files(args: list[str]) -> list[Path]:
    out: list[Path] = []
    for a in args:
        p = Path(a)
        out += sorted(p.rglob("*.rcg*")) if p.is_dir() else [p]
    return [f for f in out if ".v3." not in f.name and ".v4." not in f.name]


def _touches(f) -> list[dict]:
    """Every touch: frame index, side, unum, kind, player position, ball position and velocity after."""
    bx, by = f["ball_x"].to_numpy(), f["ball_y"].to_numpy()
    bvx, bvy = f["ball_vx"].to_numpy(), f["ball_vy"].to_numpy()
    mode = f["play_mode"].astype(str).to_numpy()
    n = len(f)
    players = []
    for side in "lr":
        for u in range(1, 12):
            if f"{side}{u}_x" not in f.columns:
                continue
            cols = {c: f[f"{side}{u}_{c}"].to_numpy() for c in ("x", "y", "kick_count", "tackle_count", "catch_count")}
            players.append((side, u, cols))
    out = []
    for i in range(1, n):
        if mode[i - 1] != "play_on" and mode[i] != "play_on":
            continue
        best = None
        for side, u, c in players:
            d = math.hypot(c["x"][i - 1] - bx[i - 1], c["y"][i - 1] - by[i - 1])
            kind = None
            if c["kick_count"][i] > c["kick_count"][i - 1] and d < KICKABLE + 0.3:
                kind = "kick"
            elif c["tackle_count"][i] > c["tackle_count"][i - 1] and d < TACKLE_REACH + 0.3:
                kind = "tackle"
            elif c["catch_count"][i] > c["catch_count"][i - 1] and d < CATCH_REACH + 0.3:
                kind = "catch"
            # A tackle and a kick in one cycle: the tackle takes the ball (the
            # referee's call in the shared logs names the tackler's side).
            rank = (kind != "tackle", d)
            if kind and (best is None or rank < best[0]):
                best = (rank, side, u, kind)
        if best is None:
            # A break of the ball's course with a body beside it: a collision.
            pred = np.array([bvx[i - 1], bvy[i - 1]]) * DECAY
            dv = math.hypot(bvx[i] - pred[0], bvy[i] - pred[1])
            speed = math.hypot(bvx[i - 1], bvy[i - 1])
            if dv > 0.15 + 0.12 * speed:
                for side, u, c in players:
                    d = math.hypot(c["x"][i] - bx[i], c["y"][i] - by[i])
                    if d < 1.0 and (best is None or (True, d) < best[0]):
                        best = ((True, d), side, u, "body")
        if best is not None:
            _, side, u, kind = best
            c = next(cols for s, v, cols in players if (s, v) == (side, u))
            out.append({"i": i, "side": side, "unum": u, "kind": kind, "px": float(c["x"][i - 1]), "py": float(c["y"][i - 1]),
                        "bx": float(bx[i - 1]), "by": float(by[i - 1]), "vx": float(bvx[i]), "vy": float(bvy[i])})
    return out


def _aim(t: dict, goal_x: float) -> str:
    """What an attacking kick was: a shot, a cross or another kick."""
    vx, vy = t["vx"], t["vy"]
    if (goal_x - t["bx"]) * vx > 0 and abs(vx) > 1e-6:
        y_at = t["by"] + vy * (goal_x - t["bx"]) / vx
        travel = math.hypot(vx, vy) / (1 - DECAY)
        if abs(y_at) < GOAL_HALF_WIDTH + 2.0 and travel >= math.hypot(goal_x - t["bx"], y_at - t["by"]) * 0.9:
            return "shot"
    if abs(t["by"]) > WING_Y and abs(t["bx"]) > HALF_LENGTH - 30:
        end = (t["bx"] + vx / (1 - DECAY), t["by"] + vy / (1 - DECAY))
        if abs(end[1]) < BOX_Y + 2 and math.copysign(1, goal_x) * end[0] > BOX_X - 4:
            return "cross"
    return "pass"


def analyse(path: Path) -> list[dict]:
    g = logs.read(path, lenient=True)
    f = g.frames
    mode = f["play_mode"].astype(str).to_numpy()
    touches = _touches(f)
    events = []
    for i in range(1, len(f)):
        if mode[i] == mode[i - 1] or not mode[i].startswith(("corner_kick_", "goal_kick_", "kick_in_")):
            continue
        kind = "corner" if mode[i].startswith("corner") else "goal_kick" if mode[i].startswith("goal_kick") else "kick_in"
        taker = mode[i][-1]
        # The side defending the goal line the ball crossed (for a kick-in: the
        # side that put the ball into touch, named "def" below).
        defender = taker if kind == "goal_kick" else ("r" if taker == "l" else "l")
        goal_x = -HALF_LENGTH if defender == "l" else HALF_LENGTH
        before = [t for t in touches if t["i"] <= i and t["i"] > i - 150]
        if not before:
            events.append({"log": path.name, "event": kind, "last": "none"})
            continue
        last = before[-1]
        own = "def" if last["side"] == defender else "att"
        in_box = abs(last["bx"] - goal_x) < HALF_LENGTH - BOX_X and abs(last["by"]) < BOX_Y
        prev_att = [t for t in before[:-1] if t["side"] != defender and t["kind"] == "kick"]
        situation = _aim(prev_att[-1], goal_x) if prev_att and last["i"] - prev_att[-1]["i"] < 40 else "none"
        if own == "att" and last["kind"] == "kick":
            situation = _aim(last, goal_x)
        goalie = last["unum"] == 1 and own == "def"
        events.append({"log": path.name, "event": kind, "last": f"{own}-{'goalie' if goalie else 'field'}-{last['kind']}",
                       "in_box": bool(in_box), "situation": situation, "x": round(abs(last["bx"]), 1),
                       "y": round(abs(last["by"]), 1), "cycles_to_out": int(i - last["i"]),
                       "speed": round(math.hypot(last["vx"], last["vy"]), 2)})
    return events


def deep_touches(path: Path) -> list[dict]:
    """Every defender's touch (kick, tackle, catch) with the ball within 16.5 m of its own goal line,
    and what became of the ball: ``corner``, ``goal_kick``, ``kick_in``, ``goal``, ``mate`` (a mate
    touched it next), ``opponent`` (an opponent did) or ``other``."""
    g = logs.read(path, lenient=True)
    f = g.frames
    mode = f["play_mode"].astype(str).to_numpy()
    touches = _touches(f)
    out = []
    for a, t in enumerate(touches):
        goal_x = -HALF_LENGTH if t["side"] == "l" else HALF_LENGTH
        if abs(t["bx"] - goal_x) > HALF_LENGTH - BOX_X or t["kind"] == "body":
            continue
        nxt = touches[a + 1] if a + 1 < len(touches) else None
        end = nxt["i"] if nxt else len(f)
        fate = "other"
        for j in range(t["i"], min(end, len(f))):
            if mode[j] != "play_on" and mode[j] != mode[j - 1]:
                m = mode[j]
                fate = ("corner" if m.startswith("corner") else "goal_kick" if m.startswith("goal_kick")
                        else "kick_in" if m.startswith("kick_in") else "goal" if m.startswith("goal_") else m)
                break
        else:
            if nxt is not None:
                fate = "mate" if nxt["side"] == t["side"] else "opponent"
        goalie = t["unum"] == 1
        out.append({"log": path.name, "who": f"{'goalie' if goalie else 'field'}-{t['kind']}", "fate": fate})
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="+")
    ap.add_argument("--json", action="store_true", help="every event as one JSON line")
    a = ap.parse_args(argv)
    files = _files(a.paths)
    events = [e for p in files for e in analyse(p)]
    if a.json:
        for e in events:
            print(json.dumps(e))
    for kind in ("corner", "goal_kick", "kick_in"):
        ev = [e for e in events if e["event"] == kind]
        print(f"{kind}s: {len(ev)} in {len(files)} matches ({len(ev) / max(len(files), 1):.2f} a match)")
        for key in ("last", "situation", "in_box"):
            c = collections.Counter(str(e.get(key)) for e in ev)
            print(f"  by {key}: " + ", ".join(f"{k} {v}" for k, v in c.most_common()))
    deep = [e for p in files for e in deep_touches(p)]
    print(f"defenders' touches within 16.5 m of their own goal line, a match ({len(files)} matches):")
    for who in sorted({e["who"] for e in deep}):
        ev = [e for e in deep if e["who"] == who]
        c = collections.Counter(e["fate"] for e in ev)
        print(f"  {who}: {len(ev) / len(files):.1f} -> " + ", ".join(f"{k} {v / len(files):.2f}" for k, v in c.most_common()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
