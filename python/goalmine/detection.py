"""The shot detector measured against the teams' shot intents: precision, recall and why.

The engine's teams record every kick they make to shoot (an intent); :func:`detection_quality`
matches the detector's shots to those intents and explains each miss and each shot without an
intent. The fate of each intent's ball comes from :func:`goalmine.play.intent_fates`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from goalmine.play import intent_fates

__all__ = ["DetectionQuality", "detection_quality"]


@dataclass(frozen=True)
class DetectionQuality:
    """The shot detector against the teams' shot intents (ground truth of intent)."""

    intents: int
    outcome_intents: int
    """Intents whose ball reached a goal, a catch or the goal line without another touch (the detector's judgement)."""
    detected: int
    matched: int
    """Detected shots that are an intent: same match, shooter and kick cycle."""
    precision: float
    recall: float
    """Over ``outcome_intents``."""
    recall_goal_directed: float
    """Over the outcome intents whose kicked ball's straight path crossed the goal line within the posts
    + 2 m (the paper's rule; the others went wide through kick noise and are no shots by it)."""
    raw_recall: float
    """Over every intent."""
    outcome_agreement: float
    """Matched shots whose detected outcome is the intent's fate (the detector judges both: 1 unless a
    matched kick is judged differently as a candidate and as an intent)."""
    target_error_mean: float
    """|detected target_y - intended target y| (m) over the matched shots."""
    target_error_p95: float
    path_error_max: float
    """max |detected target_y - the kicked ball's straight path| (m): the detector's own geometry."""
    precision_by_outcome: dict[str, float]
    """Precision among the detected goals, catches and shots out."""
    fates: dict[str, int]
    """Intents by fate (see :func:`intent_fates`)."""
    missed: dict[str, int]
    """Outcome intents not detected, by what the detector made of the kick."""
    unmatched: dict[str, int]
    """Detected shots with no intent, by kind."""
    pairs: pd.DataFrame
    """One row per intent: its fate, whether detected, the detected outcome and target."""

    def line(self) -> str:
        """One line for a summary."""
        return (f"shot detector vs {self.intents} intents: precision {self.precision:.3f} "
                f"({self.matched}/{self.detected}), recall {self.recall:.3f} over {self.outcome_intents} intents "
                f"that reached an outcome untouched ({self.recall_goal_directed:.3f} of those heading within the "
                f"posts + 2 m; raw {self.raw_recall:.3f}), target_y vs intended y: mean "
                f"{self.target_error_mean:.2f} m, p95 {self.target_error_p95:.2f} m (kick noise)")

    def to_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in (
            "intents", "outcome_intents", "detected", "matched", "precision", "recall", "recall_goal_directed",
            "raw_recall", "outcome_agreement", "target_error_mean", "target_error_p95", "path_error_max",
            "precision_by_outcome", "fates", "missed", "unmatched")}


def _ratio(a: int, b: int) -> float:
    return a / b if b else float("nan")


