"""Compares two `goalmine reproduce` runs figure by figure; exits 1 on a difference.

    python scripts/same_figures.py BEFORE/summary.json AFTER/summary.json [--tolerance 1e-9]

A refactoring must leave the figures as they were: run `goalmine reproduce --quick --seed 0 -o A`
before it and `-o B` after it, then compare. Counts (matches, shots, the detector's counts, the
variables kept, every experiment's Table 2 counts: kicks, goals, wins, losses, draws) must be
equal; rates and model figures (goal rate, precision and recall, each model's test AUC, its 95%
interval and KS2, Table 2's means, standard deviations and effectiveness, the tests' p-values, the
Kok threshold sweep) must agree within ``--tolerance`` (absolute). The default, 1e-9, allows only
the last-digit noise of numpy and libm across machines; the engine, the detector and the models
are deterministic for a seed, so a real change shows up far above it. Timings, paths and the
report's prose are not compared.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

# Per model of the evaluation, per side of an experiment's Table 2: the figures compared.
MODEL_FIGURES = ("auc", "auc_ci", "ks2", "brier", "log_loss", "ece")
SIDE_COUNTS = ("kicks", "goals", "wins", "losses", "draws")
SIDE_RATES = ("effectiveness", "kicks_mean", "kicks_std", "goals_mean", "goals_std")


def figures(summary: dict[str, Any]) -> Iterator[tuple[str, Any, bool]]:
    """(name, value, exact) for every figure of a reproduce summary that a refactoring must keep."""
    for key in ("matches", "shots"):
        yield key, summary[key], True
    yield "goal_rate", summary["goal_rate"], False
    for key, value in summary["detection"].items():
        yield f"detection.{key}", value, isinstance(value, int)
    yield "selected", summary["selected"], True
    for model in summary["evaluation"]:
        for key in MODEL_FIGURES:
            yield f"evaluation[{model['name']}].{key}", model.get(key), False
    yield "best_learner", summary.get("best_learner"), True
    for name, exp in sorted(summary.get("experiments", {}).items()):
        results = exp["results"]
        for side in ("a", "b"):
            for key in SIDE_COUNTS:
                yield f"{name}.{side}.{key}", results[side][key], True
            for key in SIDE_RATES:
                yield f"{name}.{side}.{key}", results[side][key], False
        for test, result in sorted(results["tests"].items()):
            yield f"{name}.tests.{test}.p_value", result["p_value"], False
        yield f"{name}.schedule", results["schedule"], True
    for row in summary.get("kok_sweep", []):
        for key, value in sorted(row.items()):
            if key not in ("threshold", "dir"):
                yield f"kok_sweep[{row['threshold']}].{key}", value, False


def differs(a: Any, b: Any, exact: bool, tolerance: float) -> bool:
    if isinstance(a, list) and isinstance(b, list):
        return len(a) != len(b) or any(differs(x, y, exact, tolerance) for x, y in zip(a, b))
    if exact or not isinstance(a, int | float) or not isinstance(b, int | float):
        return bool(a != b)
    if math.isnan(a) or math.isnan(b):
        return not (math.isnan(a) and math.isnan(b))
    return abs(a - b) > tolerance


def compare(before: dict[str, Any], after: dict[str, Any], tolerance: float) -> list[str]:
    """One line per figure that differs (or is missing on one side)."""
    old, new = ({name: (value, exact) for name, value, exact in figures(s)} for s in (before, after))
    problems = [f"{name}: only in {'the first' if name in old else 'the second'} run"
                for name in sorted(old.keys() ^ new.keys())]
    for name in old.keys() & new.keys():
        (a, exact), (b, _) = old[name], new[name]
        if differs(a, b, exact, tolerance):
            problems.append(f"{name}: {a!r} -> {b!r}" + ("" if exact else f" (tolerance {tolerance:g})"))
    return sorted(problems)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path, help="summary.json of the first run")
    parser.add_argument("after", type=Path, help="summary.json of the second run")
    parser.add_argument("--tolerance", type=float, default=1e-9, help="absolute tolerance of rates and model figures")
    args = parser.parse_args()
    before, after = (json.loads(p.read_text()) for p in (args.before, args.after))
    problems = compare(before, after, args.tolerance)
    count = sum(1 for _ in figures(before))
    if problems:
        print(f"{len(problems)} of {count} figures differ:")
        for line in problems:
            print(f"  {line}")
        sys.exit(1)
    print(f"the same figures: {count} compared ({args.before} vs {args.after}, tolerance {args.tolerance:g})")


if __name__ == "__main__":
    main()
