"""The per-match rows of an experiment, checked, and the paper's Table 2 computed from them."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from goalmine._format import fmt
from goalmine.errors import ParamError

__all__ = ["PAPER_TABLE2", "REQUIRED_COLUMNS", "SideSummary", "Table2", "extra_names", "md_row", "render_table2",
           "table2", "validate_matches"]

REQUIRED_COLUMNS: tuple[str, ...] = ("pair", "seed", "a_side", "goals_a", "goals_b", "kicks_a", "kicks_b")
"""The columns every per-match row must have (see the module docstring)."""


# --------------------------------------------------------------------------- validation


def validate_matches(rows: pd.DataFrame) -> pd.DataFrame:
    """Check the per-match rows and return a copy with integer count columns.

    Raises :class:`~goalmine.errors.ParamError` (``kind="invalid_matches"``) listing
    every problem at once: missing columns, no rows, non-integer or negative counts,
    ``a_side`` not in ``{"l", "r"}``.
    """
    if not isinstance(rows, pd.DataFrame):
        raise ParamError(f"match rows must be a pandas DataFrame, got {type(rows).__name__}", kind="invalid_matches")
    problems: list[str] = []
    missing = [c for c in REQUIRED_COLUMNS if c not in rows.columns]
    if missing:
        problems.append(f"missing columns {missing} (have {list(rows.columns)})")
    if len(rows) == 0:
        problems.append("no matches")
    if problems:
        raise ParamError("invalid match rows: " + "; ".join(problems), kind="invalid_matches")
    out = rows.reset_index(drop=True).copy()
    for column in ("pair", "seed", *_count_columns(out)):
        values = pd.to_numeric(out[column], errors="coerce")
        as_float = values.to_numpy(dtype=float, na_value=np.nan)
        bad = ~np.isfinite(as_float) | (as_float != np.round(as_float))
        if column != "seed":
            bad |= as_float < 0
        if bad.any():
            first = int(np.flatnonzero(bad)[0])
            what = "integers" if column == "seed" else "non-negative integers"
            problems.append(f"column {column!r} must hold {what} (row {first}: {out[column].iloc[first]!r})")
        elif pd.api.types.is_integer_dtype(values):
            # Not through float64: seeds up to 2**63 must survive exactly.
            out[column] = values.astype(np.int64)
        else:
            out[column] = as_float.astype(np.int64)
    sides = out["a_side"].astype(str)
    bad_side = ~sides.isin(["l", "r"])
    if bad_side.any():
        first = int(np.flatnonzero(bad_side.to_numpy())[0])
        problems.append(f"column 'a_side' must be 'l' or 'r' (row {first}: {out['a_side'].iloc[first]!r})")
    if problems:
        raise ParamError("invalid match rows: " + "; ".join(problems), kind="invalid_matches")
    out["a_side"] = sides
    return out


def _count_columns(rows: pd.DataFrame) -> list[str]:
    """``goals_a``, ``goals_b``, ``kicks_a``, ``kicks_b`` and every other ``X_a``/``X_b`` pair present."""
    return [f"{name}_{side}" for name in _measure_names(rows) for side in ("a", "b")]


def _measure_names(rows: pd.DataFrame) -> list[str]:
    """``goals``, ``kicks``, then every ``X`` with integer columns ``X_a`` and ``X_b`` (the extras)."""
    names = ["goals", "kicks"]
    for column in map(str, rows.columns):
        stem = column[:-2]
        if not column.endswith("_a") or f"{stem}_b" not in rows.columns or stem in names:
            continue
        if all(
            pd.api.types.is_integer_dtype(rows[c]) and not pd.api.types.is_bool_dtype(rows[c])
            for c in (column, f"{stem}_b")
        ):
            names.append(stem)
    return names


def extra_names(rows: pd.DataFrame) -> list[str]:
    return [name for name in _measure_names(rows) if name not in ("goals", "kicks")]


# --------------------------------------------------------------------------- Table 2


@dataclass(frozen=True)
class SideSummary:
    """One column of the paper's Table 2: a team's totals over the experiment.

    Standard deviations are sample ones (``n - 1`` in the denominator; ``None``
    with fewer than two matches); ``effectiveness`` is goals / kicks to goal
    (``None`` without kicks). ``extras`` sums the optional ``X_a``/``X_b`` columns.
    """

    name: str
    kicks: int
    kicks_mean: float
    kicks_std: float | None
    goals: int
    goals_mean: float
    goals_std: float | None
    effectiveness: float | None
    wins: int
    losses: int
    draws: int
    extras: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class Table2:
    """The paper's Table 2 for both teams, ``a`` and ``b``, over ``matches`` matches."""

    a: SideSummary
    b: SideSummary
    matches: int


