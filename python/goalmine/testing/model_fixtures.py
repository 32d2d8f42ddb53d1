"""The shared parity fixtures: small model files of every kind and test vectors with their scores.

``write_fixtures(dir)`` trains small models on a seeded synthetic table, writes
``<case>.model.json`` and ``<case>.vectors.json`` (inputs with NaN as ``null``, and the
expected score from the reference scorer :func:`goalmine.models.score_model`). The Rust
crate (``crates/model/tests/parity.rs``), the C++ check (``tests/cpp``) and pytest all
score the same inputs and must agree within 1e-9. ``scripts/make_model_fixtures.py``
rewrites the committed copies in ``crates/model/tests/fixtures``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from goalmine.models._data import holdout_mask
from goalmine.models._file import score_model, to_model_dict
from goalmine.models._gbm import GBM
from goalmine.models._kok_lda import KokLDA
from goalmine.models._logreg import CalibratedLogReg
from goalmine.models._paper_mlp import PaperMLP
from goalmine.testing.synthetic import FEATURES, PAPER_FEATURES, synthetic_shots

#: case name -> (estimator factory, feature list)
CASES: dict[str, tuple[Any, list[str]]] = {
    "mlp": (lambda: PaperMLP(max_epochs=60, random_state=1), FEATURES),
    "mlp_platt": (lambda: PaperMLP(max_epochs=60, calibration="platt", random_state=2), PAPER_FEATURES),
    "lda": (lambda: KokLDA(), ["angle_ball_goalie_target", "dist_ball_goalie"]),
    "logistic": (lambda: CalibratedLogReg(calibration="isotonic", random_state=3), FEATURES),
    "logistic_platt": (lambda: CalibratedLogReg(calibration="platt", random_state=4), PAPER_FEATURES),
    "gbm": (lambda: GBM(learning_rate=0.1, max_iter=15, max_leaf_nodes=8, early_stopping=False, random_state=5),
            FEATURES),
    "gbm_isotonic": (lambda: GBM(learning_rate=0.1, max_iter=10, max_leaf_nodes=6, early_stopping=False,
                                 calibration="isotonic", random_state=6), FEATURES),
}
N_DATA_ROWS = 30


def _special_rows(doc: dict[str, Any], rng: np.random.Generator, base: np.ndarray[Any, Any]) -> list[list[float]]:
    """All-NaN, zeros, huge values, and (for trees) values exactly on split thresholds."""
    n = base.shape[1]
    rows = [[float("nan")] * n, [0.0] * n, [1e6] * n, [-1e6] * n]
    mixed = base[0].copy()
    mixed[rng.random(n) < 0.5] = np.nan
    rows.append(mixed.tolist())
    if doc["kind"] == "gbm":
        tree = doc["params"]["trees"][0]
        for j, leaf in enumerate(tree["is_leaf"]):
            if not leaf and len(rows) < 12:
                r = base[len(rows) % base.shape[0]].copy()
                r[tree["feature"][j]] = tree["threshold"][j]
                rows.append(r.tolist())
    return rows


def make_case(case: str, seed: int = 0) -> tuple[dict[str, Any], dict[str, Any], Any]:
    """``(model_file, vectors, fitted_estimator)`` of one fixture case."""
    factory, features = CASES[case]
    df = synthetic_shots(1500, seed=seed, n_matches=30)
    df = df.loc[~(df.own_goal | df.set_play | df.penalty_shootout)]
    test = holdout_mask(df, seed)
    est = factory()
    x_train = df.loc[~test, features].astype(np.float64)
    est.fit(x_train, df.loc[~test, "goal"].to_numpy())
    doc = to_model_dict(est, name=f"fixture-{case}", training={"fixture": case, "seed": seed})
    base = df.loc[test, features].astype(np.float64).to_numpy()[:N_DATA_ROWS]
    rng = np.random.default_rng(seed + 17)
    inputs = np.vstack([base, np.array(_special_rows(doc, rng, base))])
    expected = score_model(doc, inputs)
    import sklearn

    vectors = {
        "model": f"{case}.model.json",
        "features": features,
        "inputs": [[None if np.isnan(v) else float(v) for v in row] for row in inputs],
        "expected": expected.tolist(),
        "tolerance": 1e-9,
        "generated_with": {"sklearn": sklearn.__version__, "numpy": np.__version__, "seed": seed},
    }
    return doc, vectors, est


def write_fixtures(directory: str | Path, seed: int = 0) -> list[Path]:
    """Writes every case into ``directory``; returns the files written."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    written = []
    for case in CASES:
        doc, vectors, _ = make_case(case, seed)
        for suffix, obj in (("model", doc), ("vectors", vectors)):
            path = d / f"{case}.{suffix}.json"
            path.write_text(json.dumps(obj, indent=1, allow_nan=False) + "\n")
            written.append(path)
    return written


def read_vectors(path: str | Path) -> tuple[np.ndarray[Any, Any], np.ndarray[Any, Any]]:
    """``(inputs with NaN, expected scores)`` of a vectors file."""
    v = json.loads(Path(path).read_text())
    x = np.array([[np.nan if e is None else e for e in row] for row in v["inputs"]], dtype=np.float64)
    return x, np.asarray(v["expected"], dtype=np.float64)
