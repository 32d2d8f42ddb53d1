"""Where attacks go, in rcssserver game logs: kicks in the final third and the defence near its goal.

    python scripts/attack_shape.py LOG.rcg[.gz]...

Reads each log with `goalmine.logs.read` and prints, per match:

* the kicks (and tackles) in play of the side in possession, by where the ball was, in that side's
  attacking direction: rows x 17.5-25-32-38-44-52.5, columns |y| 0-5-10-15-20-25-30-40;
* while the ball is 12-28 m from a goal in play: how many field players of the defending side stand
  within 22.5 m of their goal line (x beyond -30 in their own coordinates), in the centre (|y| < 12)
  and wide; how many attackers are inside the penalty area; and how deep the defending side's
  second-last player (its offside line, the goalie counted) stands: the share of frames with it
  inside the penalty area's depth (16.5 m from the goal line) and its median distance from the line.

A kick is a rise of a player's kick or tackle counter between two frames; the ball's position in the
frame before is where it was kicked. Real helios-base and Cyrus2D logs against the engine's (`goalmine
match --log DIR`, `goalmine compare ... -o DIR` keeps them under DIR/engine-logs) show how far apart
the shapes of their attacks are. This is a look at the play, not a shot figure (those are `goalmine
compare`'s).
"""

from __future__ import annotations

import sys

import numpy as np

from goalmine import _core, logs

X_EDGES = (17.5, 25.0, 32.0, 38.0, 44.0, 52.6)
Y_EDGES = (0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0)


def kick_heat(frames, half_length: float) -> np.ndarray:
    heat = np.zeros((len(X_EDGES) - 1, len(Y_EDGES) - 1))
    play_on = (frames["play_mode"] == "play_on").to_numpy()
    bx, by = frames["ball_x"].to_numpy(), frames["ball_y"].to_numpy()
    for side, sign in (("l", 1.0), ("r", -1.0)):
        for unum in range(1, 12):
            col = f"{side}{unum}_kick_count"
            if col not in frames:
                continue
            rises = (np.diff(frames[col].to_numpy()) > 0) | (np.diff(frames[f"{side}{unum}_tackle_count"].to_numpy()) > 0)
            i = np.nonzero(rises)[0]  # the frame before each kick
            i = i[play_on[i]]
            h, _, _ = np.histogram2d(sign * bx[i], np.abs(by[i]), bins=[X_EDGES, Y_EDGES])
            heat += h
    return heat


def offside_depth(frames, half_length: float) -> np.ndarray:
    """Distance from its goal line of the defending side's second-last player, per frame with the
    ball 12-28 m from that goal in play."""
    f = frames[frames["play_mode"] == "play_on"]
    out = []
    for side, sign in (("l", 1.0), ("r", -1.0)):
        bx, by = sign * f["ball_x"].to_numpy(), sign * f["ball_y"].to_numpy()
        d = np.hypot(bx + half_length, by)
        sel = (d > 12.0) & (d < 28.0)
        xs = np.stack([sign * f[f"{side}{u}_x"].to_numpy()[sel] for u in range(1, 12) if f"{side}{u}_x" in f])
        out.append(np.sort(xs, axis=0)[1] + half_length)
    return np.concatenate(out)


def defence_shape(frames, half_length: float) -> tuple[int, float, float, float]:
    f = frames[frames["play_mode"] == "play_on"]
    rows = []
    for side, sign, other in (("l", 1.0, "r"), ("r", -1.0, "l")):
        bx, by = sign * f["ball_x"].to_numpy(), sign * f["ball_y"].to_numpy()
        d = np.hypot(bx + half_length, by)
        sel = (d > 12.0) & (d < 28.0)
        centre = np.zeros(sel.sum())
        wide = np.zeros(sel.sum())
        in_box = np.zeros(sel.sum())
        for unum in range(2, 12):
            x, y = sign * f[f"{side}{unum}_x"].to_numpy()[sel], sign * f[f"{side}{unum}_y"].to_numpy()[sel]
            centre += (x < -30.0) & (np.abs(y) < 12.0)
            wide += (x < -30.0) & (np.abs(y) >= 12.0)
            x, y = sign * f[f"{other}{unum}_x"].to_numpy()[sel], sign * f[f"{other}{unum}_y"].to_numpy()[sel]
            in_box += (x < -half_length + 16.5) & (np.abs(y) < 20.16)
        rows.append((int(sel.sum()), centre.sum(), wide.sum(), in_box.sum()))
    n = sum(r[0] for r in rows)
    return n, sum(r[1] for r in rows) / max(n, 1), sum(r[2] for r in rows) / max(n, 1), sum(r[3] for r in rows) / max(n, 1)


def main(paths: list[str]) -> None:
    half_length = dict(_core.pitch_geometry())["half_length"]
    heat = np.zeros((len(X_EDGES) - 1, len(Y_EDGES) - 1))
    shape = np.zeros(4)
    depth = []
    for path in paths:
        frames = logs.read(path, lenient=True).frames
        depth.append(offside_depth(frames, half_length))
        heat += kick_heat(frames, half_length)
        n, c, w, b = defence_shape(frames, half_length)
        shape += (n, c * n, w * n, b * n)
    m = max(len(paths), 1)
    print(f"{len(paths)} logs; kicks in play per match, attacking direction (columns |y| {Y_EDGES})")
    for k in range(len(X_EDGES) - 1):
        print(f"  x {X_EDGES[k]:4.1f}-{min(X_EDGES[k + 1], 52.5):4.1f}: " + " ".join(f"{v / m:6.1f}" for v in heat[k]))
    n = max(shape[0], 1.0)
    print(f"ball 12-28 m from a goal ({shape[0] / m:.0f} frames per match): defenders within 22.5 m of their line "
          f"{shape[1] / n:.1f} central + {shape[2] / n:.1f} wide; attackers in the area {shape[3] / n:.1f}")
    depth = np.concatenate(depth) if depth else np.zeros(0)
    if depth.size:
        print(f"  second-last defender: inside the area's depth in {np.mean(depth < 16.5):.0%} of those frames, "
              f"median {np.median(depth):.1f} m from the goal line")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
