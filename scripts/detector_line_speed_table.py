"""Precision and recall of the shot detector against the teams' shot intents for candidate
values of ``min_goal_line_speed`` (BENCHMARKS.md, "Shot detector vs intents").

Plays ``mid`` vs ``strong`` tournaments in chunks with their logs written to a temporary
directory, extracts the shots of the logs with the goal-line speed test off (the paper's rule
as written) and filters them here by the ball's speed at the goal line, ``kick_speed - (1 -
ball_decay) * dist_ball_target`` (what the detector tests): a kick the test drops starts no
candidate, so filtering the detected shots is what the detector does with the threshold set.
Precision: detected shots that are an intent (same match, shooter, kick cycle); recall: over
the intents whose ball reached a goal, a catch or the goal line untouched.

    python scripts/detector_line_speed_table.py --rounds 600 --chunk 100
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from goalmine import _core, data, play

THRESHOLDS = (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0)
KICK_SPEEDS = (2.0, 2.2, 2.4)


def _chunk(rounds: int, seed: int, workers: int) -> tuple[pd.DataFrame, pd.DataFrame, int, int]:
    """(shots by the paper's rule with ``intent`` / ``outcome_intent`` columns, intents with their fates,
    outcome intents, shots of the live detector with its default options) of one chunk."""
    with tempfile.TemporaryDirectory() as tmp:
        live = play.play_tournament_shots(["mid", "strong"], rounds=rounds, seed=seed, workers=workers,
                                          log_dir=tmp)
        ex = data.extract([tmp], workers=workers, min_goal_line_speed=0.0)
    quality = play.detection_quality(live.live, live.shots, live.blocked)
    intents = quality.pairs
    shots = ex.shots.assign(source=ex.shots["source"].map(lambda p: f"match:{int(Path(p).name[:4])}"),
                            unum=ex.shots["shooter_unum"].astype(int), cycle=ex.shots["cycle"].astype(int))
    key = ["source", "side", "unum", "cycle"]
    shots = shots.drop_duplicates(key)
    ikeys = set(map(tuple, intents[key].itertuples(index=False)))
    shots["intent"] = [tuple(r) in ikeys for r in shots[key].itertuples(index=False)]
    outcome = intents.loc[intents["shot"].astype(bool), key]
    okeys = set(map(tuple, outcome.itertuples(index=False)))
    shots["outcome_intent"] = [tuple(r) in okeys for r in shots[key].itertuples(index=False)]
    return shots, intents, len(okeys), len(live.shots.drop_duplicates(["source", "side", "shooter_unum", "cycle"]))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=600)
    ap.add_argument("--chunk", type=int, default=100, help="rounds per chunk (logs of a chunk are on disk at once)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    parts, n_outcome, n_intents, n_live = [], 0, 0, 0
    for k, start in enumerate(range(0, args.rounds, args.chunk)):
        shots, intents, n, live = _chunk(min(args.chunk, args.rounds - start), args.seed + k, args.workers)
        n_live += live
        parts.append(shots.assign(source=shots["source"] + f"/{k}"))
        n_outcome += n
        n_intents += len(intents)
    det = pd.concat(parts, ignore_index=True)
    det["kind"] = det["outcome"].map(lambda o: "out" if str(o).startswith("out") else str(o))
    ball_decay = float(_core.server_params("v19")["ball_decay"])  # the tournaments' profile
    line_speed = det["kick_speed"] - (1.0 - ball_decay) * det["dist_ball_target"]
    print(f"{args.rounds} rounds mid vs strong, {2 * args.rounds} matches: {n_intents} intents, {n_outcome} reached "
          f"an outcome untouched; {len(det)} shots by the paper's rule, {n_live} by the live detector with its default "
          f"min_goal_line_speed = {data.DEFAULT_MIN_GOAL_LINE_SPEED}")
    print("| criterion | shots | precision | recall | precision: goals | caught | out |")
    print("| --- | --- | --- | --- | --- | --- | --- |")

    def row(name: str, keep: np.ndarray) -> None:
        k = det[keep]
        by = {o: k.loc[k["kind"] == o, "intent"].mean() for o in ("goal", "caught", "out")}
        print(f"| {name} | {len(k)} | {k['intent'].mean():.3f} | {k['outcome_intent'].sum() / n_outcome:.3f} | "
              f"{by['goal']:.3f} | {by['caught']:.3f} | {by['out']:.3f} |")

    for t in THRESHOLDS:
        # An unobserved kick (NaN: caught or reset in its own step) passes, as in the detector.
        row("none (the paper's rule)" if t == 0 else f"speed at the goal line >= {t}",
            (t <= 0) | ~(line_speed < t).to_numpy())
    for s in KICK_SPEEDS:
        row(f"kick speed >= {s}", ~(det["kick_speed"] < s).to_numpy())
    for d in (30.0, 35.0):
        row(f"distance to the target <= {d:g} m", ~(det["dist_ball_target"] > d).to_numpy())


if __name__ == "__main__":
    main()
