"""Portable model files: round trip, validation errors, the shared parity fixtures, the dataset contract."""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import goalmine.models as gm
from goalmine import testing
from goalmine.testing.model_fixtures import CASES, read_vectors
from goalmine.testing.model_fixtures import make_case as _make_case

make_case = functools.lru_cache(maxsize=None)(_make_case)  # each case is trained once per session

FIXTURES = Path(__file__).resolve().parent.parent / "crates" / "model" / "tests" / "fixtures"
#: relative tolerance for regenerated fixture inputs (see docs/DETERMINISM.md)
INPUT_RTOL = 1e-12
#: absolute floor for values near zero (the inputs are metres, degrees and counts of order 1-100)
INPUT_ATOL = 1e-12


@pytest.fixture(scope="module")
def shots_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("shots") / "shots.parquet"
    testing.write_shots(testing.synthetic_shots(1200, seed=4, n_matches=24), path)
    return path


@pytest.mark.parametrize("case", list(CASES))
def test_file_scores_equal_the_estimator(case: str, tmp_path: Path) -> None:
    doc, vectors, est = make_case(case)
    path = tmp_path / "m.json"
    path.write_text(json.dumps(doc))
    loaded = gm.load_model(path)
    x, expected = read_vectors_from(vectors)
    import pandas as pd

    frame = pd.DataFrame(x, columns=vectors["features"])
    np.testing.assert_allclose(gm.score_model(loaded, x), est.predict_proba(frame)[:, 1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(gm.score_model(loaded, x), expected, rtol=0, atol=0)


def read_vectors_from(v: dict[str, Any]) -> tuple[np.ndarray[Any, Any], np.ndarray[Any, Any]]:
    x = np.array([[np.nan if e is None else e for e in row] for row in v["inputs"]], dtype=np.float64)
    return x, np.asarray(v["expected"])


@pytest.mark.parametrize("case", list(CASES))
def test_committed_fixtures_score_as_python(case: str) -> None:
    doc = gm.load_model(FIXTURES / f"{case}.model.json")
    x, expected = read_vectors(FIXTURES / f"{case}.vectors.json")
    assert np.isnan(x).any()
    np.testing.assert_allclose(gm.score_model(doc, x), expected, rtol=0, atol=1e-9)


@pytest.mark.parametrize("case", list(CASES))
def test_fixtures_regenerate_identically(case: str) -> None:
    import sklearn

    committed = json.loads((FIXTURES / f"{case}.vectors.json").read_text())
    if committed["generated_with"]["sklearn"] != sklearn.__version__:
        pytest.skip(f"fixtures were made with scikit-learn {committed['generated_with']['sklearn']}")
    _, vectors, _ = make_case(case)
    # The inputs pass through numpy's SIMD transcendental kernels (chosen by CPU) and libm, so a
    # regeneration on another CPU may differ in the last bits: compare to INPUT_RTOL/INPUT_ATOL, which a real
    # change of the generator (another seed, another formula, another row) exceeds by many orders.
    got, want = read_vectors_from(vectors)[0], read_vectors_from(committed)[0]
    assert got.shape == want.shape
    np.testing.assert_array_equal(np.isnan(got), np.isnan(want))
    np.testing.assert_allclose(got, want, rtol=INPUT_RTOL, atol=INPUT_ATOL, equal_nan=True)
    # Retraining on inputs that differ in the last bits moves the scores far less than the
    # scorer's own parity tolerance.
    np.testing.assert_allclose(vectors["expected"], committed["expected"], rtol=0, atol=1e-9)


def test_the_regeneration_check_catches_a_real_change() -> None:
    """The tolerance above is not so loose that a changed generator would pass."""
    committed = read_vectors(FIXTURES / "mlp.vectors.json")[0]
    other_seed = read_vectors_from(_make_case("mlp", seed=1)[1])[0]
    assert not np.allclose(other_seed, committed, rtol=INPUT_RTOL, atol=INPUT_ATOL, equal_nan=True)
    one_ulp_off = np.nextafter(committed, np.inf)
    np.testing.assert_allclose(one_ulp_off, committed, rtol=INPUT_RTOL, atol=INPUT_ATOL, equal_nan=True)
    nudged = committed.copy()
    nudged[3, 0] *= 1 + 1e-9  # a change far below any physical meaning still fails
    assert not np.allclose(nudged, committed, rtol=INPUT_RTOL, atol=INPUT_ATOL, equal_nan=True)


def _logistic_doc() -> dict[str, Any]:
    return json.loads((FIXTURES / "logistic_platt.model.json").read_text())


@pytest.mark.parametrize("edit, kind, text", [
    (lambda d: d.update(format_version=2), "unsupported_version", "format_version 2 is not supported"),
    (lambda d: d.update(kind="svm"), "unknown_kind", "unknown kind 'svm'"),
    (lambda d: d["params"].pop("coef"), "missing_field", "'params.coef'"),
    (lambda d: d["params"].update(coef=[1.0]), "shape_mismatch", "params.coef"),
    (lambda d: d["preprocessing"]["scale"].__setitem__(0, 0.0), "bad_field", "preprocessing.scale"),
    (lambda d: d["output"].update(link="identity"), "bad_field", "output"),
    (lambda d: d["features"].append(d["features"][0]), "bad_field", "features repeat"),
])
def test_bad_files_name_what_is_wrong(edit: Any, kind: str, text: str, tmp_path: Path) -> None:
    doc = _logistic_doc()
    edit(doc)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(gm.ModelFileError, match=text) as info:
        gm.load_model(path)
    assert info.value.kind == kind
    assert str(path) in str(info.value)


def test_not_json_and_missing_file(tmp_path: Path) -> None:
    p = tmp_path / "x.json"
    p.write_text("{\"format_version\": 1,")
    with pytest.raises(gm.ModelFileError, match="not JSON") as info:
        gm.load_model(p)
    assert info.value.kind == "model_file_not_json"
    with pytest.raises(gm.ModelFileError) as info:
        gm.load_model(tmp_path / "none.json")
    assert info.value.kind == "model_file_unreadable"


def test_missing_features_all_named() -> None:
    doc = gm.load_model(FIXTURES / "mlp.model.json")
    available = [f for f in doc["features"] if f not in ("goalie_x", "p_inside_posts")]
    with pytest.raises(gm.ModelFileError, match="2 feature\\(s\\) the data lacks: goalie_x, p_inside_posts"):
        gm.check_features(doc, available)


def test_gbm_export_structure() -> None:
    doc = gm.load_model(FIXTURES / "gbm.model.json")
    tree = doc["params"]["trees"][0]
    assert doc["preprocessing"] is None and tree["is_leaf"].count(True) >= 2
    for j, leaf in enumerate(tree["is_leaf"]):
        if not leaf:
            assert tree["left"][j] > j and tree["right"][j] > j


# -- the dataset contract ------------------------------------------------------------------------


def test_read_shots_and_feature_sets(shots_file: Path) -> None:
    data = gm.read_shots(shots_file)
    assert data.features[:2] == ["ball_x", "ball_y"]
    assert gm.resolve_features("all", data) == data.features
    selected = gm.resolve_features("selected", data)
    assert "time" not in selected and len(selected) == len(data.paper_features) - 1
    assert gm.resolve_features("kok", data) == list(gm.KOK_FEATURES)
    assert gm.resolve_features("ball_x, target_y", data) == ["ball_x", "target_y"]
    with pytest.raises(gm.DatasetError, match="unknown feature\\(s\\): nope"):
        gm.resolve_features("ball_x,nope", data)
    usable = data.usable()
    assert len(usable) < len(data.frame)
    assert not (usable.own_goal | usable.set_play | usable.penalty_shootout).any()


def test_stored_selection_wins(tmp_path: Path) -> None:
    p = tmp_path / "s.parquet"
    testing.write_shots(testing.synthetic_shots(50, seed=1, n_matches=3), p, selected=["ball_x", "kick_speed"])
    assert gm.resolve_features("selected", gm.read_shots(p)) == ["ball_x", "kick_speed"]


def test_contract_errors(tmp_path: Path) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    df = testing.synthetic_shots(20, seed=1, n_matches=2)
    table = pa.Table.from_pandas(df, preserve_index=False)
    p = tmp_path / "v2.parquet"
    pq.write_table(table.replace_schema_metadata({b"goalmine.schema_version": b"2"}), p)
    with pytest.raises(gm.DatasetError, match="schema_version is '2'"):
        gm.read_shots(p)
    p2 = tmp_path / "nofeat.parquet"
    pq.write_table(table.replace_schema_metadata({b"goalmine.schema_version": b"1"}), p2)
    with pytest.raises(gm.DatasetError, match="'goalmine.features' is missing"):
        gm.read_shots(p2)
    p3 = tmp_path / "lack.parquet"
    testing.write_shots(df.drop(columns=["kick_speed"]), p3)
    with pytest.raises(gm.DatasetError, match="columns missing: kick_speed"):
        gm.read_shots(p3)
    with pytest.raises(gm.DatasetError, match="no such shot file"):
        gm.read_shots(tmp_path / "none.parquet")


def test_kok_features_by_hand() -> None:
    import pandas as pd

    df = pd.DataFrame({"ball_x": [40.0, 40.0], "ball_y": [0.0, 0.0], "goalie_x": [50.0, np.nan],
                       "goalie_y": [0.0, np.nan], "target_y": [12.5, 0.0]})
    out = gm.add_kok_features(df)
    # goalie straight ahead, target at (52.5, 12.5): 45 degrees; distance 10
    assert out["angle_ball_goalie_target"].iloc[0] == pytest.approx(45.0)
    assert out["dist_ball_goalie"].iloc[0] == pytest.approx(10.0)
    assert out[list(gm.KOK_FEATURES)].iloc[1].isna().all()
    assert "angle_ball_goalie_target" not in df.columns


def test_holdout_by_match() -> None:
    df = testing.synthetic_shots(2000, seed=2, n_matches=40)
    mask = gm.holdout_mask(df, seed=5)
    keys = gm.match_keys(df)
    assert not set(keys[mask]) & set(keys[~mask])
    assert len(set(keys[mask])) == 10
    np.testing.assert_array_equal(mask, gm.holdout_mask(df, seed=5))
    assert not np.array_equal(mask, gm.holdout_mask(df, seed=6))
    with pytest.raises(gm.DatasetError, match="at least 2 matches"):
        gm.holdout_mask(df.assign(match_id="one"), seed=0)


def test_train_leaves_the_test_matches_out(shots_file: Path) -> None:
    data = gm.read_shots(shots_file)
    est, doc = gm.train(data, "kok-lda", seed=3)
    test = data.usable()[gm.holdout_mask(data.usable(), 3)]
    assert not set(doc["training"]["train_matches"]) & set(gm.match_keys(test))
    assert doc["features"] == list(gm.KOK_FEATURES)
    assert doc["training"]["rows"] + len(test) == len(data.usable())


@pytest.fixture(scope="module")
def fitted_cases() -> dict[str, tuple[dict[str, Any], Any, list[str]]]:
    out = {}
    for case in ("mlp", "lda", "logistic", "gbm_isotonic"):
        doc, vectors, est = make_case(case)
        out[case] = (doc, est, vectors["features"])
    return out


def test_reference_scorer_equals_estimator_on_random_inputs(
        fitted_cases: dict[str, tuple[dict[str, Any], Any, list[str]]]) -> None:
    from hypothesis import given, settings
    from hypothesis import strategies as st

    import pandas as pd

    value = st.one_of(st.just(float("nan")), st.floats(-200, 200, allow_nan=False))

    @settings(max_examples=60, deadline=None)
    @given(st.data())
    def check(data: Any) -> None:
        case = data.draw(st.sampled_from(sorted(fitted_cases)))
        doc, est, features = fitted_cases[case]
        row = data.draw(st.lists(value, min_size=len(features), max_size=len(features)))
        x = np.array([row], dtype=np.float64)
        want = est.predict_proba(pd.DataFrame(x, columns=features))[:, 1]
        np.testing.assert_allclose(gm.score_model(doc, x), want, rtol=0, atol=1e-12)

    check()
