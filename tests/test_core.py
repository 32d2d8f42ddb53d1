"""The Rust extension's plain functions and the Python physics report."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import goalmine
from goalmine import _core
from goalmine.physics import DEFAULT_DISTANCES, KickNoiseReport, kick_noise, kok_sigma


def test_build_profile_and_names() -> None:
    assert _core.build_profile() in ("release", "debug")
    assert _core.profile_names() == ["v19", "v11"]
    assert goalmine.profile_names() == _core.profile_names()


def test_server_params_has_all_entries_with_types() -> None:
    v19, v11 = goalmine.server_params("v19"), goalmine.server_params("v11")
    assert list(v19) == list(v11) and len(v19) > 100
    assert v19["ball_decay"] == pytest.approx(0.94)
    assert v19["ball_speed_max"] == pytest.approx(3.0) and v11["ball_speed_max"] == pytest.approx(2.7)
    assert isinstance(v19["half_time"], int)
    assert all(isinstance(v, (float, int, bool, str)) for v in v19.values())


def test_kick_noise_report_fields() -> None:
    r = kick_noise("v19", trials=300, seed=3)
    assert isinstance(r, KickNoiseReport)
    assert r.distances == DEFAULT_DISTANCES and r.trials == 300 and r.source == "kick"
    assert len(r.std) == len(r.mean) == len(r.reached) == len(r.kok) == len(r.distances)
    assert all(0 < n <= 300 for n in r.reached)
    assert r.v0 == pytest.approx(2.7) and r.d_max == pytest.approx(45.0)
    assert np.allclose(r.refit(), kok_sigma(r.distances, r.fit_a, r.d_max))
    d = r.to_dict()
    assert d["fit"] == {"A": r.fit_a, "D_max": r.d_max}


def test_unreached_distance_is_nan_and_null_in_json() -> None:
    r = kick_noise("v19", trials=20, seed=1, distances=[10.0, 60.0])
    assert r.reached[1] == 0 and math.isnan(r.std[1])
    assert r.to_dict()["std"][1] is None


@given(st.floats(min_value=0.0, max_value=44.0))
def test_kok_sigma_matches_formula(d: float) -> None:
    assert float(kok_sigma(d)) == pytest.approx(-1.88 * math.log(1 - d / 45), abs=1e-12)


@given(st.floats(min_value=0.0, max_value=43.0), st.floats(min_value=0.1, max_value=1.9))
def test_kok_sigma_grows_with_distance(d: float, extra: float) -> None:
    assert kok_sigma(d + extra) > kok_sigma(d)
