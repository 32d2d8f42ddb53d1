"""The one way numbers become text cells and JSON values in goalmine's reports."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import PurePath
from typing import Any

__all__ = ["fmt", "jsonable"]


def fmt(value: Any, spec: str = ".3f", *, missing: str = "–") -> str:
    """A report cell: ``missing`` for None and non-finite floats, integers as they are, floats
    with ``spec``, anything else as ``str``."""
    import numpy as np

    if value is None or (isinstance(value, float | np.floating) and not math.isfinite(value)):
        return missing
    if isinstance(value, int | np.integer) and not isinstance(value, bool):
        return str(value)
    if isinstance(value, float | np.floating):
        return format(float(value), spec)
    return str(value)


def jsonable(value: Any) -> Any:
    """Dataclasses and mappings to dicts, tuples to lists, numpy scalars to Python numbers, paths to
    strings and non-finite floats to None (JSON has no NaN or infinity)."""
    import numpy as np

    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return jsonable(dataclasses.asdict(value))
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, PurePath):
        return str(value)
    return value
