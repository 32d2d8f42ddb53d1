"""Times the kick-noise report through the bindings; prints one JSON line per case.

    python scripts/bench_kick_noise.py [--trials 2000] [--repeat 7]

Refuses a debug build of the Rust extension.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time

import goalmine
from goalmine.physics import kick_noise


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    if goalmine.build_profile() != "release":
        raise SystemExit("goalmine._core is a debug build: benchmark a release build (pip install .)")
    for profile in goalmine.profile_names():
        for source in ("kick", "trainer"):
            kick_noise(profile, 100, source=source)  # warm up
            times = []
            for i in range(args.repeat):
                t0 = time.perf_counter()
                kick_noise(profile, args.trials, seed=i + 1, source=source)
                times.append(time.perf_counter() - t0)
            print(json.dumps({
                "bench": "kick_noise", "profile": profile, "source": source, "trials": args.trials,
                "min_ms": round(min(times) * 1e3, 2), "median_ms": round(statistics.median(times) * 1e3, 2),
                "python": platform.python_version(), "machine": platform.processor() or platform.machine(),
            }))


if __name__ == "__main__":
    main()
