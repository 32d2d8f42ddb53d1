"""The engine next to real logs: ``goalmine compare``.

Real rcssserver logs and engine matches go through the same code: the same shot detector and
shot variables (:func:`goalmine.data.extract`), the same log summary (``goalmine log info``) and
the same frame columns (:func:`goalmine.logs.read`). The engine side is either engine logs (a
tournament played here with ``engine_teams``, or logs given) or a shots table alone, in which case
the match and goalie sections are left out. What is compared:

* P(goal) of open-play shots by the goalie's reach margin (coarse: <= -1, -1..+1, > +1 cycles;
  and finer bins) and by distance, with 95 % Wilson intervals; for each coarse bin with at least
  :data:`MIN_REAL_SHOTS` real shots, whether the engine's rate lies inside the real interval;
* P(goal) by the shot's angle off the goal axis (0: in front of the goal; 75-90: from the byline
  beside it), with the share of shots from each angle;
* the shot distances (histogram, share within 15 m) and the univariate AUC of every variable;
* where the goalie stands (median depth off its line and |y|) and where the ball is (median |y|)
  by the ball's distance to the goal, in play_on; and how often the goalie is on the move while an
  opponent has the ball at its feet (real goalies wait at rest for the shot);
* per match: goals, shots, catches, corners, kick-ins, goal kicks, free kicks, offsides, fouls,
  tackles;
* with a model file: its calibration on the real shots (mean predicted vs observed goal rate,
  ECE next to the ECE a perfectly calibrated model would show on that many shots, reliability).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core, data, logs, metrics
from goalmine.experiment.intervals import wilson_interval as wilson
from goalmine.analysis import open_play, univariate
from goalmine.errors import ParamError

__all__ = ["ANGLE_BINS", "COARSE_REACH_BINS", "Comparison", "GOALIE_MOVING_SPEED", "MIN_REAL_SHOTS",
           "angle_off_goal_axis", "compare", "goal_probability", "goal_rates", "log_statistics", "model_calibration",
           "wilson_interval"]

#: Reach-margin bins (cycles; negative: the goalie gets to the shot path before the ball).
COARSE_REACH_BINS: tuple[float, ...] = (-math.inf, -1.0, 1.0, math.inf)
FINE_REACH_BINS: tuple[float, ...] = (-math.inf, -6.0, -3.0, -1.0, 0.0, 1.0, 3.0, math.inf)
#: Shot distance bins (m from the goal centre).
DISTANCE_BINS: tuple[float, ...] = (0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, math.inf)
#: Bins of the shot's angle off the goal axis (degrees): 75-90 is the byline beside the goal, where 40 %
#: of the open-play shots of the shared helios-base and Cyrus2D logs come from (the goalie on its near post).
ANGLE_BINS: tuple[float, ...] = (0.0, 30.0, 45.0, 60.0, 75.0, 90.0)
#: Ball distance bins for the goalie's position (m from the goal it defends).
GOALIE_BALL_BINS: tuple[float, ...] = (0.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0)
#: A goalie whose logged speed exceeds this (m/cycle) is on the move. Game logs store the velocity
#: after the step's decay (rcss-physics 3), so a goalie running flat out shows about 0.4 and one
#: standing still 0; 0.2 is a goalie still dashing, or one that dashed hard a cycle ago.
GOALIE_MOVING_SPEED = 0.2
#: A coarse bin is checked only with at least this many real shots.
MIN_REAL_SHOTS = 10
#: Play modes counted per match, by the prefix of their name (each change into one counts once).
RESTARTS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("corners", ("corner_kick_",)),
    ("kick_ins", ("kick_in_",)),
    ("goal_kicks", ("goal_kick_",)),
    ("free_kicks", ("free_kick_", "indirect_free_kick_")),
    ("offsides", ("offside_",)),
    ("fouls", ("foul_",)),
)


def wilson_interval(goals: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a goal rate (the experiments' one); (nan, nan) for no shots."""
    ci = wilson(goals, n, level)
    return (math.nan, math.nan) if ci is None else (ci.low, ci.high)


def _bin_labels(edges: Sequence[float]) -> list[str]:
    def fmt(v: float) -> str:
        return f"{v:g}"

    labels = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        labels.append(f"<= {fmt(hi)}" if lo == -math.inf else f"> {fmt(lo)}" if hi == math.inf else
                      f"{fmt(lo)}..{fmt(hi)}")
    return labels


