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

from goalmine import _core, compare, data, logs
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


def test_angle_off_goal_axis_is_hand_computed() -> None:
    # Shot tables put the attacked goal at (+52.5, 0).
    shots = pd.DataFrame({"ball_x": [40.0, 42.5, 52.5, 51.0, 30.0], "ball_y": [0.0, -10.0, 14.0, 1.5, 22.5]})
    got = compare.angle_off_goal_axis(shots, half_length=52.5)
    assert got == pytest.approx([0.0, 45.0, 90.0, 45.0, 45.0], abs=1e-9)
    assert compare.angle_off_goal_axis(shots) == pytest.approx(got)  # the pitch's own half length


def test_a_goalie_counts_as_moving_only_while_an_opponent_has_the_ball_at_its_feet() -> None:
    """Four frames with the ball 13.5 m from the left goal: the goalie running (0.3 m/cycle) or set
    (0.05) while an opponent is 1.0 m from the ball (within the kickable 0.3 + 0.7 + 0.085 m) or 1.2 m
    from it (not); the last frame is a kick-in and counts nowhere."""
    goalie = dict(_core.player_state_bits())["goalie"]
    frames = pd.DataFrame({
        "play_mode": ["play_on", "play_on", "play_on", "kick_in_r"],
        "ball_x": [-40.0] * 4, "ball_y": [5.0] * 4,
        "l1_state": [goalie | 1] * 4, "l1_x": [-51.0] * 4, "l1_y": [0.0] * 4,
        "l1_vx": [0.3, 0.05, 0.3, 0.3], "l1_vy": [0.0] * 4,
        "r2_state": [1] * 4, "r2_x": [-41.0, -41.0, -41.2, -41.0], "r2_y": [5.0] * 4,
        # a disconnected opponent (state 0) parked on the ball holds nothing
        "r3_state": [0] * 4, "r3_x": [-40.0] * 4, "r3_y": [5.0] * 4,
        **{f"r{u}_{v}": [0.0] * 4 for u in (2, 3) for v in ("vx", "vy")},
    })
    params = {"player_size": 0.3, "kickable_margin": 0.7, "ball_size": 0.085}
    samples = compare._goalie_samples(frames, 52.5, goalie, compare._kickable_distance(params))
    assert samples["opponent_on_ball"].tolist() == [True, True, False]
    assert samples["goalie_speed"].tolist() == pytest.approx([0.3, 0.05, 0.3])
    row = compare._goalie_medians(samples, compare.GOALIE_BALL_BINS).set_index("ball_dist").loc["10..15"]
    assert row["frames"] == 3 and row["held_frames"] == 2 and row["moving_when_held"] == pytest.approx(0.5)
    assert row["depth"] == pytest.approx(1.5)
    # A log without server parameters (old formats) falls back to rcssserver 19's: the same 1.085 m.
    assert compare._kickable_distance({}) == pytest.approx(compare._kickable_distance(params)) == pytest.approx(1.085)
    # A heterogeneous type's own margin: type 1 with a 0.9 m margin kicks from 1.285 m, so the
    # opponent 1.2 m from the ball has it too.
    by_type = compare._kickable_by_type(params, [{"id": 0, "kickable_margin": 0.7}, {"id": 1, "kickable_margin": 0.9}])
    assert by_type == pytest.approx({0: 1.085, 1: 1.285})
    hetero = compare._goalie_samples(frames.assign(r2_type=1), 52.5, goalie, 1.085, by_type)
    assert hetero["opponent_on_ball"].tolist() == [True, True, True]
    # A log whose players never move (a format without velocities) tells nothing of the goalie's motion.
    still = frames.assign(l1_vx=0.0)
    row = compare._goalie_medians(compare._goalie_samples(still, 52.5, goalie, 1.085), compare.GOALIE_BALL_BINS)
    assert row.set_index("ball_dist").loc["10..15", "held_frames"] == 2
    assert math.isnan(row.set_index("ball_dist").loc["10..15", "moving_when_held"])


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
    # Real attacks reach the byline: 40 % of the real open-play shots come from 75-90 deg off the goal
    # axis (29 of 73), and score less than those from in front of the goal. And the real
    # goalies wait at rest for the shot: on the move in 2-6 % of the cycles an opponent has the ball
    # 10-25 m from their goal (measured independently with a nearest-attacker-within-1-m rule: 2-7 %).
    angle = {r["bin"]: r for r in doc["angle"]}
    assert list(angle) == ["0..30", "30..45", "45..60", "60..75", "75..90"]
    assert sum(r["real_shots"] for r in angle.values()) == doc["real"]["open_play_shots"] == 73
    assert 0.3 <= angle["75..90"]["real_share"] <= 0.5
    assert angle["75..90"]["real_rate"] < angle["0..30"]["real_rate"]
    real_goalie = {r["ball_dist"]: r for r in doc["real"]["goalie_positions"]}
    for bin_ in ("10..15", "15..20", "20..25"):
        assert real_goalie[bin_]["held_frames"] > 400 and real_goalie[bin_]["moving_when_held"] < 0.1, bin_
    assert doc["real"]["goalie_moving_when_held_within_25m"] < 0.08
    for name in ("index.html", "compare.json", "p_goal_by_reach_margin.png", "shot_distances.png",
                 "goalie_position.png", "p_goal_by_angle.png"):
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


@needs_real
def test_compare_against_an_engine_shots_table_alone_has_angles_but_no_goalie_section(tmp_path: Path) -> None:
    """With only an engine shots table there are no engine frames: the angle table is there for both
    sides, the goalie's motion only for the real one, and the command prints '-' for the engine's."""
    rcg = HELIOS / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz"
    table = tmp_path / "engine.parquet"
    data.write_shots(data.extract([rcg]).shots, table)
    result = CliRunner().invoke(app, ["compare", str(rcg), "--engine-shots", str(table), "--no-replays"])
    assert result.exit_code == 0, result.output
    assert "engine:" in result.output and "goalie on the move in -" in " ".join(result.output.split())
    c = compare.compare([rcg], engine_shots=table, n_boot=10)
    doc = c.to_json_dict()
    assert doc["engine"]["goalie_moving_when_held_within_25m"] is None
    assert doc["real"]["goalie_moving_when_held_within_25m"] is not None
    # The same shots on both sides: the same angle table, shares summing to one.
    for row in doc["angle"]:
        assert row["real_shots"] == row["engine_shots"] and row["real_goals"] == row["engine_goals"]
    assert sum(r["engine_share"] for r in doc["angle"]) == pytest.approx(1.0)
