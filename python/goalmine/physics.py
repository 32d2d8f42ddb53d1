"""Physics reports computed by the Rust engine: the kick-noise curve.

Kok et al. model the lateral spread of a kicked ball after travelling ``d``
metres as ``sigma(d) = -A ln(1 - d / D_max)`` with ``A = 1.88`` and
``D_max = 45``. :func:`kick_noise` measures that spread in goalmine's engine
for a parameter profile and refits ``A`` with ``D_max`` taken from the
profile (the farthest a kick from rest travels).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from goalmine import _core

__all__ = [
    "DEFAULT_DISTANCES",
    "KOK_A",
    "KOK_D_MAX",
    "KickNoiseReport",
    "KickSource",
    "kick_noise",
    "kok_sigma",
    "plot_kick_noise",
]

KOK_A: float = _core.KOK_SIGMA_A
"""Kok et al.'s noise factor A (m), 1.88: goalmine-core's ``kinematics::KOK_A``."""
KOK_D_MAX: float = _core.KOK_SIGMA_D_MAX
"""Kok et al.'s maximum kick travel D_max (m), 45: goalmine-core's ``kinematics::KOK_D_MAX``."""
DEFAULT_DISTANCES: tuple[float, ...] = (5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0)
"""Distances (m) at which the report measures the spread by default."""

KickSource = Literal["kick", "trainer"]


def kok_sigma(d: ArrayLike, a: float = KOK_A, d_max: float = KOK_D_MAX) -> NDArray[np.float64]:
    """``-a ln(1 - d / d_max)``: the lateral deviation std (m) after ``d`` metres."""
    dist = np.asarray(d, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        out: NDArray[np.float64] = -a * np.log1p(-dist / d_max)
    return out


@dataclass(frozen=True)
class KickNoiseReport:
    """The lateral spread of kicked balls in the engine, one entry per distance."""

    profile: str
    trials: int
    source: KickSource
    seed: int
    distances: tuple[float, ...]
    std: tuple[float, ...]
    """Std of the lateral offset (m) over the trials that reached the distance."""
    mean: tuple[float, ...]
    reached: tuple[int, ...]
    kok: tuple[float, ...]
    """Kok's sigma(d) with A = 1.88, D_max = 45."""
    v0: float
    """First-cycle ball speed of a full kick from rest (m/cycle)."""
    d_max: float
    """Farthest travel v0 / (1 - ball_decay) (m)."""
    fit_a: float
    """A of -A ln(1 - d / d_max) fitted to ``std``."""

    def refit(self, d: ArrayLike | None = None) -> NDArray[np.float64]:
        """The refitted curve at ``d`` (default: the report's distances)."""
        return kok_sigma(self.distances if d is None else d, self.fit_a, self.d_max)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict; NaN (a distance no ball reached) becomes ``None``."""
        return {
            "profile": self.profile,
            "trials": self.trials,
            "seed": self.seed,
            "source": self.source,
            "distances": list(self.distances),
            "std": _finite(self.std),
            "mean": _finite(self.mean),
            "reached": list(self.reached),
            "kok": _finite(self.kok),
            "refit": _finite(self.refit().tolist()),
            "fit": {"A": _finite([self.fit_a])[0], "D_max": self.d_max},
            "v0": self.v0,
        }


def _finite(values: Sequence[float]) -> list[float | None]:
    return [v if math.isfinite(v) else None for v in values]


def kick_noise(
    profile: str = "v19",
    trials: int = 2000,
    seed: int = 1,
    distances: Sequence[float] = DEFAULT_DISTANCES,
    source: KickSource = "kick",
) -> KickNoiseReport:
    """Kicks ``trials`` balls in the engine and measures their lateral spread.

    ``source="kick"`` sends a real ``(kick 100 0)`` (kick and ball noise);
    ``"trainer"`` sets the ball's velocity directly (ball noise only).
    Deterministic in ``seed``. Raises :class:`goalmine.errors.ParamError`
    for an unknown profile or source.
    """
    raw = _core.kick_noise(profile, trials, seed, [float(d) for d in distances], source)
    return KickNoiseReport(
        profile=raw["profile"],
        trials=raw["trials"],
        source=source,
        seed=seed,
        distances=tuple(raw["distances"]),
        std=tuple(raw["std"]),
        mean=tuple(raw["mean"]),
        reached=tuple(raw["reached"]),
        kok=tuple(raw["kok"]),
        v0=raw["v0"],
        d_max=raw["d_max"],
        fit_a=raw["fit_a"],
    )


def plot_kick_noise(reports: Sequence[KickNoiseReport], path: str | Path) -> Path:
    """Plots engine std, Kok's sigma(d) and each refit; writes a PNG to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    fig, ax = plt.subplots(figsize=(7.0, 4.5), dpi=120)
    grid = np.linspace(0.0, 0.97 * KOK_D_MAX, 200)
    ax.plot(grid, kok_sigma(grid), "k--", label=f"Kok: -{KOK_A:g} ln(1 - d/{KOK_D_MAX:g})")
    for r in reports:
        (line,) = ax.plot(r.distances, r.std, "o-", label=f"engine std ({r.profile}, {r.source}, n={r.trials})")
        fine = np.linspace(0.0, 0.97 * r.d_max, 200)
        ax.plot(fine, r.refit(fine), ":", color=line.get_color(),
                label=f"refit ({r.profile}): -{r.fit_a:.3f} ln(1 - d/{r.d_max:.1f})")
    ax.set_xlabel("distance travelled d (m)")
    ax.set_ylabel("lateral deviation std (m)")
    ax.set_title("Kick noise: lateral spread of a full kick")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png")
    plt.close(fig)
    return path
