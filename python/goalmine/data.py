"""Shot tables <-> Parquet: the dataset contract other parts of goalmine read.

One row per shot. Columns, in order:

* provenance: ``source`` (log path or match id), ``match_id``, ``cycle``
  (int32, the kick cycle: the rcl time of the ``(kick ...)`` command),
  ``stoppage`` (int32), ``left_team``, ``right_team``, ``side`` (``"l"`` /
  ``"r"``), ``shooter_unum`` (int8), ``profile`` (``"v19"`` / ``"v11"``);
* every shot variable as float64, named as :func:`feature_names` (NaN when it
  does not exist: no goalie, fewer defenders, no target);
* ``goal`` (int8 label), ``outcome`` (``goal``, ``caught``, ``out_left``,
  ``out_right``, ``own_goal``, ``penalty_miss``), ``outcome_cycle`` (int32),
  flags ``own_goal``, ``set_play``, ``penalty_shootout`` (bool).

Blocked kicks (goal-directed kicks touched first by another player, deflected
out, or interrupted) go to ``<stem>-blocked.parquet`` beside the shots file,
with the same columns plus ``touch``, ``touch_side``, ``touch_unum``,
``end_mode`` and ``then_goal``.

File metadata: ``goalmine.schema_version`` (``"1"``), ``goalmine.features``
and ``goalmine.paper_features`` (JSON lists of names, in order), and
``goalmine.selected_features`` once a univariate selection has been stored.

>>> ex = extract(["match.rcg.gz"])                    # doctest: +SKIP
>>> write_shots(ex.shots, "shots.parquet", ex.blocked)  # doctest: +SKIP
>>> read_shots("shots.parquet").goal.mean()           # doctest: +SKIP
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from goalmine import _core
from goalmine.errors import DatasetError

__all__ = [
    "SCHEMA_VERSION",
    "Extraction",
    "blocked_path",
    "expand_log_paths",
    "extract",
    "feature_names",
    "feature_table",
    "paper_feature_names",
    "read_blocked",
    "read_shots",
    "shots_frame",
    "write_shots",
]

#: The dataset's schema version (file metadata ``goalmine.schema_version``).
SCHEMA_VERSION = "1"
#: The shot detector's default minimum ball speed at the goal line (m/cycle; the Rust
#: ``DEFAULT_MIN_GOAL_LINE_SPEED``; 0: the paper's rule as written).
DEFAULT_MIN_GOAL_LINE_SPEED: float = _core.DEFAULT_MIN_GOAL_LINE_SPEED

_PROVENANCE: tuple[tuple[str, pa.DataType], ...] = (
    ("source", pa.string()),
    ("match_id", pa.string()),
    ("cycle", pa.int32()),
    ("stoppage", pa.int32()),
    ("left_team", pa.string()),
    ("right_team", pa.string()),
    ("side", pa.string()),
    ("shooter_unum", pa.int8()),
    ("profile", pa.string()),
)
_LABELS: tuple[tuple[str, pa.DataType], ...] = (
    ("goal", pa.int8()),
    ("outcome", pa.string()),
    ("outcome_cycle", pa.int32()),
    ("own_goal", pa.bool_()),
    ("set_play", pa.bool_()),
    ("penalty_shootout", pa.bool_()),
)
_BLOCKED_EXTRA: tuple[tuple[str, pa.DataType], ...] = (
    ("touch", pa.string()),
    ("touch_side", pa.string()),
    ("touch_unum", pa.int8()),
    ("end_mode", pa.string()),
    ("then_goal", pa.bool_()),
)
_NUMPY_TYPES = {pa.int32(): "int32", pa.int8(): "int8", pa.bool_(): "bool", pa.float64(): "float64"}


def feature_names(df_or_path: pd.DataFrame | str | PathLike[str] | None = None) -> list[str]:
    """The shot variables' column names, in order.

    With no argument, those of this goalmine build (the Rust feature table).
    With a path, those recorded in that Parquet file's metadata; with a
    DataFrame from :func:`read_shots`, those recorded in ``df.attrs``, else
    the columns of the frame that are shot variables of this build.
    """
    if df_or_path is None:
        return list(_core.feature_names())
    if isinstance(df_or_path, pd.DataFrame):
        recorded = df_or_path.attrs.get("goalmine.features")
        if isinstance(recorded, list):
            return [str(x) for x in recorded]
        return [c for c in _core.feature_names() if c in df_or_path.columns]
    meta = pq.read_schema(Path(df_or_path)).metadata or {}
    raw = meta.get(b"goalmine.features")
    if raw is None:
        raise ValueError(f"{df_or_path}: no goalmine.features metadata (not a goalmine shot file)")
    return [str(x) for x in json.loads(raw)]


def paper_feature_names() -> list[str]:
    """The paper's raw variables (24; with the label ``Results`` the paper's 25)."""
    return list(_core.paper_feature_names())


def feature_table() -> pd.DataFrame:
    """One row per shot variable: ``name``, ``unit``, ``doc``, ``paper``."""
    return pd.DataFrame(_core.feature_table(), columns=["name", "unit", "doc", "paper"])


def _schema(blocked: bool) -> pa.Schema:
    cols = list(_PROVENANCE) + [(n, pa.float64()) for n in feature_names()] + list(_LABELS)
    if blocked:
        cols += list(_BLOCKED_EXTRA)
    meta: dict[bytes | str, bytes | str] = {
        "goalmine.schema_version": SCHEMA_VERSION,
        "goalmine.features": json.dumps(feature_names()),
        "goalmine.paper_features": json.dumps(paper_feature_names()),
        "goalmine.table": "blocked" if blocked else "shots",
    }
    return pa.schema([pa.field(n, t) for n, t in cols], metadata=meta)


def shots_frame(columns: Mapping[str, Sequence[Any]], blocked: bool = False) -> pd.DataFrame:
    """A DataFrame in the dataset's column order and dtypes from the columns
    the Rust side builds (``ShotTable``; ``extract_files``' ``shots`` /
    ``blocked``). Missing columns are an error."""
    schema = _schema(blocked)
    missing = [f.name for f in schema if f.name not in columns]
    if missing:
        raise ValueError(f"shot columns missing: {', '.join(missing)}")
    data: dict[str, Any] = {}
    for f in schema:
        values = columns[f.name]
        dtype = _NUMPY_TYPES.get(f.type, "object")
        data[f.name] = pd.Series(values, dtype=dtype if dtype != "object" else object)
    df = pd.DataFrame(data)
    df.attrs["goalmine.features"] = feature_names()
    return df


def blocked_path(path: str | PathLike[str]) -> Path:
    """``shots.parquet`` -> ``shots-blocked.parquet``, beside it."""
    p = Path(path)
    return p.with_name(f"{p.stem}-blocked{p.suffix or '.parquet'}")


def _table(df: pd.DataFrame, blocked: bool) -> pa.Table:
    schema = _schema(blocked)
    missing = [f.name for f in schema if f.name not in df.columns]
    if missing:
        raise ValueError(f"shot table lacks columns: {', '.join(missing)}")
    arrays = [pa.array(df[f.name].tolist(), type=f.type) for f in schema]
    return pa.Table.from_arrays(arrays, schema=schema)


def write_shots(shots: pd.DataFrame, path: str | PathLike[str],
                blocked: pd.DataFrame | None = None) -> tuple[Path, Path | None]:
    """Writes the shots (and, if given, the blocked kicks beside them, see
    :func:`blocked_path`) as Parquet with the schema metadata. Returns the paths."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    pq.write_table(_table(shots, blocked=False), out)
    bpath = None
    if blocked is not None:
        bpath = blocked_path(out)
        pq.write_table(_table(blocked, blocked=True), bpath)
    return out, bpath


