"""``goalmine compare``: the engine next to real logs, checked against hand-computed values, the real
logs' own command logs, and the real figures measured independently with the same detector."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from goalmine import compare, data, logs
from goalmine.cli import app

REAL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "real-logs"
HELIOS = REAL / "rcssserver-19"
CYRUS = REAL / "cyrus-vs-helios"
needs_real = pytest.mark.skipif(not HELIOS.is_dir() or not CYRUS.is_dir(), reason=f"real logs not found at {REAL}")


def test_wilson_interval_is_the_formula() -> None:
    k, n, z = 7, 27, 1.959963984540054
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    lo, hi = compare.wilson_interval(k, n)
    assert lo == pytest.approx(centre - half, abs=1e-9) and hi == pytest.approx(centre + half, abs=1e-9)
    assert compare.wilson_interval(11, 11)[1] == pytest.approx(1.0)
    assert all(math.isnan(v) for v in compare.wilson_interval(0, 0))


def _shots(margins: list[float], goals: list[int], **flags: list[bool]) -> pd.DataFrame:
    n = len(margins)
    return pd.DataFrame({"goalie_reach_margin": margins, "goal": goals,
                         "own_goal": flags.get("own_goal", [False] * n), "set_play": flags.get("set_play", [False] * n),
                         "penalty_shootout": [False] * n})


def test_goal_rates_bin_right_closed_and_skip_set_plays_and_missing() -> None:
    shots = _shots([-3.0, -1.0, -0.5, 1.0, 1.5, 2.0, float("nan"), 5.0],
                   [0, 1, 1, 0, 1, 1, 1, 0], set_play=[False] * 7 + [True])
    rates = compare.goal_rates(shots, "goalie_reach_margin", compare.COARSE_REACH_BINS)
    assert rates["bin"].tolist() == ["<= -1", "-1..1", "> 1"]
    # -1 belongs to "<= -1", 1 to "-1..1"; the NaN margin and the set play count nowhere.
    assert rates["shots"].tolist() == [2, 2, 2] and rates["goals"].tolist() == [1, 1, 2]
    assert rates["rate"].tolist() == [0.5, 0.5, 1.0]


def _model_file(tmp_path: Path) -> dict[str, Any]:
    """A logistic model file on one variable: P(goal) = sigmoid(0.5 * goalie_reach_margin)."""
    import goalmine.models as gm

    x = np.linspace(-6, 6, 400).reshape(-1, 1)
    est = gm.CalibratedLogReg(calibration="none").fit(pd.DataFrame(x, columns=["goalie_reach_margin"]),
                                                      (np.arange(400) % 2).astype(int))
    doc = gm.to_model_dict(est, name="probe")
    doc["preprocessing"] = {"impute": [0.0], "mean": [0.0], "scale": [1.0]}
    doc["params"]["coef"], doc["params"]["intercept"] = [0.5], 0.0
    return doc


def test_calibration_of_a_model_on_its_own_outcomes_is_within_chance(tmp_path: Path) -> None:
    doc = _model_file(tmp_path)
    rng = np.random.default_rng(3)
    m = rng.uniform(-6, 6, 300)
    p = 1 / (1 + np.exp(-0.5 * m))
    shots = _shots(m.tolist(), (rng.random(300) < p).astype(int).tolist())
    cal = compare.model_calibration(doc, shots, seed=1)
    assert cal["mean_predicted"] == pytest.approx(p.mean(), abs=1e-6)
    assert cal["shots"] == 300 and 0.0 < cal["ece_chance_95"] < 0.15
    assert cal["ece"] <= cal["ece_chance_95"] * 1.5
    # the same model against outcomes that all missed: far above what chance allows
    missed = compare.model_calibration(doc, _shots(m.tolist(), [0] * 300), seed=1)
    assert missed["observed_rate"] == 0.0 and missed["ece"] > 3 * missed["ece_chance_95"]


@needs_real
def test_restarts_counted_from_the_game_log_equal_the_referee_calls_of_the_command_log() -> None:
    rcg = HELIOS / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz"
    matches, _ = compare.log_statistics([rcg])
    calls = logs.read_rcl(rcg.with_name(rcg.name.replace(".rcg", ".rcl"))).referee["text"].astype(str)
    for name, prefixes in compare.RESTARTS:
        assert matches.loc[0, name] == int(calls.map(lambda t, p=prefixes: t.startswith(p)).sum()), name
    info = logs.info(rcg)
    assert matches.loc[0, "goals"] == sum(info["score"]) == 6 and matches.loc[0, "tackles"] == info["tackles"]


@needs_real
def test_real_helios_goalie_stands_near_its_line_and_post() -> None:
    """Medians measured independently on helios-base matches: about 1.3-1.5 m off the line and |y| 6.6-6.7
    m while the ball is 10-25 m away (an engine goalie of today stands 3-5 m out near the middle)."""
    _, goalie = compare.log_statistics(data.expand_log_paths([HELIOS]))
    near = goalie[goalie["ball_dist"].isin(["10..15", "15..20", "20..25"])]
    assert (near["frames"] > 300).all()
    assert near["depth"].between(1.0, 2.0).all() and near["goalie_abs_y"].between(6.0, 7.2).all()


@needs_real
def test_compare_cli_on_the_shared_real_logs(tmp_path: Path) -> None:
    out = tmp_path / "cmp"
    result = CliRunner().invoke(app, ["compare", str(HELIOS), str(CYRUS), "--engine-teams", "mid", "--rounds", "1",
                                      "--cycles", "400", "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    # The same detector and variables as the independent measurement of the 9 shared matches.
    real = {r["bin"]: (r["real_goals"], r["real_shots"]) for r in doc["reach_coarse"]}
    assert real == {"<= -1": (7, 27), "-1..1": (31, 34), "> 1": (11, 11)}
    assert doc["real"]["logs"] == 9 and doc["engine"]["logs"] == 2
    assert {c["check"] for c in doc["checks"]} <= {"reach margin <= -1", "reach margin -1..1",
                                                                 "reach margin > 1"}
    for name in ("index.html", "compare.json", "p_goal_by_reach_margin.png", "shot_distances.png",
                 "goalie_position.png"):
        assert (out / name).stat().st_size > 0, name
    assert len(list((out / "engine-logs").glob("*.rcg.gz"))) == 2
    page = (out / "index.html").read_text()
    assert "P(goal) by the goalie" in page
    # one replay a side, of its match with the most shots, linked from the page
    sides = {r["side"]: r for r in doc["replays"]}
    assert set(sides) == {"real", "engine"}
    real_most = max(doc["real"]["matches"], key=lambda m: m["shots"])
    assert sides["real"]["log"] == real_most["log"] and sides["real"]["shots"] >= 1
    for r in sides.values():
        assert (out / r["page"]).stat().st_size > 100_000 and f"src='{r['page']}'" in page
    # Run again into the same directory with other seeds: only this run's engine matches count.
    again = CliRunner().invoke(app, ["compare", str(HELIOS), "--engine-teams", "mid", "--rounds", "1",
                                     "--cycles", "400", "--seed", "9", "-o", str(out), "--json", "--no-replays"])
    assert again.exit_code == 0, again.output
    assert json.loads(again.stdout)["engine"]["logs"] == 2


def test_compare_without_logs_or_an_engine_side_says_so(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["compare", str(tmp_path), "--engine-shots", str(tmp_path / "x.parquet")])
    assert result.exit_code == 2 and "no real game logs" in result.output and "Traceback" not in result.output
    (tmp_path / "a.rcg").write_text("ULG5\n")
    result = CliRunner().invoke(app, ["compare", str(tmp_path)])
    assert result.exit_code == 2 and "nothing to compare with" in result.output
