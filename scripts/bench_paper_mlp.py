"""PaperMLP training time on a synthetic shot table (JSON on stdout).

    python scripts/bench_paper_mlp.py [--rows 10000] [--seed 0]

Times (a) a default fit (stops on 5 validation failures) and (b) 100 epochs without early
stopping, to give the time per epoch and so the bound for the paper's 10000 epochs.
"""

from __future__ import annotations

import argparse
import json
import time

from goalmine.models import PaperMLP, match_keys
from goalmine.testing import synthetic_shots
from goalmine.testing.synthetic import FEATURES

if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=10000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    df = synthetic_shots(args.rows, seed=args.seed, n_matches=max(2, args.rows // 100))
    x, y, groups = df[FEATURES], df["goal"].to_numpy(), match_keys(df)
    t0 = time.perf_counter()
    m = PaperMLP(random_state=args.seed).fit(x, y, groups=groups)
    default_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    m100 = PaperMLP(max_epochs=100, max_fail=10**6, random_state=args.seed).fit(x, y, groups=groups)
    epoch_s = (time.perf_counter() - t0) / 100
    print(json.dumps({"rows": args.rows, "features": len(FEATURES), "default_fit_s": round(default_s, 3),
                      "epochs": m.n_epochs_, "best_epoch": m.best_epoch_,
                      "balanced_training_rows": m.n_training_rows_,
                      "seconds_per_epoch": round(epoch_s, 5), "bound_10000_epochs_s": round(epoch_s * 1e4, 1),
                      "epochs_run_100": m100.n_epochs_}))
