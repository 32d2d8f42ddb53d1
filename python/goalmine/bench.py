"""The goalie benchmark, run by the Rust engine: full-power shots at a preset's goalie.

Each shot starts from a ball ``d`` metres from the goal centre at an angle within
+-50 deg of the goal axis; the preset's goalie takes up its own position while the
trainer holds the ball, then a shooter kicks at full power (server kick noise on) at
a uniformly random point between the posts. A shot on target is *saveable* when a
goalie of the same player type and state could, by the dash/turn reach model, have
had the ball within its catchable area (stretch included) before it crossed the
line; ``efficiency = saveable shots saved / saveable shots that needed a save`` (not
those the noisy ball sent wide untouched).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from goalmine import _core, report

__all__ = ["DEFAULT_BENCH_DISTANCES", "GoalieBenchReport", "bench_goalie", "plot_goalie_bench"]

DEFAULT_BENCH_DISTANCES: tuple[float, ...] = (10.0, 15.0, 20.0, 25.0, 30.0)
"""Ball distances (m) from the goal centre the benchmark shoots from by default."""


@dataclass(frozen=True)
class GoalieBenchReport:
    """The benchmark of one preset's goalie.

    Attributes
    ----------
    preset, profile : str
        The goalie's preset and the parameter profile.
    rows : pandas.DataFrame
        One row per distance: ``distance, shots, on_target, saveable, saved, saved_saveable,
        saveable_wide, goals, caught, cleared, out, efficiency``.
    shots : pandas.DataFrame
        One row per shot (global coordinates, the goal at x = -52.5): ``distance, angle_deg,
        ball_x, ball_y, target_y, goalie_x, goalie_y, goalie_depth (off the line), cross_y, ball_cycles, on_target,
        catch_cycle, saveable, outcome``.
    """

    preset: str
    profile: str
    rows: pd.DataFrame
    shots: pd.DataFrame

    def goalie_depth(self) -> pd.DataFrame:
        """Median depth off the goal line and |y| of the goalie at the kick, by distance (m)."""
        s = self.shots
        frame = pd.DataFrame({"distance": s.distance, "depth": s.goalie_depth, "abs_y": s.goalie_y.abs(),
                              "ball_abs_y": s.ball_y.abs()})
        return frame.groupby("distance", as_index=False).median()

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: preset, profile, rows (records) and the goalie's median place by distance."""
        rows = [{k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()}
                for r in self.rows.to_dict(orient="records")]
        place = self.goalie_depth().to_dict(orient="records")
        return {"preset": self.preset, "profile": self.profile, "rows": rows, "goalie_place": place}


def bench_goalie(
    preset: str,
    *,
    distances: Sequence[float] = DEFAULT_BENCH_DISTANCES,
    shots: int = 200,
    seed: int = 0,
    profile: str = "v19",
    workers: int = 1,
    max_angle_deg: float = 50.0,
    settle_cycles: int = 30,
    goalie_side: str = "left",
    progress: Callable[[int, int], object] | None = None,
) -> GoalieBenchReport:
    """Runs ``shots`` shots per distance at ``preset``'s goalie (same seed, same report).

    ``goalie_side`` ("left" or "right") picks the goal it defends; the figures are in the left
    goal's frame either way, so both sides face the same shots mirrored.

    Examples
    --------
    >>> r = bench_goalie("elite", distances=[20.0], shots=5)
    >>> int(r.rows.shots.iloc[0])
    5
    """
    raw = _core.bench_goalie(preset, [float(d) for d in distances], shots, seed, workers, profile, max_angle_deg,
                             settle_cycles, goalie_side, progress)
    rows = pd.DataFrame(raw["rows"])
    table = pd.DataFrame(raw["shots"])
    for col in ("ball_cycles", "catch_cycle"):
        table[col] = pd.array([np.nan if v is None else v for v in table[col]], dtype="Float64")
    return GoalieBenchReport(preset=raw["preset"], profile=raw["profile"], rows=rows, shots=table)


def plot_goalie_bench(reports: Sequence[GoalieBenchReport], path: str | Path) -> Path:
    """Efficiency (saved / saveable) and the saveable share by distance, one line per report; a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    fig, (ax_eff, ax_bound) = plt.subplots(1, 2, figsize=(10.0, 4.2), dpi=120)
    for r in reports:
        rows = r.rows
        ax_eff.plot(rows.distance, rows.efficiency, "o-", label=f"{r.preset} ({r.profile})")
        ax_bound.plot(rows.distance, rows.saveable / rows.shots, "o-", label=f"{r.preset}: saveable")
        ax_bound.plot(rows.distance, rows.goals / rows.shots, "x:", label=f"{r.preset}: goals")
    for target, style in ((0.95, "g--"), (0.85, "y--")):
        ax_eff.axhline(target, color=style[0], linestyle="--", linewidth=0.8)
    ax_eff.set_ylim(0.0, 1.02)
    ax_eff.set_xlabel("ball distance to the goal centre (m)")
    ax_eff.set_ylabel("efficiency = saved / saveable")
    ax_eff.set_title("Goalie efficiency against the physics bound")
    ax_bound.set_ylim(0.0, 1.02)
    ax_bound.set_xlabel("ball distance to the goal centre (m)")
    ax_bound.set_ylabel("share of shots")
    ax_bound.set_title("Saveable by the reach bound, and goals")
    for ax in (ax_eff, ax_bound):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    return report.save_figure(fig, path)