def _std(values: NDArray[np.int64]) -> float | None:
    return float(np.std(values, ddof=1)) if len(values) >= 2 else None


def _side_summary(rows: pd.DataFrame, side: Literal["a", "b"], name: str) -> SideSummary:
    other = "b" if side == "a" else "a"
    goals = rows[f"goals_{side}"].to_numpy(dtype=np.int64)
    conceded = rows[f"goals_{other}"].to_numpy(dtype=np.int64)
    kicks = rows[f"kicks_{side}"].to_numpy(dtype=np.int64)
    total_kicks = int(kicks.sum())
    total_goals = int(goals.sum())
    return SideSummary(
        name=name,
        kicks=total_kicks,
        kicks_mean=float(kicks.mean()),
        kicks_std=_std(kicks),
        goals=total_goals,
        goals_mean=float(goals.mean()),
        goals_std=_std(goals),
        effectiveness=total_goals / total_kicks if total_kicks > 0 else None,
        wins=int((goals > conceded).sum()),
        losses=int((goals < conceded).sum()),
        draws=int((goals == conceded).sum()),
        extras={extra: int(rows[f"{extra}_{side}"].sum()) for extra in extra_names(rows)},
    )


def table2(rows: pd.DataFrame, a_name: str = "A", b_name: str = "B") -> Table2:
    """The paper's Table 2 (kicks to goal, goals, effectiveness, wins/losses/draws) for A and B."""
    rows = validate_matches(rows)
    return Table2(a=_side_summary(rows, "a", a_name), b=_side_summary(rows, "b", b_name), matches=len(rows))


PAPER_TABLE2 = Table2(
    a=SideSummary(
        name="paper: Neural Based Solution",
        kicks=279,
        kicks_mean=2.79,
        kicks_std=1.701,
        goals=96,
        goals_mean=0.96,
        goals_std=0.875,
        effectiveness=0.344,
        wins=50,
        losses=24,
        draws=26,
    ),
    b=SideSummary(
        name="paper: LDA",
        kicks=259,
        kicks_mean=2.59,
        kicks_std=1.577,
        goals=54,
        goals_mean=0.54,
        goals_std=0.673,
        effectiveness=0.208,
        wins=24,
        losses=50,
        draws=26,
    ),
    matches=100,
)
"""Oliveira et al., Table 2 "Comparison of Solutions on One Hundred Matches"
(`shared/seed/goal-scoring-paper.tex`, section V, label ``tab-liu2``), copied as
printed: the neural (MLP) solution as team A, Kok et al.'s LDA as team B. The
paper does not say how it computed its standard deviations, but they are sample
ones (n - 1), as ours: with n in the denominator none of the four printed values
admits an integer sum of squared counts (tests/test_experiment.py)."""

_TABLE2_ROWS: tuple[tuple[str, str, str], ...] = (
    # (the paper's row label, SideSummary field, number format)
    ("Kicks to goal", "kicks", "d"),
    ("Kicks (average per game)", "kicks_mean", ".2f"),
    ("Kicks (standard deviation)", "kicks_std", ".3f"),
    ("Goals Scored", "goals", "d"),
    ("Goals Scored (average per game)", "goals_mean", ".2f"),
    ("Goals Scored (standard deviation)", "goals_std", ".3f"),
    ("Effectiveness", "effectiveness", ".3f"),
    ("Wins", "wins", "d"),
    ("Losses", "losses", "d"),
    ("Draws", "draws", "d"),
)


def md_row(cells: Sequence[str]) -> str:
    return "| " + " | ".join(cell.replace("|", "\\|") for cell in cells) + " |"


def render_table2(table: Table2, paper: Table2 | None = None) -> str:
    """Table 2 in the paper's layout as Markdown, with the paper's columns beside it if given."""
    header = ["Metrics", table.a.name, table.b.name]
    if paper is not None:
        header += [paper.a.name, paper.b.name]
    lines = [md_row(header), md_row(["---"] + ["---:"] * (len(header) - 1))]
    for label, attribute, spec in _TABLE2_ROWS:
        cells = [label, fmt(getattr(table.a, attribute), spec), fmt(getattr(table.b, attribute), spec)]
        if paper is not None:
            cells += [fmt(getattr(paper.a, attribute), spec), fmt(getattr(paper.b, attribute), spec)]
        lines.append(md_row(cells))
    lines.append(
        md_row(["Matches", str(table.matches), str(table.matches)] + ([str(paper.matches)] * 2 if paper else []))
    )
    return "\n".join(lines)

