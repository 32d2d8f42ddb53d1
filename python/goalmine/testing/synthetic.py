"""Synthetic shot tables with the dataset's schema and a known logistic truth (for tests and demos).

The geometry is plausible, not simulated: the ball 2-22 m from the goal line, a goalie on
the goal line side (absent in 3% of shots), 0-6 defenders between ball and goal, a target
on the goal mouth. The label is drawn from

    P(goal) = sigmoid(TRUTH_INTERCEPT + sum_k TRUTH[k] * x_k)

over a few columns (:func:`truth_probability`), where a missing goalie counts as an open
goal (``angle_ball_goalie_target`` = 60, ``dist_ball_goalie`` = 20). So a logistic regression
on those columns is the true model form, and the AUC of the truth is an upper bound the
learners can be compared with.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core
from goalmine.models._data import GOAL_LINE_X, SCHEMA_VERSION

POST_Y = float(_core.server_params("v19")["goal_width"]) / 2  # the post's y, rcssserver's goal_width / 2
PAPER_FEATURES = ["ball_x", "ball_y", "goalie_x", "goalie_y", "view_angle", "goal_opening_angle", "kick_speed",
                  "kick_direction", "target_y", "angle_ball_goalie_target", "time", "defenders_in_zone",
                  *[f"defender_{k}_{a}" for k in range(1, 7) for a in ("x", "y")]]
DERIVED_FEATURES = ["dist_ball_goalie", "dist_ball_target", "goalie_reach_margin", "p_inside_posts"]
FEATURES = PAPER_FEATURES + DERIVED_FEATURES
TRUTH_INTERCEPT = -2.2
TRUTH = {"angle_ball_goalie_target": 0.09, "dist_ball_target": -0.12, "p_inside_posts": 2.5,
         "defenders_in_zone": -0.45, "goalie_reach_margin": 0.25}


def angle_between(ax: Any, ay: Any, bx: Any, by: Any) -> Any:
    """Unsigned angle in degrees (0..180) between vectors a and b; NaN if either is NaN."""
    cross = np.asarray(ax) * by - np.asarray(ay) * bx
    dot = np.asarray(ax) * bx + np.asarray(ay) * by
    return np.degrees(np.abs(np.arctan2(cross, dot)))


def truth_probability(df: pd.DataFrame) -> np.ndarray[Any, Any]:
    """The P(goal) the labels of :func:`synthetic_shots` were drawn from."""
    open_goal = {"angle_ball_goalie_target": 60.0, "goalie_reach_margin": 4.0}
    logit = np.full(len(df), TRUTH_INTERCEPT)
    for col, beta in TRUTH.items():
        logit = logit + beta * df[col].fillna(open_goal.get(col, 0.0)).to_numpy(float)
    p: np.ndarray[Any, Any] = 1.0 / (1.0 + np.exp(-logit))
    return p


def synthetic_shots(n: int = 2000, *, seed: int = 0, n_matches: int = 40, flagged_share: float = 0.04) -> pd.DataFrame:
    """``n`` shots over ``n_matches`` matches, deterministic for ``seed``; columns in the contract's types."""
    if n < 1 or n_matches < 1:
        raise ValueError("n and n_matches must be positive")
    rng = np.random.default_rng(seed)
    bx = GOAL_LINE_X - rng.uniform(2.0, 22.0, n)
    by = np.clip(rng.normal(0.0, 8.0, n), -25.0, 25.0)
    has_goalie = rng.random(n) > 0.03
    gx = np.where(has_goalie, GOAL_LINE_X - rng.uniform(0.5, 6.0, n), np.nan)
    gy = np.where(has_goalie, 0.3 * by + rng.normal(0.0, 1.5, n), np.nan)
    ty = rng.uniform(-POST_Y - 1.0, POST_Y + 1.0, n)
    d_target = np.hypot(GOAL_LINE_X - bx, ty - by)
    kick_dir = np.degrees(np.arctan2(ty - by, GOAL_LINE_X - bx))
    opening = angle_between(GOAL_LINE_X - bx, POST_Y - by, GOAL_LINE_X - bx, -POST_Y - by)
    agt = angle_between(gx - bx, gy - by, GOAL_LINE_X - bx, ty - by)
    d_goalie = np.hypot(gx - bx, gy - by)
    # Kok's lateral noise sigma(d) = -A ln(1 - d/D_max): probability the ball stays inside the posts
    from scipy.stats import norm

    a, d_max = _core.KOK_SIGMA_A, _core.KOK_SIGMA_D_MAX
    sigma = -a * np.log(1.0 - np.minimum(d_target, d_max - 1.0) / d_max)
    p_inside = norm.cdf((POST_Y - ty) / sigma) - norm.cdf((-POST_Y - ty) / sigma)
    reach = np.where(has_goalie, np.radians(agt) * d_goalie - 1.5 + rng.normal(0, 0.5, n), np.nan)
    n_def = rng.binomial(6, 0.3, n)
    cols: dict[str, Any] = {
        "ball_x": bx, "ball_y": by, "goalie_x": gx, "goalie_y": gy,
        "view_angle": kick_dir + rng.normal(0.0, 20.0, n), "goal_opening_angle": opening,
        "kick_speed": rng.uniform(1.8, 3.0, n), "kick_direction": kick_dir, "target_y": ty,
        "angle_ball_goalie_target": agt, "time": rng.integers(1, 6000, n).astype(np.float64),
        "defenders_in_zone": n_def.astype(np.float64),
    }
    dist_order = []
    for k in range(6):
        dx = rng.uniform(0.0, 1.0, n) * (GOAL_LINE_X - bx)
        dy = by + rng.normal(0.0, 5.0, n)
        dist_order.append((np.hypot(dx, dy - by), bx + dx, dy))
    dists = np.stack([d for d, _, _ in dist_order], axis=1)
    xs = np.stack([x for _, x, _ in dist_order], axis=1)
    ys = np.stack([y for _, _, y in dist_order], axis=1)
    order = np.argsort(dists, axis=1)
    xs = np.take_along_axis(xs, order, axis=1)
    ys = np.take_along_axis(ys, order, axis=1)
    for k in range(6):
        present = n_def > k
        cols[f"defender_{k + 1}_x"] = np.where(present, xs[:, k], np.nan)
        cols[f"defender_{k + 1}_y"] = np.where(present, ys[:, k], np.nan)
    cols.update({"dist_ball_goalie": d_goalie, "dist_ball_target": d_target, "goalie_reach_margin": reach,
                 "p_inside_posts": p_inside})
    match = rng.integers(0, n_matches, n)
    side = rng.choice(np.array(["l", "r"]), n)
    df = pd.DataFrame({
        "source": "synthetic",
        "match_id": pd.Series([f"syn-{m:04d}" for m in match], dtype=object),
        "cycle": rng.integers(1, 6000, n).astype(np.int32),
        "left_team": "SynA", "right_team": "SynB", "side": side,
        "shooter_unum": rng.integers(2, 12, n).astype(np.int8), "profile": "v19",
    })
    for name in FEATURES:
        df[name] = np.asarray(cols[name], dtype=np.float64)
    p = truth_probability(df)
    goal = (rng.random(n) < p).astype(np.int8)
    df["goal"] = goal
    miss_kind = rng.choice(np.array(["caught", "out_left", "out_right"]), n)
    df["outcome"] = np.where(goal == 1, "goal", miss_kind)
    flagged = rng.random(n) < flagged_share
    which = rng.integers(0, 3, n)
    df["own_goal"] = flagged & (which == 0)
    df["set_play"] = flagged & (which == 1)
    df["penalty_shootout"] = flagged & (which == 2)
    return df


def write_shots(df: pd.DataFrame, path: str | Path, *, features: list[str] | None = None,
                paper_features: list[str] | None = None, selected: list[str] | None = None) -> Path:
    """Writes ``df`` as a shot Parquet file with the contract's metadata."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[b"goalmine.schema_version"] = SCHEMA_VERSION.encode()
    meta[b"goalmine.features"] = json.dumps(features if features is not None else FEATURES).encode()
    meta[b"goalmine.paper_features"] = json.dumps(paper_features if paper_features is not None
                                                  else PAPER_FEATURES).encode()
    if selected is not None:
        meta[b"goalmine.selected_features"] = json.dumps(selected).encode()
    p = Path(path)
    pq.write_table(table.replace_schema_metadata(meta), p)
    return p