def goal_rates(shots: pd.DataFrame, column: str, edges: Sequence[float]) -> pd.DataFrame:
    """Per bin of ``column`` (right-closed), the open-play shots, goals, rate and its Wilson interval."""
    rows = open_play(shots)
    x = rows[column].to_numpy(dtype=float)
    idx = np.digitize(x, np.asarray(edges[1:-1]), right=True)
    out = []
    for k, label in enumerate(_bin_labels(edges)):
        sel = (idx == k) & np.isfinite(x)
        n, goals = int(sel.sum()), int(rows["goal"].to_numpy()[sel].sum())
        lo, hi = wilson_interval(goals, n)
        out.append({"bin": label, "shots": n, "goals": goals, "rate": goals / n if n else math.nan,
                    "low": lo, "high": hi})
    return pd.DataFrame(out)


def angle_off_goal_axis(shots: pd.DataFrame, half_length: float | None = None) -> np.ndarray[Any, Any]:
    """Each shot's angle (degrees, 0-90) between the goal axis and the line from the goal centre to the
    ball: 0 straight in front of the goal, 90 on the goal line. Shot tables put the attacked goal at
    ``(+half_length, 0)``."""
    if half_length is None:
        half_length = dict(_core.pitch_geometry())["half_length"]
    ahead = half_length - shots["ball_x"].to_numpy(dtype=float)
    angle: np.ndarray[Any, Any] = np.degrees(np.arctan2(np.abs(shots["ball_y"].to_numpy(dtype=float)),
                                                        np.maximum(ahead, 0.0)))
    return angle


def _kickable_distance(params: dict[str, Any], player_type: dict[str, Any] | None = None) -> float:
    """Ball-centre to player-centre distance within which a player of ``player_type`` (a row of the
    log's player types; None: the default type) kicks: the log's own parameters, or rcssserver 19's
    for a log that does not record them (old formats)."""
    defaults = _core.server_params("v19")
    row = {**defaults, **params, **(player_type or {})}
    return sum(float(row[key]) for key in ("player_size", "kickable_margin", "ball_size"))


def _kickable_by_type(params: dict[str, Any], player_types: Sequence[dict[str, Any]]) -> dict[int, float]:
    """Each heterogeneous player type's kickable distance, by type id."""
    return {int(t["id"]): _kickable_distance(params, t) for t in player_types if "id" in t}


def _goalie_samples(frames: pd.DataFrame, half_length: float, goalie_bit: int, kickable: float,
                    kickable_by_type: dict[int, float] | None = None) -> pd.DataFrame:
    """Per play_on frame and side: the ball's distance to that side's goal, the goalie's depth off its
    line, |y| and logged speed, the ball's |y|, and whether an opponent of that goalie has the ball
    within his kickable distance (his type's, ``kickable`` for a type not listed). A log whose players
    never move (a format without velocities) gives the goalie no speed (NaN)."""
    f = frames[frames["play_mode"] == "play_on"]
    bx, by = f["ball_x"].to_numpy(), f["ball_y"].to_numpy()
    velocity_cols = [c for c in f.columns if c.endswith(("_vx", "_vy")) and c[:1] in "lr"]
    has_velocity = bool(len(f)) and any(bool(np.any(f[c].to_numpy() != 0.0)) for c in velocity_cols)
    # Kickable distance by type id, any id not listed at ``kickable``.
    lut = np.full(max(kickable_by_type or {0: 0.0}) + 1, kickable)
    for tid, dist in (kickable_by_type or {}).items():
        if tid >= 0:
            lut[tid] = dist
    parts = []
    for side, other, goal_x in (("l", "r", -half_length), ("r", "l", half_length)):
        gx = np.full(len(f), np.nan)
        gy = np.full(len(f), np.nan)
        speed = np.full(len(f), np.nan)
        for unum in range(1, 12):
            col = f"{side}{unum}_state"
            if col in f.columns:
                is_goalie = (f[col].to_numpy() & goalie_bit) != 0
                gx = np.where(is_goalie, f[f"{side}{unum}_x"].to_numpy(), gx)
                gy = np.where(is_goalie, f[f"{side}{unum}_y"].to_numpy(), gy)
                if has_velocity:
                    speed = np.where(is_goalie, np.hypot(f[f"{side}{unum}_vx"].to_numpy(),
                                                         f[f"{side}{unum}_vy"].to_numpy()), speed)
        held = np.zeros(len(f), dtype=bool)
        for unum in range(1, 12):
            if f"{other}{unum}_state" in f.columns:
                # A player the log shows disabled (state 0: not connected) holds nothing.
                on = f[f"{other}{unum}_state"].to_numpy() != 0
                reach = np.full(len(f), kickable)
                if f"{other}{unum}_type" in f.columns:
                    types = f[f"{other}{unum}_type"].to_numpy().astype(int)
                    known = (types >= 0) & (types < len(lut))
                    reach = np.where(known, lut[np.clip(types, 0, len(lut) - 1)], kickable)
                near = np.hypot(f[f"{other}{unum}_x"].to_numpy() - bx, f[f"{other}{unum}_y"].to_numpy() - by)
                held |= on & (near <= reach)
        ok = np.isfinite(gx)
        parts.append(pd.DataFrame({"ball_dist": np.hypot(bx - goal_x, by)[ok], "depth": np.abs(gx - goal_x)[ok],
                                   "goalie_abs_y": np.abs(gy)[ok], "ball_abs_y": np.abs(by)[ok],
                                   "goalie_speed": speed[ok], "opponent_on_ball": held[ok]}))
    return pd.concat(parts, ignore_index=True)


