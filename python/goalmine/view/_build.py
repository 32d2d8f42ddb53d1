"""The replay page's data: a game log's frames packed as quantised typed
arrays (base64), its shots with what the paper's policy saw at each kick
(computed in Rust), and the pitch geometry of goalmine-core; inlined with the
page's script and style into one HTML file."""

from __future__ import annotations

import base64
import html
import json
import math
import re
from dataclasses import dataclass, field
from importlib import resources
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core
from goalmine import data as data_mod
from goalmine import logs
from goalmine.errors import LogError

__all__ = ["POSITION_SCALE", "BODY_SCALE", "Replay", "build_replay", "render_html", "write_replay"]

#: Positions are stored in units of 1/POSITION_SCALE m (int16: +-327 m).
POSITION_SCALE = 100
#: Body directions in units of 1/BODY_SCALE degree (int16).
BODY_SCALE = 10
#: Page data format (the script refuses another).
DATA_VERSION = 1

#: A shot's outcome -> the timeline's class (goal, caught, out, other).
OUTCOME_CLASS = {"goal": "goal", "caught": "caught", "out_left": "out", "out_right": "out",
                 "own_goal": "other", "penalty_miss": "other"}


@dataclass
class Replay:
    """What :func:`build_replay` made: the page's data and a summary."""

    data: dict[str, Any]
    frames: int
    shots: int
    warnings: list[str] = field(default_factory=list)


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def _quantise(values: Any, scale: float, dtype: type[np.integer[Any]]) -> np.ndarray:
    """Rounds ``values * scale`` into ``dtype`` (NaN -> the dtype's minimum, out of range clipped)."""
    info = np.iinfo(dtype)
    v = np.asarray(values, dtype=np.float64) * scale
    out = np.where(np.isnan(v), info.min, np.clip(np.rint(np.nan_to_num(v)), info.min + 1, info.max))
    return out.astype(f"<{np.dtype(dtype).str[1:]}")


def _player_prefixes() -> list[str]:
    return [f"{side}{unum}" for side in "lr" for unum in range(1, 12)]


def _pack_frames(frames: pd.DataFrame) -> dict[str, Any]:
    """Frame-major columns; per-player fields are n x 22 (l1..l11, r1..r11)."""
    prefixes = _player_prefixes()

    def players(fieldname: str) -> np.ndarray:
        return np.stack([frames[f"{p}_{fieldname}"].to_numpy() for p in prefixes], axis=1)

    cols = {
        "time": ("i32", _b64(frames["time"].to_numpy().astype("<i4"))),
        "stoppage": ("i16", _b64(frames["stoppage"].to_numpy().astype("<i2"))),
        "mode": ("u8", _b64(frames["play_mode_id"].to_numpy().astype("u1"))),
        "score_l": ("i16", _b64(frames["score_l"].to_numpy().astype("<i2"))),
        "score_r": ("i16", _b64(frames["score_r"].to_numpy().astype("<i2"))),
        "ball_x": ("i16", _b64(_quantise(frames["ball_x"], POSITION_SCALE, np.int16))),
        "ball_y": ("i16", _b64(_quantise(frames["ball_y"], POSITION_SCALE, np.int16))),
        "px": ("i16", _b64(_quantise(players("x"), POSITION_SCALE, np.int16))),
        "py": ("i16", _b64(_quantise(players("y"), POSITION_SCALE, np.int16))),
        "body": ("i16", _b64(_quantise(players("body"), BODY_SCALE, np.int16))),
        "stamina": ("i16", _b64(_quantise(players("stamina"), 1, np.int16))),
        "type": ("i8", _b64(players("type").astype("i1"))),
        "state": ("i32", _b64(players("state").astype("<i4"))),
    }
    return {name: {"dtype": dtype, "b64": b64} for name, (dtype, b64) in cols.items()}


def _match_id(path: str | PathLike[str]) -> str:
    name = Path(path).name
    name = name[:-3] if name.endswith(".gz") else name
    return name[:-4] if name.endswith(".rcg") else name


