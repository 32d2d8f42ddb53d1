"""The defence's shape in front of its goal, real against engine: the back line, the central zone before the goal, how goals are set up.

Real helios-base and Cyrus2D defences hold a flat back line a few metres goal-side of the ball, so the central zone
before their goal is seldom entered and few goals come from a ball played behind the line. Per side of the
comparison, from the game logs' frames in play_on (a player "has" the ball within the default type's kickable
distance; depths are metres from the defended goal line, along the pitch's length):

1. the back line while an opponent has the ball 15-50 m from the defended goal line: per frame the mean depth
   of the defending side's four deepest field players less the ball's (negative: goal-side of it), and the
   spread from the deepest to the fourth; medians over the frames, by the ball's depth;
2. entries into the central zone before the goal (depth 10.5-27.5 m, the area's front 6 m and the 11 m in
   front of it, |y| < 14 m: a carrier there whose side did not have it there at the previous carrier frame),
   per match, by how the ball got there: a pass or a dribble from deeper (depth > 27.5 m), from a wing or from
   nearer the goal (depth < 10.5 m), won back from the defenders, or the first touch after a stop of play;
3. goals by how the scorer got the ball: a mate's pass received in front of the defence, or behind its
   second-deepest field player (a ball played in behind the line), or won off a defender; "last touch by the
   defence" when a defender or the goalie touched the ball last (a body deflection off a defender counts as won
   off him);
4. the goalie's catches by the touch before: an opponent's shot, cross or pass (by the kick's distance to the
   goal) or tackle, or a mate's touch.

    python scripts/defence_shape.py [REAL_LOG_DIR ...] --engine-logs DIR [--max-logs 20]

Defaults: the shared real logs (rcssserver-19 and cyrus-vs-helios). Engine logs come from
`goalmine compare ... -o DIR` (DIR/engine-logs).
"""

from __future__ import annotations

import collections

import numpy as np
import pandas as pd

from corner_origins import _aim, _touches
from goalmine import logs
from wing_play import _PITCH, PENALTY_X, WING_Y, log_sets, owners

HALF_LENGTH = _PITCH["half_length"]
#: The central zone before the goal: depth from the goal line (m) and half-width.
ZONE_DEPTH = (HALF_LENGTH - PENALTY_X - 6.0, HALF_LENGTH - PENALTY_X + 11.0)
ZONE_HALF_WIDTH = WING_Y


def _depths(fr: pd.DataFrame, i: int, side: str, sign: float) -> np.ndarray:
    """Sorted depths of `side`'s field players (2-11) from the goal they defend, in frame i."""
    return np.sort([HALF_LENGTH + sign * fr.at[i, f"{side}{u}_x"] for u in range(2, 12) if f"{side}{u}_x" in fr])


def back_line(paths: list[str]) -> pd.DataFrame:
    rows = []
    for path in paths:
        fr = logs.read(path, lenient=True).frames.reset_index(drop=True)
        on = (fr["play_mode"] == "play_on").to_numpy()
        who = owners(fr)
        bx = fr["ball_x"].to_numpy()
        for i in np.flatnonzero((who != "") & on):
            attacker = who[i][0]
            defender, sign = ("r", -1.0) if attacker == "l" else ("l", 1.0)
            ball = HALF_LENGTH + sign * bx[i]
            if not 15.0 <= ball <= 50.0:
                continue
            line = _depths(fr, i, defender, sign)[:4]
            rows.append((ball, line.mean() - ball, line[-1] - line[0]))
    d = pd.DataFrame(rows, columns=["ball", "line_minus_ball", "spread"])
    d["ball_depth"] = pd.cut(d["ball"], [15, 25, 35, 50], include_lowest=True)
    return d.groupby("ball_depth", observed=True).agg(
        frames=("ball", "size"), line_minus_ball=("line_minus_ball", "median"), spread=("spread", "median")).round(1)