def _read(path: str | PathLike[str]) -> pd.DataFrame:
    """Reads a shot (or blocked-kick) file and checks the contract; every error
    says which file and which key or column is wrong."""
    p = Path(path)
    try:
        table = pq.read_table(p)
    except FileNotFoundError:
        raise DatasetError(f"no such shot file: {p}", kind="file_not_found", loc=(str(p),)) from None
    except Exception as e:  # pyarrow raises several types for a file that is not Parquet
        raise DatasetError(f"{p}: not a readable Parquet file ({e})", kind="not_parquet", loc=(str(p),)) from None
    meta = {k.decode(): v.decode() for k, v in (table.schema.metadata or {}).items()}
    version = meta.get("goalmine.schema_version")
    if version != SCHEMA_VERSION:
        raise DatasetError(f"{p}: goalmine.schema_version is {version!r}, this goalmine reads {SCHEMA_VERSION!r}",
                           kind="unsupported_version", loc=(str(p), "goalmine.schema_version"))
    features = _name_list(p, meta, "goalmine.features")
    paper = _name_list(p, meta, "goalmine.paper_features")
    selected = _name_list(p, meta, "goalmine.selected_features", required=False)
    df = table.to_pandas()
    missing = [c for c in ("goal", "match_id", *(features or [])) if c not in df.columns]
    if missing:
        raise DatasetError(f"{p}: columns missing: {', '.join(missing)}", kind="missing_columns", loc=(str(p),))
    labels = set(pd.unique(df["goal"]).tolist())
    if not labels <= {0, 1}:
        raise DatasetError(f"{p}: column goal must be 0/1, found {sorted(labels)}", kind="bad_label", loc=(str(p),))
    df.attrs["goalmine.features"] = features
    df.attrs["goalmine.paper_features"] = paper
    df.attrs["goalmine.selected_features"] = selected
    df.attrs["goalmine.schema_version"] = version
    df.attrs["goalmine.metadata"] = meta
    df.attrs["goalmine.path"] = str(p)
    return df


