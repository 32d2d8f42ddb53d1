"""Shots from beside the goal: where real attacks end, and how real and engine goalies fare there.

Real helios-base and Cyrus2D attacks run down a wing to the byline and shoot along the goal line
at the near post, where the goalie stands; the engine's attacks stay central. This puts both side
by side, with the same shot detector and variables:

1. where the ball is in play_on: within 6 m of a goal line beside the goal (5 < |y| < 22), and on
   a wing (|y| > 22), as a share of the play_on cycles;
2. open-play shots by the ball's angle off the goal axis (0 = straight in front, 90 = on the goal
   line): count, P(goal) with its Wilson interval, distance, the goalie's depth and |y|, caught;
3. the goalie benchmark's shots from 12 m within 85 deg of the axis at the near post (aimed on
   the ball's side, |y| > 4 m), by the same angle bands: P(goal) against each preset's goalie;
4. at the real tight-angle shots (75-88 deg) that scored: whether the goalie sent a catch in the
   three cycles after the kick (from the .rcl), i.e. it was there and missed.

    python scripts/byline_shots.py [REAL_LOG_DIR ...] [--engine-logs DIR] [--presets mid,elite] [--shots 1000]

Defaults: the shared real logs (rcssserver-19 and cyrus-vs-helios). Engine logs come from
`goalmine compare ... -o DIR` (DIR/engine-logs) or `goalmine tournament`.
"""

from __future__ import annotations

import argparse
import glob
import os
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))

from goalmine import data, logs  # noqa: E402
from goalmine.bench import bench_goalie  # noqa: E402
from goalmine.compare import wilson_interval  # noqa: E402

HALF_LENGTH = 52.5
ANGLE_BANDS = [0.0, 50.0, 65.0, 75.0, 85.0, 90.0]
SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "real-logs"  # ../shared beside the repository


def game_logs(paths: list[str]) -> list[str]:
    out: list[str] = []
    for p in paths:
        out += sorted(glob.glob(os.path.join(p, "*.rcg*"))) if os.path.isdir(p) else [p]
    return out


def ball_places(paths: list[str]) -> tuple[float, float]:
    """Shares (%) of play_on cycles with the ball by the byline beside the goal, and on a wing."""
    byline = wing = total = 0
    for p in paths:
        f = logs.read(p).frames
        f = f[f.play_mode == "play_on"]
        depth = HALF_LENGTH - f.ball_x.abs()
        ay = f.ball_y.abs()
        byline += int(((depth < 6.0) & (ay > 5.0) & (ay < 22.0)).sum())
        wing += int((ay >= 22.0).sum())
        total += len(f)
    return 100.0 * byline / max(total, 1), 100.0 * wing / max(total, 1)


def off_axis_angle(x: pd.Series, y: pd.Series) -> pd.Series:
    """The ball's angle (deg) off the goal axis: 0 straight in front of the goal, 90 on the goal line."""
    return pd.Series(np.degrees(np.arctan2(y.abs(), (HALF_LENGTH - x.abs()).clip(lower=0.0))), index=x.index)


def by_angle(shots: pd.DataFrame) -> pd.DataFrame:
    s = shots[shots.set_play == 0].copy()
    s["band"] = pd.cut(off_axis_angle(s.ball_x, s.ball_y), ANGLE_BANDS)
    rows = []
    for band, g in s.groupby("band", observed=True):
        lo, hi = wilson_interval(int(g.goal.sum()), len(g))
        rows.append({"angle": str(band), "shots": len(g), "P(goal)": g.goal.mean(), "95%": f"{lo:.2f}-{hi:.2f}",
                     "dist": g.dist_ball_goal_centre.median(),
                     "goalie depth": (HALF_LENGTH - g.goalie_x.abs()).median(),
                     "goalie |y|": g.goalie_y.abs().median(), "caught": (g.outcome == "caught").mean()})
    return pd.DataFrame(rows).round(2)


def goalie_tried(shots: pd.DataFrame) -> tuple[int, int]:
    """Of the real tight-angle goals with a command log: how many saw the goalie send a catch."""
    s = shots[(shots.set_play == 0) & (shots.goal == 1)]
    s = s[(off_axis_angle(s.ball_x, s.ball_y) > 75.0) & (off_axis_angle(s.ball_x, s.ball_y) < 88.0)]
    logged = tried = 0
    for src, g in s.groupby("source"):
        rcl = re.sub(r"\.rcg(\.gz)?$", r".rcl\1", src)
        if not os.path.exists(rcl):
            continue
        e = logs.read_rcl(rcl).entries
        catches = e[e.command == "catch"]
        for _, r in g.iterrows():
            team = r.right_team if r.side == "l" else r.left_team
            logged += 1
            hit = catches[(catches.team == team) & (catches.time > r.cycle) & (catches.time <= r.cycle + 3)]
            tried += int(len(hit) > 0)
    return logged, tried


def bench_bands(preset: str, shots: int) -> pd.DataFrame:
    r = bench_goalie(preset, distances=[12.0], shots=shots, seed=0, max_angle_deg=85.0, workers=os.cpu_count() or 1)
    s = r.shots
    near = s[s.on_target & (s.target_y * s.ball_y > 0) & (s.target_y.abs() > 4.0)].copy()
    near["band"] = pd.cut(near.angle_deg.abs(), ANGLE_BANDS[:-1])
    rows = []
    for band, g in near.groupby("band", observed=True):
        goals = int((g.outcome == "goal").sum())
        lo, hi = wilson_interval(goals, len(g))
        rows.append({"angle": str(band), "preset": preset, "near-post shots": len(g), "P(goal)": goals / len(g),
                     "95%": f"{lo:.2f}-{hi:.2f}", "saveable": int(g.saveable.sum())})
    return pd.DataFrame(rows).round(2)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("real", nargs="*", default=[str(SHARED / "rcssserver-19"), str(SHARED / "cyrus-vs-helios")])
    ap.add_argument("--engine-logs", default=None)
    ap.add_argument("--presets", default="mid,elite")
    ap.add_argument("--shots", type=int, default=1000, help="bench shots (12 m, within 85 deg)")
    a = ap.parse_args()
    pd.set_option("display.width", 200)
    sides = [("real", game_logs(a.real))]
    if a.engine_logs:
        sides.append(("engine", game_logs([a.engine_logs])))
    for name, paths in sides:
        byline, wing = ball_places(paths)
        print(f"{name} ({len(paths)} logs): ball by the byline beside the goal {byline:.1f} % of play_on, "
              f"on a wing {wing:.1f} %")
    for name, paths in sides:
        shots = data.extract(paths).shots
        print(f"\n{name}: open-play shots by the ball's angle off the goal axis (deg)")
        print(by_angle(shots).to_string(index=False))
        if name == "real":
            logged, tried = goalie_tried(shots)
            print(f"real goals from 75-88 deg with a command log: {logged}; the goalie sent a catch within "
                  f"3 cycles of the kick in {tried} of them")
    print("\ngoalie bench, 12 m, within 85 deg, near-post shots, seed 0")
    print(pd.concat([bench_bands(p, a.shots) for p in a.presets.split(",")]).to_string(index=False))


if __name__ == "__main__":
    main()