def _shots_of(log_path: str, shots: str | PathLike[str] | None, lenient: bool) -> tuple[pd.DataFrame, list[str]]:
    """The match's shots: the rows of ``shots`` with this log's match id, or mined now."""
    if shots is None:
        ex = data_mod.extract([log_path], workers=1, lenient=lenient)
        if ex.errors:
            raise LogError(str(ex.errors[0]["error"]), kind="shot_mining")
        return ex.shots, []
    table = data_mod.read_shots(shots)
    mid = _match_id(log_path)
    rows = table[table["match_id"] == mid].reset_index(drop=True)
    warnings = []
    if len(table) and not len(rows):
        known = ", ".join(sorted(set(table["match_id"].astype(str)))[:5])
        warnings.append(f"{shots} holds no shot of match {mid} (it holds {known}...)")
    return rows, warnings


def _finite(v: Any) -> float | None:
    f = float(v)
    return f if math.isfinite(f) else None


def _round(v: Any, digits: int = 4) -> float | None:
    f = _finite(v)
    return None if f is None else round(f, digits)


def _shot_records(log_path: str, shots: pd.DataFrame, frames: pd.DataFrame, model: str | None,
                  lenient: bool) -> list[dict[str, Any]]:
    names = data_mod.feature_names()
    keys = [(int(r.cycle), int(r.stoppage), str(r.side), int(r.shooter_unum)) for r in shots.itertuples()]
    # The policy aims at the opponents' goal: a shoot-out kick (both sides at one goal) gets no view.
    open_goal = [not bool(r.penalty_shootout) for r in shots.itertuples()]
    asked = _core.shot_views(log_path, [k for k, o in zip(keys, open_goal) if o], model=model, lenient=lenient)
    answers = iter(asked)
    views = [next(answers) if o else None for o in open_goal]
    scores: list[float] = []
    if model is not None and len(shots):
        rows = shots[names].to_numpy(dtype=np.float64).tolist()
        scores = _core.score_features(model, rows)
    index = {(int(t), int(s)): i for i, (t, s) in enumerate(zip(frames["time"], frames["stoppage"]))}
    records = []
    for k, (row, key, view) in enumerate(zip(shots.itertuples(), keys, views)):
        outcome = str(row.outcome)
        outcome_frame = next((i for s in range(0, 50) if (i := index.get((int(row.outcome_cycle), s))) is not None),
                             None)
        rec: dict[str, Any] = {
            "index": k, "cycle": key[0], "stoppage": key[1], "side": key[2], "unum": key[3],
            "frame": index.get((key[0], key[1])), "outcome": outcome, "class": OUTCOME_CLASS.get(outcome, "other"),
            "outcome_cycle": int(row.outcome_cycle), "outcome_frame": outcome_frame,
            "set_play": bool(row.set_play), "penalty_shootout": bool(row.penalty_shootout),
            "features": [_round(getattr(row, n)) for n in names],
            "score": _round(scores[k]) if scores else None,
            "view": None,
        }
        if view is not None:
            rec["view"] = {
                "targets": [{"x": t["x"], "y": _round(t["y"]), "vx": _round(t["vx"]), "vy": _round(t["vy"]),
                             "p": _round(t["p_inside_posts"]), "score": _round(t["score"]), "kept": t["kept"],
                             "features": [_round(v, 3) for v in t["features"]]} for t in view["targets"]],
                "chosen": view["chosen"], "in_range": view["in_range"], "p_min": view["p_min"],
                "score_min": view["score_min"], "max_distance": view["max_distance"],
                "goalie": None if view["goalie"] is None else dict(zip(("x", "y", "reach"), view["goalie"])),
            }
        records.append(rec)
    return records