def _name_list(p: Path, meta: Mapping[str, str], key: str, required: bool = True) -> list[str] | None:
    if key not in meta:
        if required:
            raise DatasetError(f"{p}: metadata {key!r} is missing", kind="missing_metadata", loc=(str(p), key))
        return None
    try:
        val = json.loads(meta[key])
    except json.JSONDecodeError:
        val = None
    if not isinstance(val, list) or not all(isinstance(v, str) for v in val):
        raise DatasetError(f"{p}: metadata {key!r} must be a JSON list of names", kind="bad_metadata",
                           loc=(str(p), key))
    return val


def read_shots(path: str | PathLike[str]) -> pd.DataFrame:
    """Reads a shot file written by :func:`write_shots` (or ``goalmine extract``).
    The feature names (``goalmine.features``, ``goalmine.paper_features``,
    ``goalmine.selected_features`` or None) and schema version are in ``df.attrs``.
    Raises :class:`~goalmine.errors.DatasetError` when the file breaks the contract."""
    return _read(path)


def read_blocked(path: str | PathLike[str]) -> pd.DataFrame:
    """Reads the blocked kicks beside a shot file (give the shots' path or the blocked file's)."""
    p = Path(path)
    return _read(p if p.stem.endswith("-blocked") else blocked_path(p))


def expand_log_paths(paths: Iterable[str | PathLike[str]]) -> list[str]:
    """Game logs among `paths`: files as given, directories searched
    recursively for ``*.rcg`` and ``*.rcg.gz``; sorted, duplicates removed."""
    out: list[str] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            out += sorted(str(f) for f in p.rglob("*") if f.is_file() and (f.name.endswith(".rcg") or f.name.endswith(".rcg.gz")))
        else:
            out.append(str(p))
    return list(dict.fromkeys(out))


@dataclass(frozen=True)
class Extraction:
    """What :func:`extract` found."""

    shots: pd.DataFrame
    blocked: pd.DataFrame
    #: One dict per log: ``path``, ``frames``, ``goals`` (goal play modes),
    #: ``shots``, ``goals_in_shots``, ``blocked``, ``profile``, ``warnings``, ``error``, and ``rcl`` (the
    #: command log beside it, if any) with ``rcl_confirmed``: detected kicks (shots and blocked) that the rcl
    #: has a ``(kick ...)`` or ``(tackle ...)`` command for, by the kicker at the kick cycle (+-1).
    files: list[dict[str, Any]] = field(default_factory=list)

    @property
    def errors(self) -> list[dict[str, Any]]:
        return [f for f in self.files if f["error"]]


def extract(paths: Iterable[str | PathLike[str]], *, margin: float = _core.DEFAULT_MARGIN, workers: int = 0,
            progress: Callable[[int, int, str], None] | None = None, lenient: bool = False,
            sigma: str = "kok", min_kick_speed: float = 0.0,
            min_goal_line_speed: float = DEFAULT_MIN_GOAL_LINE_SPEED) -> Extraction:
    """Finds the shots of game logs (files or directories, gzip or not) in
    parallel Rust threads (``workers`` = 0: one per core).

    ``margin``: a kick is goal-directed when its straight path crosses the goal
    line within the posts plus this many metres. ``sigma``: ``"kok"`` (Kok et
    al.'s A = 1.88, D_max = 45) or ``"refit"`` (refit to each log's physics in
    goalmine's engine) for ``p_inside_posts``. ``min_goal_line_speed``
    (m/cycle): a kick at the goal is a candidate only if its noise-free ball
    would still move this fast when it reaches the goal line (speed - 0.06 x
    distance in both profiles); this drops passes and long balls that merely
    head at the goal; 0 gives the paper's rule as written. ``progress(done,
    total, path)`` is called after each file.
    """
    files = expand_log_paths(paths)
    out = _core.extract_files(files, margin=margin, workers=workers, progress=progress, lenient=lenient,
                              sigma=sigma, min_kick_speed=min_kick_speed,
                              min_goal_line_speed=min_goal_line_speed)
    return Extraction(shots=shots_frame(out["shots"]), blocked=shots_frame(out["blocked"], blocked=True),
                      files=[dict(f) for f in out["files"]])
