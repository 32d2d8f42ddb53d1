"""Times whole `goalmine` processes (start-up included) next to the floors they cannot go below.

    python scripts/bench_cli_startup.py [--runs 20] [--log 25MB.rcg [--reference PROGRAM]] [--json]

Each case is run ``--runs`` times after two warm-up runs; the table gives the fastest wall time
(the best estimate of an idle machine's figure: load only ever adds), the median wall time and the
median CPU time (user + system) of the child. The floors are the interpreter alone, the imports
typer needs to print rich help, the imports it needs to run a command, and `_core.log_info` itself.
``--reference "COMMAND"`` also times ``COMMAND LOG`` (e.g. librcsc's ``rcgresultprinter``, which
reads the whole log to print its result; ``env LD_LIBRARY_PATH=... rcgresultprinter``).

Run it with compiled bytecode, as an installed wheel has (`python -m compileall -q python/goalmine`
after any edit when PYTHONDONTWRITEBYTECODE is set), and refuse a debug build of the extension.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import goalmine


def _time(argv: list[str], runs: int) -> dict[str, float]:
    walls, cpus = [], []
    for i in range(runs + 2):
        before = os.times()
        t0 = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        wall = time.perf_counter() - t0
        after = os.times()
        if i >= 2:  # two warm-up runs fill the page cache
            walls.append(wall)
            cpus.append(after.children_user - before.children_user + after.children_system - before.children_system)
    return {"min_s": min(walls), "median_s": statistics.median(walls), "cpu_s": statistics.median(cpus)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--log", type=Path, help="A game log for `goalmine log info` (e.g. a 25 MB ULG6 .rcg).")
    parser.add_argument("--reference", help="A program to time on --log beside `goalmine log info` (rcgresultprinter).")
    parser.add_argument("--json", action="store_true", help="One JSON line per case instead of a table.")
    args = parser.parse_args()
    if goalmine.build_profile() != "release":
        raise SystemExit("goalmine._core is a debug build: benchmark a release build (pip install .)")
    script = shutil.which("goalmine")
    if script is None:
        raise SystemExit("no `goalmine` on PATH: activate the virtualenv it is installed in")
    py = sys.executable
    cases: list[tuple[str, list[str]]] = [
        ("floor: python -c pass", [py, "-c", "pass"]),
        ("floor: import goalmine._core", [py, "-c", "import goalmine._core"]),
        ("floor: imports of rich help (typer.rich_utils)", [py, "-c", "import typer.rich_utils, goalmine._core"]),
        # typer >= 0.26 coerces every parameter through a pydantic TypeAdapter (typer._adapters)
        ("floor: imports of a command (typer, its pydantic adapters)",
         [py, "-c", "import typer, typer._adapters, rich.console, goalmine._core"]),
        ("goalmine version", [script, "version"]),
        ("goalmine --help", [script, "--help"]),
        ("goalmine log --help", [script, "log", "--help"]),
    ]
    if args.log is not None:
        log = str(args.log)
        cases += [
            ("floor: _core.log_info alone (+ interpreter)",
             [py, "-c", f"import goalmine._core as c; c.log_info({log!r}, False)"]),
            ("goalmine log info LOG", [script, "log", "info", log]),
            # the same command run by the typer app, without main()'s fast path for its plain form
            ("goalmine log info LOG, through typer",
             [py, "-c", "import sys; sys.argv = ['goalmine', 'log', 'info', sys.argv[1]]; import goalmine.cli.data; "
                        "from goalmine.cli.app import main; main()", log]),
            ("goalmine log info --json LOG", [script, "log", "info", "--json", log]),
        ]
        if args.reference is not None:
            reference = shlex.split(args.reference)
            cases.append((f"reference: {Path(reference[-1]).name} LOG", [*reference, log]))
    load = os.getloadavg()[0]
    if not args.json:
        print(f"{args.runs} runs each, load average {load:.1f} on {os.cpu_count()} cores\n")
        print(f"| {'case':<52} | min wall | median wall | median CPU |")
        print(f"|{'-' * 54}|----------|-------------|------------|")
    for name, argv in cases:
        r = _time(argv, args.runs)
        if args.json:
            print(json.dumps({"bench": "cli_startup", "case": name, **{k: round(v, 4) for k, v in r.items()},
                              "load": round(load, 2)}))
        else:
            print(f"| {name:<52} | {r['min_s']:.3f} s  | {r['median_s']:.3f} s     | {r['cpu_s']:.3f} s    |")


if __name__ == "__main__":
    main()
