"""The shot dataset as the models see it: reading, usable rows, feature sets, the test split by match.

The Parquet contract (written by shot mining, schema version "1"): one row per shot;
provenance ``source``, ``match_id``, ``cycle``, ``left_team``, ``right_team``, ``side``,
``shooter_unum``, ``profile``; float64 feature columns (NaN allowed); label ``goal``
(0/1); ``outcome``; flags ``own_goal``, ``set_play``, ``penalty_shootout``. File metadata:
``goalmine.schema_version``, ``goalmine.features`` (JSON list, in order),
``goalmine.paper_features`` (the paper's raw variables) and, when the univariate
analysis has run, ``goalmine.selected_features``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core, data
from goalmine.errors import DatasetError

SCHEMA_VERSION = "1"
FLAG_COLUMNS = ("own_goal", "set_play", "penalty_shootout")
#: Kok et al.'s two variables: the angle at the shooter between goalie and target, and the shooter-goalie distance.
KOK_FEATURES = ("angle_ball_goalie_target", "dist_ball_goalie")
#: Variables the paper's univariate analysis drops when no stored selection exists: ``time``
#: (AUC 0.504 in the paper, "irrelevant"). The paper also drops raw variables beaten by a
#: derived one, without naming them, so the fallback keeps the others.
SELECTION_DROPS = ("time",)
#: The x of the goal line the dataset's shooter attacks (goalmine_core::pitch, not retyped).
GOAL_LINE_X = dict(_core.pitch_geometry())["half_length"]


@dataclass
class ShotData:
    """A shot table with the metadata the models need."""

    frame: pd.DataFrame
    features: list[str]
    paper_features: list[str]
    selected_features: list[str] | None = None
    path: str = ""
    metadata: dict[str, str] = field(default_factory=dict)

    def usable(self, include_flagged: bool = False) -> pd.DataFrame:
        """Rows for training and evaluation: without own goals, set plays and shoot-out kicks unless asked."""
        df = self.frame
        if include_flagged:
            return df
        keep = np.ones(len(df), dtype=bool)
        for flag in FLAG_COLUMNS:
            if flag in df.columns:
                keep &= ~df[flag].fillna(False).astype(bool).to_numpy()
        return df.loc[keep]


def read_shots(path: str | Path) -> ShotData:
    """Reads a shot Parquet file (checked by :func:`goalmine.data.read_shots`) as the models see it."""
    df = data.read_shots(path)
    attrs = dict(df.attrs)
    df.attrs.clear()
    return ShotData(frame=df, features=list(attrs["goalmine.features"]),
                    paper_features=list(attrs["goalmine.paper_features"]),
                    selected_features=attrs.get("goalmine.selected_features"), path=str(attrs["goalmine.path"]),
                    metadata=dict(attrs["goalmine.metadata"]))


def resolve_features(spec: str, data: ShotData) -> list[str]:
    """Feature names for ``spec``: ``all``, ``selected``, ``kok`` or a comma-separated list.

    - ``all``: every feature in ``goalmine.features``, in that order;
    - ``selected``: ``goalmine.selected_features`` if the univariate analysis stored it, else
      ``goalmine.paper_features`` minus :data:`SELECTION_DROPS` (the paper's raw set without ``time``);
    - ``kok``: :data:`KOK_FEATURES` (computed by :func:`add_kok_features` when the file lacks them).
    """
    spec = spec.strip()
    if spec == "all":
        names = list(data.features)
    elif spec == "selected":
        names = list(data.selected_features) if data.selected_features else \
            [f for f in data.paper_features if f not in SELECTION_DROPS]
    elif spec == "kok":
        names = list(KOK_FEATURES)
    else:
        names = [n.strip() for n in spec.split(",") if n.strip()]
        if not names:
            raise DatasetError("--features is empty; give all, selected, kok or a comma-separated list",
                               kind="bad_features")
    computable = set(KOK_FEATURES)
    # Only shot variables: a provenance or outcome column (cycle, outcome_cycle, goal) would
    # leak the label or the match into the model.
    unknown = [n for n in names if n not in data.features and n not in computable]
    if unknown:
        raise DatasetError(f"unknown feature(s): {', '.join(unknown)}; the dataset has: {', '.join(data.features)}",
                           kind="unknown_features")
    if len(set(names)) != len(names):
        raise DatasetError("a feature is listed twice", kind="bad_features")
    return names


def add_kok_features(df: pd.DataFrame) -> pd.DataFrame:
    """Adds Kok et al.'s two variables if the table lacks them (a copy; the input is not changed).

    - ``angle_ball_goalie_target`` (degrees, 0..180): the angle at the ball between the lines
      to the goalie ``(goalie_x, goalie_y)`` and to the target ``(GOAL_LINE_X, target_y)``;
    - ``dist_ball_goalie`` (m): distance from ball to goalie.

    Both are NaN when there is no goalie (``goalie_x`` NaN). Coordinates are the dataset's:
    the shooter attacks the goal at x = +GOAL_LINE_X. Computed by goalmine-mining, as in the
    extracted tables.
    """
    need = [c for c in KOK_FEATURES if c not in df.columns]
    if not need:
        return df
    base = ["ball_x", "ball_y", "goalie_x", "goalie_y", "target_y"]
    lacking = [c for c in base if c not in df.columns]
    if lacking:
        raise DatasetError(f"cannot compute {', '.join(need)}: columns missing: {', '.join(lacking)}",
                           kind="missing_columns")
    out = df.copy()
    # The extractor's and the Kok policy's own function (goalmine_mining::kok_variables).
    bx, by, gx, gy, ty = (out[c].to_numpy(float).tolist() for c in base)
    angle, dist = _core.kok_variables(bx, by, gx, gy, ty, GOAL_LINE_X)
    if "angle_ball_goalie_target" in need:
        out["angle_ball_goalie_target"] = np.asarray(angle, dtype=float)
    if "dist_ball_goalie" in need:
        out["dist_ball_goalie"] = np.asarray(dist, dtype=float)
    return out


def match_keys(df: pd.DataFrame) -> np.ndarray[Any, Any]:
    """One key per row naming its match: ``source/match_id`` (or ``match_id`` without a source column)."""
    mid = df["match_id"].astype(str)
    if "source" in df.columns:
        mid = df["source"].astype(str) + "/" + mid
    return np.asarray(mid.to_numpy(), dtype=object)


def holdout_mask(df: pd.DataFrame, seed: int, test_fraction: float = 0.25) -> np.ndarray[Any, Any]:
    """Boolean mask of the test rows: a seeded ``test_fraction`` of the *matches* (all their shots).

    Splitting by match keeps the test set statistically independent of training: shots of
    one match share teams, players and conditions, so a row split would leak them.
    """
    if not 0.0 < test_fraction < 1.0:
        raise DatasetError(f"test fraction must lie in (0, 1), got {test_fraction}", kind="bad_split")
    keys = match_keys(df)
    uniq = np.unique(keys)
    if uniq.size < 2:
        raise DatasetError(f"a test set by match needs at least 2 matches; the data has {uniq.size}",
                           kind="bad_split")
    rng = np.random.default_rng(seed)
    shuffled = uniq[rng.permutation(uniq.size)]
    n_test = min(uniq.size - 1, max(1, math.floor(test_fraction * uniq.size + 0.5)))
    return np.isin(keys, shuffled[:n_test])


def feature_matrix(df: pd.DataFrame, features: list[str]) -> pd.DataFrame:
    """The columns ``features`` as float64 (Kok's two computed when missing)."""
    if any(f in KOK_FEATURES and f not in df.columns for f in features):
        df = add_kok_features(df)
    return df[features].astype(np.float64)
