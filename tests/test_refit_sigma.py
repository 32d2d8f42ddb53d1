"""Shot extraction's ``sigma="refit"`` is the engine's one refit of Kok's law
(``lab::kick_noise_fit``: 5000 kicks from rest, seed 0x53_4947_4d41, spread at 5..40 m), the
same measurement the teams' ``refit`` shoot policies use (crates/team/tests: model_policies)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from goalmine import data, physics, play

LOGS = Path("/work/shared/data/real-logs")
REFIT_TRIALS, REFIT_SEED = 5000, 0x0053_4947_4D41
REFIT_DISTANCES = [5.0 * i for i in range(1, 9)]


def _p_inside_posts(shots: pd.DataFrame, a: float, d_max: float) -> np.ndarray:
    """Kok's P(inside posts), eqs. 6-8, from the shot table's own columns (attack towards +x)."""
    half = 14.02 / 2.0
    out = []
    for bx, by, kd, ty in zip(shots["ball_x"], shots["ball_y"], shots["kick_direction"], shots["target_y"]):
        ux, uy = math.cos(math.radians(kd)), math.sin(math.radians(kd))
        d = math.hypot(52.5 - bx, ty - by)
        sigma = -a * math.log(1.0 - d / d_max) if d < d_max else math.nan
        offs = sorted(ux * (py - by) - uy * (52.5 - bx) for py in (-half, half))
        phi = [0.5 * math.erfc(-o / sigma / math.sqrt(2.0)) for o in offs]
        out.append(phi[1] - phi[0])
    return np.array(out)


def _check(logs: list[Path], profile: str) -> None:
    ex = data.extract(logs, workers=1, sigma="refit")
    assert [f["profile"] for f in ex.files] == [profile] * len(logs)
    fit = physics.kick_noise(profile, REFIT_TRIALS, REFIT_SEED, REFIT_DISTANCES, "kick")
    shots = ex.shots[(ex.shots["own_goal"] == 0) & (ex.shots["penalty_shootout"] == 0)]
    shots = shots[shots["p_inside_posts"].notna() & shots["target_y"].notna()]
    assert len(shots) > 0
    want = _p_inside_posts(shots, fit.fit_a, fit.d_max)
    ok = np.isfinite(want)
    assert ok.sum() > 0
    np.testing.assert_allclose(shots["p_inside_posts"].to_numpy()[ok], want[ok], atol=1e-6)
    # And not Kok's own A: the refit is what was used.
    kok = _p_inside_posts(shots, physics.KOK_A, physics.KOK_D_MAX)
    assert np.nanmax(np.abs(kok - want)) > 1e-3


def test_extraction_refit_is_the_engine_refit_v19() -> None:
    logs = sorted((LOGS / "rcssserver-19").glob("*.rcg*"))[:1]
    if not logs:
        pytest.skip(f"no real logs in {LOGS}")
    _check(logs, "v19")


def test_extraction_refit_is_the_engine_refit_v11(tmp_path: Path) -> None:
    # No real v11 log in the test material: a match of goalmine's engine under v11 rules.
    play.play_match("mid", "strong", seed=3, profile="v11", log_dir=tmp_path, cycles=3000)
    _check(sorted(tmp_path.glob("*.rcg*")), "v11")
