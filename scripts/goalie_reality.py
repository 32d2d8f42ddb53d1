"""The goalie next to real logs: P(goal) by goalie reach margin and where the goalie stands.

Usage: ``python scripts/goalie_reality.py NAME SHOTS.parquet LOGDIR [NAME SHOTS.parquet LOGDIR ...]``

For each source (shots mined by ``goalmine extract`` from the logs in ``LOGDIR``, or by
``goalmine tournament --shots``): open-play shots (no set plays, shoot-outs or own goals) pooled
by ``goalie_reach_margin`` into <= -1, -1..+1 and > +1 cycles with their goal rate and 95 % Wilson
interval; the share of shots within 15 m; and the medians, over play_on frames with the ball within
40 m of a goal, of that goal's goalie depth off its line and |y|, and of the ball's |y|, by the
ball's distance to the goal (the issue's table). Prints JSON, one object per source.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from goalmine import logs
from goalmine._significance import wilson_interval
from goalmine.play import GOAL_LINE_X

MARGIN_BINS = [(-np.inf, -1.0, "<= -1"), (-1.0, 1.0, "-1..+1"), (1.0, np.inf, "> +1")]
DISTANCE_BINS = [(10, 15), (15, 20), (20, 25), (25, 30), (30, 40)]


def margin_table(shots: pd.DataFrame) -> list[dict[str, object]]:
    open_play = shots[~shots.set_play & ~shots.penalty_shootout & ~shots.own_goal]
    rows = []
    for lo, hi, name in MARGIN_BINS:
        m = open_play.goalie_reach_margin
        sel = open_play[(m > lo) & (m <= hi)] if np.isfinite(lo) else open_play[m <= hi]
        n, goals = len(sel), int(sel.goal.sum())
        ci = wilson_interval(goals, n)
        rows.append({"bin": name, "shots": n, "goals": goals, "rate": goals / n if n else None,
                     "ci": [ci.low, ci.high] if ci is not None else None})
    return rows


def goalie_places(log_dir: Path) -> list[dict[str, object]]:
    parts = []
    for path in sorted(log_dir.rglob("*.rcg*")):
        f = logs.read(path).frames
        f = f[f.play_mode == "play_on"]
        for side, sign in (("l", -1.0), ("r", 1.0)):
            goal_x = sign * GOAL_LINE_X
            dist = np.hypot(f.ball_x - goal_x, f.ball_y)
            parts.append(pd.DataFrame({"dist": dist, "depth": (f[f"{side}1_x"] - goal_x).abs(),
                                       "abs_y": f[f"{side}1_y"].abs(), "ball_abs_y": f.ball_y.abs()}))
    frame = pd.concat(parts, ignore_index=True)
    rows = []
    for lo, hi in DISTANCE_BINS:
        sel = frame[(frame.dist >= lo) & (frame.dist < hi)]
        rows.append({"ball_distance": f"{lo}-{hi}", "frames": len(sel), "depth": float(sel.depth.median()),
                     "abs_y": float(sel.abs_y.median()), "ball_abs_y": float(sel.ball_abs_y.median())})
    return rows


def main(argv: list[str]) -> None:
    if len(argv) % 3 != 0 or not argv:
        raise SystemExit(__doc__)
    for i in range(0, len(argv), 3):
        name, shots_path, log_dir = argv[i], Path(argv[i + 1]), Path(argv[i + 2])
        shots = pd.read_parquet(shots_path)
        open_play = shots[~shots.set_play & ~shots.penalty_shootout & ~shots.own_goal]
        within_15 = float((open_play.dist_ball_goal_centre <= 15.0).mean()) if len(open_play) else None
        print(json.dumps({"source": name, "shots": len(open_play), "within_15m": within_15,
                          "margin": margin_table(shots), "goalie": goalie_places(log_dir)}))


if __name__ == "__main__":
    main(sys.argv[1:])