def _goalie_medians(samples: pd.DataFrame, edges: Sequence[float]) -> pd.DataFrame:
    dist = samples["ball_dist"].to_numpy(dtype=float)
    idx = np.digitize(dist, np.asarray(edges[1:-1]), right=False)
    out = []
    for k, label in enumerate(_bin_labels(edges)):
        part = samples[(idx == k) & (dist < edges[-1])]
        held = part[part["opponent_on_ball"].astype(bool)]
        speed = held["goalie_speed"].to_numpy(dtype=float)
        speed = speed[np.isfinite(speed)]
        out.append({"ball_dist": label, "frames": len(part), "depth": part["depth"].median(),
                    "goalie_abs_y": part["goalie_abs_y"].median(), "ball_abs_y": part["ball_abs_y"].median(),
                    "held_frames": len(held),
                    "moving_when_held": float(np.mean(speed > GOALIE_MOVING_SPEED)) if speed.size else math.nan})
    return pd.DataFrame(out)


def _restarts(playmodes: pd.DataFrame) -> dict[str, int]:
    modes = playmodes["play_mode"].astype(str)
    return {name: int(modes.map(lambda m, p=prefixes: m.startswith(p)).sum()) for name, prefixes in RESTARTS}


def log_statistics(paths: Iterable[str | PathLike[str]], shots: pd.DataFrame | None = None, *,
                   goalie_edges: Sequence[float] = GOALIE_BALL_BINS) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Reads each log once and gives ``(matches, goalie)``.

    ``matches``: one row per log: goals, shots (rows of ``shots`` with that ``source``), catches,
    tackles and kicks (the log summary of ``goalmine log info``), and the restarts of
    :data:`RESTARTS` (changes of play mode). ``goalie``: medians over the play_on frames of every log
    of the goalie's depth off its goal line and its |y|, and of the ball's |y|, by the ball's
    distance to the goal that goalie defends (both goalies); ``held_frames``, the frames of the bin in
    which an opponent of that goalie has the ball within his kickable distance (his player type's,
    from the log's own parameters), and ``moving_when_held``, the share of them in which the goalie's
    logged speed exceeds :data:`GOALIE_MOVING_SPEED` (NaN for a log without velocities)."""
    half_length = dict(_core.pitch_geometry())["half_length"]
    goalie_bit = dict(_core.player_state_bits())["goalie"]
    per_source = shots.groupby("source").size() if shots is not None and len(shots) else pd.Series(dtype=int)
    rows, samples = [], []
    for path in paths:
        summary = logs.info(path, lenient=True)
        log = logs.read(path, lenient=True)
        samples.append(_goalie_samples(log.frames, half_length, goalie_bit, _kickable_distance(log.params),
                                       _kickable_by_type(log.params, log.player_types)))
        rows.append({"log": str(path), "teams": " vs ".join(t or "?" for t in summary["teams"]),
                     "goals": sum(summary["score"] or (0, 0)),
                     "shots": int(per_source.get(summary["file"], per_source.get(str(path), 0))),
                     "catches": summary["catches"], "tackles": summary["tackles"], "kicks": summary["kicks"],
                     **_restarts(log.playmodes)})
    all_samples = (pd.concat(samples, ignore_index=True) if samples else
                   pd.DataFrame(columns=["ball_dist", "depth", "goalie_abs_y", "ball_abs_y", "goalie_speed",
                                         "opponent_on_ball"]))
    return pd.DataFrame(rows), _goalie_medians(all_samples, goalie_edges)


def goal_probability(model: dict[str, Any], shots: pd.DataFrame) -> np.ndarray[Any, Any]:
    """A model file's P(goal) of each shot: its score, or for a passes-goalie model (Kok's LDA) Kok's
    product with P(inside posts), as ``goalmine evaluate`` scores it."""
    from goalmine.models import check_features, feature_matrix, score_model
    from goalmine.models._evaluate import PASSES_GOALIE_LABEL, kok_goal_probability

    check_features(model, [*shots.columns, "angle_ball_goalie_target", "dist_ball_goalie"])
    score = score_model(model, feature_matrix(shots, model["features"]).to_numpy())
    if model.get("training", {}).get("label") == PASSES_GOALIE_LABEL:
        score, _ = kok_goal_probability(score, shots["p_inside_posts"].to_numpy())
    result: np.ndarray[Any, Any] = np.asarray(score, dtype=np.float64)
    return result


def model_calibration(model: dict[str, Any], shots: pd.DataFrame, *, n_bins: int = 10, draws: int = 2000,
                      seed: int = 0) -> dict[str, Any]:
    """How well a model's probabilities match the goals of ``shots`` (open play).

    ``ece_chance_95`` is the 95th percentile of the ECE of a perfectly calibrated model on these
    shots: outcomes drawn ``draws`` times from the model's own probabilities. On a few dozen shots
    ECE is mostly noise; only an ECE above that level says the model is miscalibrated."""
    rows = open_play(shots)
    y = rows["goal"].to_numpy(dtype=np.int8)
    p = goal_probability(model, rows)
    rng = np.random.default_rng(seed)
    chance = [metrics.ece((rng.random(p.size) < p).astype(np.int8), p, n_bins=n_bins) for _ in range(draws)]
    rel = metrics.reliability_curve(y, p, n_bins=n_bins)
    both = 0 < y.sum() < y.size
    return {"model": model.get("name"), "shots": int(y.size), "observed_rate": float(y.mean()),
            "mean_predicted": float(p.mean()), "ece": metrics.ece(y, p, n_bins=n_bins),
            "ece_chance_95": float(np.percentile(chance, 95)),
            "auc": metrics.roc_auc(y, p) if both else math.nan,
            "reliability": {"edges": rel.edges.tolist(), "count": rel.count.tolist(),
                            "mean_prob": rel.mean_prob.tolist(), "goal_rate": rel.goal_rate.tolist()}}


@dataclass
class Side:
    """One side of the comparison: its shots and, when it has logs, its matches and goalie positions."""

    name: str
    shots: pd.DataFrame
    logs: list[str] = field(default_factory=list)
    matches: pd.DataFrame | None = None
    goalie: pd.DataFrame | None = None

    @property
    def open_play_shots(self) -> pd.DataFrame:
        return open_play(self.shots)


@dataclass
class Comparison:
    """What :func:`compare` measured; ``to_json_dict`` is the ``--json`` output."""

    real: Side
    engine: Side
    reach_coarse: pd.DataFrame
    reach_fine: pd.DataFrame
    distance: pd.DataFrame
    #: P(goal) and the share of shots by the angle off the goal axis (:data:`ANGLE_BINS`).
    angle: pd.DataFrame
    auc: pd.DataFrame
    calibration: dict[str, Any] | None
    checks: list[dict[str, Any]]
    files: list[Path] = field(default_factory=list)
    #: Replay pages written beside the report (``goalmine view``): ``side``, ``log``, ``page`` (relative), ``shots``.
    replays: list[dict[str, Any]] = field(default_factory=list)

    def to_json_dict(self) -> dict[str, Any]:
        def records(df: pd.DataFrame | None) -> list[dict[str, Any]] | None:
            return None if df is None else json.loads(df.to_json(orient="records"))

        def side(s: Side) -> dict[str, Any]:
            op = s.open_play_shots
            dist = op["dist_ball_goal_centre"].to_numpy(dtype=float)
            return {"logs": len(s.logs), "shots": len(s.shots), "open_play_shots": len(op),
                    "goal_rate": float(op["goal"].mean()) if len(op) else None,
                    "share_within_15m": float(np.mean(dist <= 15.0)) if len(op) else None,
                    "median_distance": float(np.median(dist)) if len(op) else None,
                    "matches": records(s.matches),
                    "per_match_means": (None if s.matches is None or s.matches.empty else
                                        s.matches.drop(columns=["log", "teams"]).mean().to_dict()),
                    "goalie_positions": records(s.goalie),
                    "goalie_moving_when_held_within_25m": _moving_when_held(s.goalie, 25.0)}

        return {"real": side(self.real), "engine": side(self.engine), "reach_coarse": records(self.reach_coarse),
                "reach_fine": records(self.reach_fine), "distance": records(self.distance),
                "angle": records(self.angle),
                "auc": records(self.auc), "calibration": self.calibration, "checks": self.checks,
                "files": [str(p) for p in self.files], "replays": self.replays}


def _rates_side_by_side(real: pd.DataFrame, engine: pd.DataFrame, column: str,
                        edges: Sequence[float]) -> pd.DataFrame:
    r, e = goal_rates(real, column, edges), goal_rates(engine, column, edges)
    return pd.DataFrame({"bin": r["bin"], "real_shots": r["shots"], "real_goals": r["goals"], "real_rate": r["rate"],
                         "real_low": r["low"], "real_high": r["high"], "engine_shots": e["shots"],
                         "engine_goals": e["goals"], "engine_rate": e["rate"], "engine_low": e["low"],
                         "engine_high": e["high"]})


def _moving_when_held(goalie: pd.DataFrame | None, within: float) -> float | None:
    """The share of the frames with an opponent on the ball within ``within`` m of the goal (whole bins
    of :data:`GOALIE_BALL_BINS`) in which the goalie is on the move; None without such frames."""
    if goalie is None:
        return None
    rows = goalie.iloc[:sum(1 for hi in GOALIE_BALL_BINS[1:] if hi <= within)]
    held = rows["held_frames"].to_numpy(dtype=float)
    if held.sum() == 0:
        return None
    return float(np.nansum(held * rows["moving_when_held"].to_numpy(dtype=float)) / held.sum())


def _angle_rates(real: pd.DataFrame, engine: pd.DataFrame) -> pd.DataFrame:
    """P(goal) by :data:`ANGLE_BINS` side by side, with each side's share of its open-play shots."""
    def with_angle(shots: pd.DataFrame) -> pd.DataFrame:
        return shots.assign(angle_off_goal_axis=angle_off_goal_axis(shots) if len(shots) else np.zeros(0))

    out = _rates_side_by_side(with_angle(real), with_angle(engine), "angle_off_goal_axis", ANGLE_BINS)
    for who in ("real", "engine"):
        total = out[f"{who}_shots"].sum()
        out.insert(out.columns.get_loc(f"{who}_shots"), f"{who}_share",
                   out[f"{who}_shots"] / total if total else math.nan)
    return out