def detection_quality(live: Sequence[Mapping[str, Any]], shots: pd.DataFrame,
                      blocked: pd.DataFrame | None = None,
                      min_goal_line_speed: float | None = None) -> DetectionQuality:
    """Precision and recall of the detected ``shots`` against the intents of the ``live`` match
    records (:attr:`LiveTournament.live`), matched on (source, side, shooter, kick cycle): the
    detector's ``cycle`` is the kick command's cycle, as the intent's ``time`` is.

    Recall counts the intents whose ball reached an outcome untouched (:func:`intent_fates`, the detector's
    own judgement of each intent);
    a blocked intent is no shot in the paper's sense. ``blocked`` (the detector's other list)
    only explains the misses, as does ``min_goal_line_speed``, the detector's option (None: its
    default, :data:`goalmine.data.DEFAULT_MIN_GOAL_LINE_SPEED`).
    """
    if min_goal_line_speed is None:
        from goalmine.data import DEFAULT_MIN_GOAL_LINE_SPEED

        min_goal_line_speed = DEFAULT_MIN_GOAL_LINE_SPEED
    frames = []
    for m in live:
        f = intent_fates(m)
        f.insert(0, "source", str(m["source"]))
        frames.append(f)
    cols = ["source", "time", "side", "unum", "target_y", "path_y", "within_margin", "line_speed", "goal_directed",
            "speed", "fate", "shot", "touch", "kick_seq", "fate_seq"]
    intents = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=cols)
    key = ["source", "side", "unum", "cycle"]
    det = shots.assign(unum=shots["shooter_unum"].astype(int))[["source", "side", "unum", "cycle", "target_y",
                                                                 "outcome", "own_goal", "set_play"]]
    det = det.rename(columns={"target_y": "det_target_y", "outcome": "det_outcome"})
    det["cycle"] = det["cycle"].astype(int)
    det = det.drop_duplicates(key)
    pairs = intents.assign(cycle=intents["time"].astype(int)).merge(det, how="left", on=key)
    pairs["detected"] = pairs["det_outcome"].notna()
    if blocked is not None and len(blocked):
        blk = blocked.assign(unum=blocked["shooter_unum"].astype(int))[["source", "side", "unum", "cycle", "outcome",
                                                                        "touch"]]
        blk = blk.rename(columns={"outcome": "blocked_as", "touch": "blocked_touch"}).drop_duplicates(key)
        blk["cycle"] = blk["cycle"].astype(int)
        pairs = pairs.merge(blk, how="left", on=key)
    else:
        pairs["blocked_as"] = None
        pairs["blocked_touch"] = None
    is_outcome = pairs["shot"].astype(bool)
    matched = int(pairs["detected"].sum())
    recall_hits = int((pairs["detected"] & is_outcome).sum())

    agree = pairs.loc[pairs["detected"] & is_outcome]
    agreement = _ratio(int((agree["det_outcome"] == agree["fate"]).sum()), len(agree))
    found = pairs.loc[pairs["detected"]]
    err = (found["det_target_y"] - found["target_y"]).abs().dropna()
    path_err = (found["det_target_y"] - found["path_y"]).abs().dropna()
    directed = is_outcome & pairs["within_margin"].astype(bool)
    missed: dict[str, int] = {}
    for r in pairs.loc[is_outcome & ~pairs["detected"]].itertuples(index=False):
        if r.fate_seq == r.kick_seq:
            why = (f"{r.fate} in the kick's own step (the frame after the kick shows the ball at rest), "
                   + (f"in the blocked list as {r.blocked_as} ({r.blocked_touch})" if isinstance(r.blocked_as, str)
                      else "no record"))
        elif isinstance(r.blocked_as, str):
            why = f"in the blocked list: {r.blocked_as} ({r.blocked_touch})"
        elif np.isfinite(r.path_y) and not r.within_margin:
            why = "path wide of the posts + 2 m at the kick (not goal-directed by the paper's rule)"
        elif not np.isfinite(r.path_y):
            why = "ball moving away from the goal line after the kick"
        elif min_goal_line_speed > 0 and r.line_speed < min_goal_line_speed:
            why = f"ball slower than {min_goal_line_speed:g} m/cycle at the goal line (min_goal_line_speed)"
        else:
            why = "no record, path within the posts + 2 m"
        missed[why] = missed.get(why, 0) + 1
    # Detected shots that are no intent: what were they?
    ikeys = set(map(tuple, intents.assign(cycle=intents["time"].astype(int))[key].itertuples(index=False)))
    unmatched: dict[str, int] = {}
    hit = [(r.source, r.side, r.unum, r.cycle) in ikeys for r in det.itertuples(index=False)]
    kind_of = det["det_outcome"].map(lambda o: "out" if str(o).startswith("out") else str(o))
    by_outcome = {str(k): float(np.mean(np.asarray(hit)[(kind_of == k).to_numpy()]))
                  for k in sorted(kind_of.unique())}
    for r in det.itertuples(index=False):
        if (r.source, r.side, r.unum, r.cycle) in ikeys:
            continue
        near = any((r.source, r.side, r.unum, r.cycle + d) in ikeys for d in (-2, -1, 1, 2))
        follow_up = any((r.source, r.side, r.unum, r.cycle - d) in ikeys for d in range(3, 31))
        outcome = "out" if str(r.det_outcome).startswith("out") else str(r.det_outcome)
        kind = ("own goal" if r.own_goal else "intent within 2 cycles" if near else
                f"the shooter's own kick 3-30 cycles after an intent ({outcome})" if follow_up else
                f"set-play kick not made to shoot ({outcome})" if r.set_play else
                f"open-play kick not made to shoot ({outcome})")
        unmatched[kind] = unmatched.get(kind, 0) + 1
    return DetectionQuality(
        intents=len(pairs), outcome_intents=int(is_outcome.sum()), detected=len(det), matched=matched,
        precision=_ratio(matched, len(det)), recall=_ratio(recall_hits, int(is_outcome.sum())),
        recall_goal_directed=_ratio(int((pairs["detected"] & directed).sum()), int(directed.sum())),
        raw_recall=_ratio(matched, len(pairs)), outcome_agreement=agreement,
        path_error_max=float(path_err.max()) if len(path_err) else float("nan"), precision_by_outcome=by_outcome,
        target_error_mean=float(err.mean()) if len(err) else float("nan"),
        target_error_p95=float(err.quantile(0.95)) if len(err) else float("nan"),
        fates={str(k): int(v) for k, v in pairs["fate"].value_counts().items()},
        missed=missed, unmatched=unmatched, pairs=pairs)
