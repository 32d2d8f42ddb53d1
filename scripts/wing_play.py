"""Wing play near the goal, real against engine: does the carrier get to the byline, and who closes him down?

Real helios-base and Cyrus2D attacks run down a wing to the byline beside the goal; real defences let
the winger run there and guard the area. Per side of the comparison, from the game logs' frames in
play_on (a player "has" the ball within the default type's kickable distance, 1.085 m; coordinates of
the side in possession, attacking +x):

1. wing possessions: a carrier on the ball at x 30-46 m, |y| > 14 m; per match, and the share in
   which, before the other side touches the ball or play stops (at most 60 cycles), the ball reaches
   the byline beside the goal (x > 47 m, 5 < |y| < 22 m), and the share in which the carrier himself
   takes it there; the median x the ball reaches;
2. the nearest opponent's median distance (m) to a carrier at x 36-52.5 m and |y| > 12 m, and the
   median number of opponents in the penalty area, by x (36-42, 42-47, 47-52.5) and |y| (12-18,
   18-24, > 24).

    python scripts/wing_play.py [REAL_LOG_DIR ...] --engine-logs DIR [--max-logs 20]

Defaults: the shared real logs (rcssserver-19 and cyrus-vs-helios). Engine logs come from
`goalmine compare ... -o DIR` (DIR/engine-logs).
"""

from __future__ import annotations

import argparse
import glob
import os
from pathlib import Path

import numpy as np
import pandas as pd

from goalmine import _core, logs

_SP, _PITCH = _core.server_params("v19"), dict(_core.pitch_geometry())
#: The default player type's kickable distance, and the attacked penalty area (x beyond, |y| within).
KICKABLE = float(_SP["player_size"]) + float(_SP["kickable_margin"]) + float(_SP["ball_size"])
PENALTY_X = _PITCH["half_length"] - _PITCH["penalty_area_length"]
PENALTY_HALF_WIDTH = _PITCH["penalty_area_width"] / 2.0
SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "real-logs"
#: |y| (m) beyond which the ball is on a wing (the team's own `field::WING_Y`).
WING_Y = 14.0


def owners(fr: pd.DataFrame) -> np.ndarray:
    """Per frame the player ("l7", "r2") nearest the ball if within the kickable distance, else ""."""
    bx, by = fr["ball_x"].to_numpy(), fr["ball_y"].to_numpy()
    best = np.full(len(fr), np.inf)
    who = np.full(len(fr), "", dtype=object)
    for side in "lr":
        for unum in range(1, 12):
            if f"{side}{unum}_x" not in fr:
                continue
            d = np.hypot(fr[f"{side}{unum}_x"].to_numpy() - bx, fr[f"{side}{unum}_y"].to_numpy() - by)
            nearer = d < best
            best = np.where(nearer, d, best)
            who = np.where(nearer, f"{side}{unum}", who)
    return np.where(best <= KICKABLE, who, "")


def wing_possessions(paths: list[str]) -> dict[str, float]:
    n = reached = by_dribble = 0
    max_x = []
    for path in paths:
        fr = logs.read(path, lenient=True).frames.reset_index(drop=True)
        on = (fr["play_mode"] == "play_on").to_numpy()
        who = owners(fr)
        bx, by = fr["ball_x"].to_numpy(), fr["ball_y"].to_numpy()
        i = 0
        while i < len(fr):
            carrier = who[i]
            sign = 1.0 if carrier[:1] == "l" else -1.0
            if not carrier or not on[i] or not (30 <= bx[i] * sign <= 46 and abs(by[i]) > WING_Y):
                i += 1
                continue
            n += 1
            got, furthest, j = False, bx[i] * sign, i
            for j in range(i, min(len(fr), i + 60)):
                x = bx[j] * sign
                if not on[j] or (who[j] and who[j][0] != carrier[0]):
                    break
                furthest = max(furthest, x)
                if not got and x > 47 and 5 < abs(by[j]) < 22:
                    got = True
                    # The carrier himself, still on the ball or the last one to have had it.
                    last = next((who[k] for k in range(j, i - 1, -1) if who[k]), carrier)
                    by_dribble += last == carrier
            reached += got
            max_x.append(furthest)
            i = j + 1
    matches = max(len(paths), 1)
    return {"per_match": n / matches, "reach_byline": reached / max(n, 1), "by_dribble": by_dribble / max(n, 1),
            "median_max_x": float(np.median(max_x)) if max_x else float("nan")}


def pressure(paths: list[str]) -> pd.DataFrame:
    rows = []
    for path in paths:
        fr = logs.read(path, lenient=True).frames
        fr = fr[fr["play_mode"] == "play_on"].reset_index(drop=True)
        who = owners(fr)
        bx, by = fr["ball_x"].to_numpy(), fr["ball_y"].to_numpy()
        for i in np.flatnonzero(who != ""):
            side = who[i][0]
            other, sign = ("r", 1.0) if side == "l" else ("l", -1.0)
            x, y = bx[i] * sign, abs(by[i])
            if not (36 <= x <= 52.5 and y > 12):
                continue
            opp = [(fr.at[i, f"{other}{u}_x"] * sign, fr.at[i, f"{other}{u}_y"]) for u in range(1, 12)
                   if f"{other}{u}_x" in fr]
            nearest = min(np.hypot(ox * sign - bx[i], oy - by[i]) for ox, oy in opp)
            in_area = sum(1 for ox, oy in opp if ox > PENALTY_X and abs(oy) < PENALTY_HALF_WIDTH)
            rows.append((x, y, nearest, in_area))
    d = pd.DataFrame(rows, columns=["x", "y", "nearest", "in_area"])
    d["x_bin"] = pd.cut(d["x"], [36, 42, 47, 52.5])
    d["y_bin"] = pd.cut(d["y"], [12, 18, 24, 40])
    return d.groupby(["x_bin", "y_bin"], observed=True).agg(
        frames=("nearest", "size"), nearest=("nearest", "median"), in_area=("in_area", "median")).round(2)


def log_sets(description: str) -> list[tuple[str, list[str]]]:
    """The command line of the real-against-engine scripts (`REAL_LOG_DIR... --engine-logs DIR [--max-logs N]`):
    the real game logs and the first engine ones, as ("real", paths) and ("engine", paths)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("real", nargs="*", default=[str(SHARED / "rcssserver-19"), str(SHARED / "cyrus-vs-helios")])
    ap.add_argument("--engine-logs", required=True)
    ap.add_argument("--max-logs", type=int, default=20, help="engine logs read (sorted by name)")
    a = ap.parse_args()
    real = sorted(p for d in a.real for p in glob.glob(os.path.join(d, "*.rcg*")))
    engine = sorted(glob.glob(os.path.join(a.engine_logs, "*.rcg*")))[: a.max_logs]
    return [("real", real), ("engine", engine)]


def main() -> None:
    for name, paths in log_sets(__doc__.split("\n")[0]):
        w = wing_possessions(paths)
        print(f"{name} ({len(paths)} logs): {w['per_match']:.1f} wing possessions a match; the ball reaches the "
              f"byline in {w['reach_byline']:.0%}, the carrier takes it there in {w['by_dribble']:.0%}; "
              f"median furthest x {w['median_max_x']:.1f} m")
        print(pressure(paths).to_string())


if __name__ == "__main__":
    main()
