"""Builds the replay page of a game log and measures it in headless Chromium;
prints one JSON line: frames, shots, file size, build time, page start time,
and the canvas render time per frame (mean and 99th percentile).

    python scripts/bench_view.py LOG.rcg[.gz] [--model MODEL.json] [--frames 2000]

Needs the Debian package chromium. Refuses a debug build of the Rust extension.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import goalmine
from goalmine.view import write_replay

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _browser import Browser, chromium_path  # noqa: E402

# Renders `n` consecutive frames the way playback does (one setFrame per
# animation step) and returns each render's duration in ms.
RENDER_LOOP = """(() => {
  const v = window.goalmineView, n = Math.min(%d, v.state().frames), out = [];
  for (let i = 0; i < n; i++) { const t = performance.now(); v.setFrame(i); out.push(performance.now() - t); }
  return out;
})()"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log")
    parser.add_argument("--model")
    parser.add_argument("--frames", type=int, default=2000)
    args = parser.parse_args()
    if goalmine.build_profile() != "release":
        raise SystemExit("goalmine._core is a debug build: benchmark a release build (pip install .)")
    exe = chromium_path()
    if exe is None:
        raise SystemExit("chromium not found (apt-get install chromium)")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "replay.html"
        t0 = time.perf_counter()
        replay = write_replay(args.log, out, model=args.model)
        build_s = time.perf_counter() - t0
        browser = Browser(exe)
        try:
            t0 = time.perf_counter()
            browser.open(out.as_uri())
            start_s = time.perf_counter() - t0
            browser.evaluate("window.goalmineView.selectShot(0)")
            times = sorted(browser.evaluate(RENDER_LOOP % args.frames))
        finally:
            browser.close()
        print(json.dumps({
            "log": Path(args.log).name, "frames": replay.frames, "shots": replay.shots,
            "bytes": out.stat().st_size, "build_s": round(build_s, 2), "page_start_s": round(start_s, 2),
            "render_ms_mean": round(sum(times) / len(times), 3),
            "render_ms_p99": round(times[int(0.99 * (len(times) - 1))], 3), "rendered": len(times),
        }))


if __name__ == "__main__":
    main()
