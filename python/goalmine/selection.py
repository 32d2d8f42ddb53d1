"""The univariate selection rule (the paper's III.B): its defaults and its statement.

A module of its own, free of numpy and pandas, so that the command line can show these defaults
without loading the analysis.
"""

from __future__ import annotations

__all__ = ["MAX_MISSING", "MIN_AUC_DISTANCE", "MIN_CLASS_ROWS", "selection_rule"]

#: Keep a variable when its oriented AUC lies at least this far from 0.5.
MIN_AUC_DISTANCE = 0.05
#: A variable with more than this fraction of its values missing, or fewer non-missing rows than
#: this in either class, is not selectable whatever its AUC (a variable present in 50 of 10,000
#: shots can show AUC 1.0 by chance).
MAX_MISSING, MIN_CLASS_ROWS = 0.9, 30


def selection_rule(min_auc_distance: float, max_missing: float, min_class_rows: int) -> str:
    """The selection rule in words (written into every summary)."""
    return (f"Selection: keep a variable when |AUC - 0.5| >= {min_auc_distance}, at most {100 * max_missing:g}% of its "
            f"values are missing and each class (goal, no goal) has at least {min_class_rows} rows where it exists; "
            "`dropped_why` says which test a dropped variable failed.")