def build_replay(path: str | PathLike[str], *, shots: str | PathLike[str] | None = None,
                 model: str | PathLike[str] | None = None, lenient: bool = False) -> Replay:
    """The page's data for the game log at ``path`` (any rcg version, gz or not).

    ``shots``: a shot table (Parquet, :func:`goalmine.data.write_shots`) whose rows
    with this log's match id are shown; without it the log's shots are mined now.
    ``model``: a model file; the targets and shots are scored by the Rust scorer
    and the paper's policy decides. A malformed log raises
    :class:`goalmine.errors.LogError`; a truncated one too, unless ``lenient``
    (then its frames are shown and the truncation is in ``warnings``).
    """
    log_path = str(path)
    log = logs.read(log_path, lenient=lenient)
    warnings = [str(w["message"]) for w in log.warnings]
    truncated = [w for w in log.warnings if w["kind"] == "truncated"]
    if truncated and not lenient:
        w = truncated[0]
        raise LogError(f"{w['message']} (--lenient shows the frames it holds)", kind="truncated",
                       loc=(log_path, int(w["line"] or 0), int(w["offset"] or 0)))
    if not len(log.frames):
        raise LogError(f"{log_path}: the log holds no frames", kind="empty", loc=(log_path,))
    model_path: str | None = None
    model_info: dict[str, Any] | None = None
    if model is not None:
        from goalmine.models import load_model  # the models' modules are heavy: only when needed
        doc = load_model(Path(model))
        model_path = str(model)
        model_info = {"name": doc.get("name"), "kind": doc.get("kind"), "path": Path(model).name}
    shot_table, shot_warnings = _shots_of(log_path, shots, lenient)
    warnings += shot_warnings
    frames = log.frames
    records = _shot_records(log_path, shot_table, frames, model_path, lenient)
    table = _core.feature_table()
    page = {
        "version": DATA_VERSION,
        "source": Path(log_path).name,
        "format": log.format,
        "teams": [log.teams[0] or "left", log.teams[1] or "right"],
        "n": len(frames),
        "scale": {"position": POSITION_SCALE, "body": BODY_SCALE},
        "pitch": dict(_core.pitch_geometry()),
        "params": {k: log.params[k] for k in ("goal_width", "ball_size", "player_size", "simulator_step",
                                                "half_time", "stamina_max") if k in log.params},
        "state_bits": dict(_core.player_state_bits()),
        "play_modes": list(logs.PLAY_MODES),
        "frames": _pack_frames(frames),
        "features": [{"name": n, "unit": u, "doc": d} for n, u, d, _ in table],
        "shots": records,
        "model": model_info,
        "warnings": warnings,
    }
    return Replay(data=page, frames=len(frames), shots=len(records), warnings=warnings)


_PLACEHOLDER = re.compile(r"\{\{title\}\}|/\*\{\{css\}\}\*/|\{\{data\}\}|/\*\{\{js\}\}\*/")


def _asset(name: str) -> str:
    return resources.files("goalmine.view").joinpath("assets", name).read_text(encoding="utf-8")


def render_html(replay: Replay) -> str:
    """One self-contained page: the data, the script and the style inlined."""
    # No "<" inside the script element: a team name cannot close it or open a comment.
    payload = json.dumps(replay.data, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")
    title = f"{replay.data['teams'][0]} vs {replay.data['teams'][1]} - goalmine replay"
    parts = {"{{title}}": html.escape(title), "/*{{css}}*/": _asset("replay.css"), "{{data}}": payload,
             "/*{{js}}*/": _asset("replay.js")}
    # One pass, so that nothing inserted is taken for a placeholder.
    return _PLACEHOLDER.sub(lambda m: parts[m.group(0)], _asset("replay.html"))


def write_replay(path: str | PathLike[str], out: str | PathLike[str], *, shots: str | PathLike[str] | None = None,
                 model: str | PathLike[str] | None = None, lenient: bool = False) -> Replay:
    """Builds the replay of ``path`` and writes it to ``out`` (nothing is written on an error)."""
    replay = build_replay(path, shots=shots, model=model, lenient=lenient)
    page = render_html(replay)
    Path(out).write_text(page, encoding="utf-8")
    return replay