def zone_entries(paths: list[str]) -> tuple[float, collections.Counter]:
    origins: collections.Counter = collections.Counter()
    for path in paths:
        fr = logs.read(path, lenient=True).frames.reset_index(drop=True)
        on = (fr["play_mode"] == "play_on").to_numpy()
        who = owners(fr)
        bx, by = fr["ball_x"].to_numpy(), fr["ball_y"].to_numpy()
        last, last_depth, last_y, was_in = "", 0.0, 0.0, ""
        for i in range(len(fr)):
            if not on[i]:
                last, was_in = "", ""
                continue
            carrier = who[i]
            if not carrier:
                continue
            sign = 1.0 if carrier[0] == "l" else -1.0
            depth, y = HALF_LENGTH - sign * bx[i], by[i]
            inside = ZONE_DEPTH[0] <= depth <= ZONE_DEPTH[1] and abs(y) < ZONE_HALF_WIDTH
            if inside and was_in != carrier[0]:
                if not last:
                    origin = "first touch after a stop"
                elif last[0] != carrier[0]:
                    origin = "won back"
                else:
                    how = "dribble" if last == carrier else "pass"
                    where = "a wing" if abs(last_y) >= ZONE_HALF_WIDTH else "deeper" if last_depth > ZONE_DEPTH[1] else "nearer the goal"
                    origin = f"{how} from {where}"
                origins[origin] += 1
            was_in = carrier[0] if inside else ""
            last, last_depth, last_y = carrier, depth, y
    return sum(origins.values()) / max(len(paths), 1), origins


def goal_build_up(paths: list[str]) -> collections.Counter:
    how: collections.Counter = collections.Counter()
    for path in paths:
        fr = logs.read(path, lenient=True).frames.reset_index(drop=True)
        mode = fr["play_mode"].astype(str).to_numpy()
        touches = _touches(fr)
        # Into goal_l / goal_r (not goal_kick_*): a goal.
        for i in np.flatnonzero((mode[1:] != mode[:-1]) & np.isin(mode[1:], ("goal_l", "goal_r"))) + 1:
            scorer = mode[i][-1]
            before = [t for t in touches if t["i"] <= i]
            if not before:
                continue
            shot = before[-1]
            if shot["side"] != scorer:
                how["last touch by the defence"] += 1
                continue
            j = len(before) - 1
            while j > 0 and (before[j - 1]["side"], before[j - 1]["unum"]) == (scorer, shot["unum"]):
                j -= 1
            if j == 0:
                continue
            prev = before[j - 1]
            if prev["side"] != scorer:
                how["won off a defender"] += 1
                continue
            defender, sign = ("r", -1.0) if scorer == "l" else ("l", 1.0)
            k = prev["i"]
            line = _depths(fr, k, defender, sign)
            receiver = HALF_LENGTH + sign * fr.at[k, f"{scorer}{shot['unum']}_x"]
            how["pass received behind the line" if receiver < line[1] else "pass received in front of the line"] += 1
    return how


def catch_origins(paths: list[str]) -> collections.Counter:
    before_catch: collections.Counter = collections.Counter()
    for path in paths:
        touches = _touches(logs.read(path, lenient=True).frames.reset_index(drop=True))
        for prev, catch in zip(touches, touches[1:]):
            if catch["kind"] != "catch":
                continue
            goal_x = -HALF_LENGTH if catch["px"] < 0 else HALF_LENGTH
            if prev["side"] == catch["side"]:
                before_catch[f"a mate's {prev['kind']}"] += 1
            elif prev["kind"] == "kick":
                d = float(np.hypot(prev["bx"] - goal_x, prev["by"]))
                before_catch[f"{_aim(prev, goal_x)} from {'< 15' if d < 15 else '15-25' if d < 25 else '> 25'} m"] += 1
            else:
                before_catch[f"an opponent's {prev['kind']}"] += 1
    return before_catch


def main() -> None:
    for name, paths in log_sets(__doc__.split("\n")[0]):
        print(f"== {name} ({len(paths)} logs)")
        print("back line (median m, four deepest field players) by the ball's depth:")
        print(back_line(paths).to_string())
        per_match, origins = zone_entries(paths)
        total = max(sum(origins.values()), 1)
        print(f"entries into the central zone before the goal: {per_match:.1f} a match; "
              + ", ".join(f"{k} {v / max(len(paths), 1):.1f} ({v / total:.0%})" for k, v in origins.most_common()))
        goals = goal_build_up(paths)
        n = max(sum(goals.values()), 1)
        print(f"goals ({sum(goals.values())}): " + ", ".join(f"{k} {v} ({v / n:.0%})" for k, v in goals.most_common()))
        catches = catch_origins(paths)
        m = max(len(paths), 1)
        print(f"catches {sum(catches.values()) / m:.2f} a match, by the touch before: "
              + ", ".join(f"{k} {v / m:.2f}" for k, v in catches.most_common()))


if __name__ == "__main__":
    main()