def _checks(coarse: pd.DataFrame) -> list[dict[str, Any]]:
    out = []
    for row in coarse.itertuples():
        if row.real_shots >= MIN_REAL_SHOTS and row.engine_shots > 0:
            inside = bool(row.real_low <= row.engine_rate <= row.real_high)
            out.append({"check": f"reach margin {row.bin}",
                        "real": f"{row.real_rate:.2f} [{row.real_low:.2f}-{row.real_high:.2f}] ({row.real_shots})",
                        "engine": f"{row.engine_rate:.2f} ({row.engine_shots})", "passed": inside})
    return out


def _side(name: str, paths: list[str], shots: pd.DataFrame | None, workers: int,
          progress: Callable[[str], None] | None) -> Side:
    if paths:
        if progress:
            progress(f"{name}: mining {len(paths)} logs")
        ex = data.extract(paths, workers=workers, lenient=True)
        mined = ex.shots if shots is None else shots
        if progress:
            progress(f"{name}: matches and goalie positions")
        matches, goalie = log_statistics(paths, ex.shots)
        return Side(name, mined, paths, matches, goalie)
    assert shots is not None
    return Side(name, shots)


def compare(real: Iterable[str | PathLike[str]], *, engine_logs: Iterable[str | PathLike[str]] = (),
            engine_shots: str | PathLike[str] | pd.DataFrame | None = None,
            model: str | PathLike[str] | None = None, out_dir: str | PathLike[str] | None = None,
            n_boot: int = 200, workers: int = 0, seed: int = 0, replays: bool = True,
            progress: Callable[[str], None] | None = None) -> Comparison:
    """Compares real logs with engine logs (or an engine shots table); writes ``out_dir`` if given:
    ``index.html``, ``compare.json``, PNG plots and (``replays``) a replay page of each side's log with
    the most shots under ``replays/``."""
    real_paths = data.expand_log_paths(real)
    engine_paths = data.expand_log_paths(engine_logs)
    if not real_paths:
        raise ParamError("no real game logs (.rcg, .rcg.gz) among the paths given", kind="no_logs",
                         loc=tuple(str(p) for p in real))
    if not engine_paths and engine_shots is None:
        raise ParamError("nothing to compare with: give engine logs (or --engine-teams) or an engine shots table",
                         kind="no_engine_side")
    eshots = (engine_shots if isinstance(engine_shots, pd.DataFrame) else
              None if engine_shots is None else data.read_shots(engine_shots))
    real_side = _side("real", real_paths, None, workers, progress)
    engine_side = _side("engine", engine_paths, eshots, workers, progress)
    if progress:
        progress("statistics")
    coarse = _rates_side_by_side(real_side.shots, engine_side.shots, "goalie_reach_margin", COARSE_REACH_BINS)
    fine = _rates_side_by_side(real_side.shots, engine_side.shots, "goalie_reach_margin", FINE_REACH_BINS)
    dist = _rates_side_by_side(real_side.shots, engine_side.shots, "dist_ball_goal_centre", DISTANCE_BINS)
    angle = _angle_rates(real_side.shots, engine_side.shots)
    ua = univariate(real_side.shots, n_boot=n_boot, seed=seed, min_class_rows=0)
    ub = univariate(engine_side.shots, n_boot=n_boot, seed=seed, min_class_rows=0)
    auc = pd.DataFrame({"variable": ua["variable"], "real_auc": ua["auc"], "real_low": ua["auc_lo"],
                        "real_high": ua["auc_hi"], "engine_auc": ub["auc"], "engine_low": ub["auc_lo"],
                        "engine_high": ub["auc_hi"]})
    calibration = None
    if model is not None:
        from goalmine.models import load_model

        calibration = model_calibration(load_model(Path(model)), real_side.shots, seed=seed)
    result = Comparison(real_side, engine_side, coarse, fine, dist, angle, auc, calibration, _checks(coarse))
    if out_dir is not None:
        from goalmine._compare_report import write_report

        if replays:
            if progress:
                progress("replays")
            result.replays = _write_replays(result, Path(out_dir), model)
        result.files = write_report(result, Path(out_dir))
    return result


def _write_replays(c: Comparison, out: Path, model: str | PathLike[str] | None) -> list[dict[str, Any]]:
    """A replay page (``goalmine view``) of each side's log with the most shots, to watch side by side."""
    from goalmine import view

    pages = []
    (out / "replays").mkdir(parents=True, exist_ok=True)
    for side in (c.real, c.engine):
        if side.matches is None or side.matches.empty:
            continue
        row = side.matches.loc[side.matches["shots"].idxmax()]
        page = out / "replays" / f"{side.name}.html"
        replay = view.write_replay(row["log"], page, model=model, lenient=True)
        pages.append({"side": side.name, "log": str(row["log"]), "teams": str(row["teams"]),
                      "page": f"replays/{page.name}", "shots": replay.shots})
    return pages
