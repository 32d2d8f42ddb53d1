"""One-step fidelity against rcssserver: every cycle of a logged match replayed.

For each play_on cycle t of a game log (``.rcg``, with velocities, stamina and
angles) the Rust engine is set to the recorded frame t, given the commands of
cycle t from the command log (``.rcl``) and stepped ``draws`` times with
different noise. Each recorded coordinate of frame t+1 is placed among the
draws (its randomized PIT on the log's printed grid); grouped by what happened
in the cycle (ball free or kicked, dashing, turning, colliding...), the PITs
are uniform if the engine is the server. :func:`replay` runs it (heavy loops
in Rust, parallel over cycles); :func:`plot_pit_histograms` draws the PIT
histograms; :func:`pair_logs` finds each game log's command log.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from goalmine import _core

__all__ = ["ReplayReport", "pair_logs", "plot_pit_histograms", "replay", "CALIBRATED_KS_D", "CALIBRATED_OUTSIDE_99"]

CALIBRATED_KS_D = 0.03
"""A group counts as calibrated with a KS distance of its PITs from uniform up to this."""
CALIBRATED_OUTSIDE_99 = 0.02
"""... and at most this share of its coordinates outside the engine's central 99 %."""


@dataclass(frozen=True)
class ReplayReport:
    """The replay of one or more matches (the JSON of ``goalmine_replay::ReplayReport``).

    ``groups``: per group ``name, samples, ks_d, ks_p, outside_99, mean_error,
    mean_abs_error, worst_abs_error, mean_abs_z, histogram, by_quantity, worst``;
    ``checks``: per deterministic quantity ``check, samples, exact, share_exact,
    worst_diff, worst``; ``worst``: the most surprising cases (``match, time,
    object, group, quantity, predicted, std, actual, pit``).
    """

    data: dict[str, Any]

    @property
    def groups(self) -> list[dict[str, Any]]:
        return list(self.data["groups"])

    @property
    def checks(self) -> list[dict[str, Any]]:
        return list(self.data["checks"])

    @property
    def worst(self) -> list[dict[str, Any]]:
        return list(self.data["worst"])

    @property
    def warnings(self) -> list[str]:
        return [str(w) for w in self.data["warnings"]]

    @property
    def cycles(self) -> int:
        return int(self.data["cycles"])

    def group(self, name: str) -> dict[str, Any]:
        """One group's row by name (KeyError if the replay saw none of it)."""
        for g in self.groups:
            if g["name"] == name:
                return g
        raise KeyError(name)

    def uncalibrated(self, min_samples: int = 500) -> list[str]:
        """Groups with at least ``min_samples`` coordinates that miss either calibration target."""
        return [g["name"] for g in self.groups if g["samples"] >= min_samples
                and (g["ks_d"] > CALIBRATED_KS_D or g["outside_99"] > CALIBRATED_OUTSIDE_99)]

    def to_dict(self) -> dict[str, Any]:
        return self.data


def pair_logs(paths: Sequence[str | Path]) -> tuple[list[tuple[Path, Path]], list[str]]:
    """(rcg, rcl) pairs from files and directories, and a warning per game log left out.

    An ``.rcg`` followed by an ``.rcl`` on the command line pairs with it; any
    other ``.rcg`` (also every one in a directory) with the ``.rcl`` or
    ``.rcl.gz`` beside it of the same name; a game log without one is skipped
    with a warning.
    """
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            files.extend(sorted(q for q in p.iterdir() if q.name.endswith((".rcg", ".rcg.gz"))))
        else:
            files.append(p)
    pairs: list[tuple[Path, Path]] = []
    warnings: list[str] = []
    i = 0
    while i < len(files):
        rcg = files[i]
        if i + 1 < len(files) and files[i + 1].name.endswith((".rcl", ".rcl.gz")):
            pairs.append((rcg, files[i + 1]))
            i += 2
            continue
        i += 1
        stem = rcg.name.removesuffix(".gz").removesuffix(".rcg")
        beside = [rcg.with_name(stem + ext) for ext in (".rcl", ".rcl.gz")]
        found = next((b for b in beside if b.exists()), None)
        if found is None:
            warnings.append(f"{rcg}: no command log ({stem}.rcl[.gz]) beside it: not replayed")
        else:
            pairs.append((rcg, found))
    return pairs, warnings


def replay(pairs: Sequence[tuple[str | Path, str | Path]], draws: int = 200, seed: int = 1, threads: int = 0,
           all_modes: bool = False, overrides: Sequence[tuple[str, str]] = (),
           progress: Callable[[int, int], None] | None = None, position_rounding: bool = True) -> ReplayReport:
    """Replays each (rcg, rcl) pair through the engine, ``draws`` noise draws per cycle.

    ``threads`` 0 uses every core; ``overrides`` (name, value) change a server
    or player-type parameter of the engine against the log's (to see what a
    wrong parameter does); ``progress(done, total)`` is called as cycles finish;
    ``position_rounding`` False takes the printed positions as exact instead of
    drawing their rounding afresh in every draw (velocities and angles always are).
    Raises ``goalmine.errors.LogError`` for an rcl that is not the rcg's match
    (kind ``rcl_not_this_match``) or whose cycles do not line up (``rcl_misaligned``).
    """
    text = _core.replay_logs([(str(g), str(c)) for g, c in pairs], draws, seed, threads, all_modes,
                             [(str(k), str(v)) for k, v in overrides], progress, position_rounding)
    return ReplayReport(json.loads(text))


def plot_pit_histograms(report: ReplayReport, directory: str | Path, min_samples: int = 1) -> list[Path]:
    """One PNG per group (``pit_<group>.png``) and one with every group (``pit_groups.png``) in ``directory``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    groups = [g for g in report.groups if g["samples"] >= min_samples]
    written: list[Path] = []

    def draw(ax: Any, g: dict[str, Any]) -> None:
        counts = g["histogram"]
        n = max(sum(counts), 1)
        bins = len(counts)
        density = [c * bins / n for c in counts]
        ax.bar([(i + 0.5) / bins for i in range(bins)], density, width=1.0 / bins, edgecolor="white")
        ax.axhline(1.0, color="k", linestyle="--", linewidth=1)
        ax.set_xlim(0, 1)
        ax.set_title(f"{g['name']} (n={g['samples']})\nD={g['ks_d']:.3f}, out99={100 * g['outside_99']:.2f} %",
                     fontsize=8)

    for g in groups:
        fig, ax = plt.subplots(figsize=(4.0, 3.0), dpi=110)
        draw(ax, g)
        ax.set_xlabel("PIT of the recorded value among the engine's draws")
        ax.set_ylabel("density")
        fig.tight_layout()
        path = directory / f"pit_{g['name']}.png"
        fig.savefig(path, format="png")
        plt.close(fig)
        written.append(path)
    if groups:
        cols = 4
        rows = (len(groups) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.6 * rows), dpi=100, squeeze=False)
        for ax, g in zip(axes.flat, groups):
            draw(ax, g)
        for ax in list(axes.flat)[len(groups):]:
            ax.axis("off")
        fig.tight_layout()
        path = directory / "pit_groups.png"
        fig.savefig(path, format="png")
        plt.close(fig)
        written.append(path)
    return written
