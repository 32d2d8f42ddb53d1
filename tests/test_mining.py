"""Shot mining from Python: the feature table, `goalmine.data` (Parquet
schema), `goalmine.analysis` (hand-checked AUCs), and `goalmine extract` /
`goalmine analyze` on the real rcssserver-19 logs (skipped when absent)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
from typer.testing import CliRunner

from goalmine import analysis, data
from goalmine.cli import app
from goalmine.errors import ParamError

REAL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "real-logs"
R19 = REAL / "rcssserver-19"
V6 = R19 / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz"
needs_logs = pytest.mark.skipif(not R19.is_dir(), reason=f"real logs not found at {R19}")


def test_feature_names_are_the_rust_table() -> None:
    names = data.feature_names()
    assert len(names) == 36 and len(set(names)) == 36
    paper = data.paper_feature_names()
    assert paper == names[:24]
    # The paper's 25: 24 raw variables plus the label.
    assert {"ball_x", "goalie_y", "view_angle", "goal_opening_angle", "kick_speed", "target_y",
            "angle_ball_goalie_target", "time", "defenders_in_zone", "defender_6_y"} <= set(paper)
    table = data.feature_table()
    assert list(table["name"]) == names and table["unit"].str.len().min() > 0


def test_oriented_auc_by_hand() -> None:
    y = np.array([0, 0, 1, 1])
    assert analysis.oriented_auc(np.array([1.0, 2.0, 3.0, 4.0]), y) == (1.0, "+")
    # Pairs (pos, neg): (2,1) yes, (2,3) no, (4,1) yes, (4,3) yes -> 3/4.
    assert analysis.oriented_auc(np.array([1.0, 3.0, 2.0, 4.0]), y) == (0.75, "+")
    # Ties count half.
    assert analysis.oriented_auc(np.array([1.0, 1.0, 1.0, 1.0]), y) == (0.5, "+")
    assert analysis.oriented_auc(np.array([4.0, 3.0, 2.0, 1.0]), y) == (1.0, "-")
    auc, direction = analysis.oriented_auc(np.array([1.0, 2.0]), np.array([1, 1]))
    assert np.isnan(auc) and direction == "+"


def _synthetic(n: int = 400, seed: int = 3) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    cols: dict[str, object] = {
        "source": ["synthetic"] * n, "match_id": ["m"] * n, "cycle": np.arange(n, dtype=np.int32),
        "stoppage": np.zeros(n, dtype=np.int32), "left_team": ["A"] * n, "right_team": ["B"] * n,
        "side": ["l"] * n, "shooter_unum": np.full(n, 9, dtype=np.int8), "profile": ["v19"] * n,
    }
    goal = rng.integers(0, 2, n).astype(np.int8)
    for name in data.feature_names():
        cols[name] = rng.normal(size=n)
    cols["goalie_reach_margin"] = goal * 2.0 + rng.normal(size=n) * 0.5   # informative, larger -> goal
    cols["dist_ball_goal_centre"] = -goal * 2.0 + rng.normal(size=n) * 0.5  # informative, smaller -> goal
    x = np.asarray(cols["defender_6_x"], dtype=float)
    x[: n // 2] = np.nan
    cols["defender_6_x"] = x
    cols.update(goal=goal, outcome=np.where(goal == 1, "goal", "caught"), outcome_cycle=np.arange(n, dtype=np.int32) + 5,
                own_goal=np.zeros(n, bool), set_play=np.zeros(n, bool), penalty_shootout=np.zeros(n, bool))
    return data.shots_frame({k: list(v) if not isinstance(v, list) else v for k, v in cols.items()})  # type: ignore[call-overload]


def test_write_read_round_trip_keeps_schema_and_metadata(tmp_path: Path) -> None:
    df = _synthetic(50)
    shots_path, blocked_path = data.write_shots(df, tmp_path / "s.parquet")
    assert blocked_path is None
    back = data.read_shots(shots_path)
    assert list(back.columns) == list(df.columns)
    assert back["cycle"].dtype == np.int32 and back["shooter_unum"].dtype == np.int8 and back["goal"].dtype == np.int8
    assert all(back[n].dtype == np.float64 for n in data.feature_names())
    assert back["own_goal"].dtype == bool
    np.testing.assert_array_equal(back["defender_6_x"].to_numpy(), df["defender_6_x"].to_numpy())
    meta = pq.read_schema(shots_path).metadata
    assert meta[b"goalmine.schema_version"] == b"1"
    assert json.loads(meta[b"goalmine.features"]) == data.feature_names()
    assert json.loads(meta[b"goalmine.paper_features"]) == data.paper_feature_names()
    assert data.feature_names(shots_path) == data.feature_names() == data.feature_names(back)


def test_reading_a_foreign_parquet_file_says_why(tmp_path: Path) -> None:
    p = tmp_path / "other.parquet"
    pd.DataFrame({"a": [1]}).to_parquet(p)
    with pytest.raises(ValueError, match="schema_version"):
        data.read_shots(p)
    with pytest.raises(ValueError, match="missing"):
        data.shots_frame({"cycle": [1]})


def test_univariate_finds_informative_variables_and_orients_them() -> None:
    t = analysis.univariate(_synthetic(), n_boot=200, seed=1).set_index("variable")
    assert t.loc["goalie_reach_margin", "auc"] > 0.9 and t.loc["goalie_reach_margin", "direction"] == "+"
    assert t.loc["dist_ball_goal_centre", "auc"] > 0.9 and t.loc["dist_ball_goal_centre", "direction"] == "-"
    lo, hi = t.loc["goalie_reach_margin", ["auc_lo", "auc_hi"]]
    assert lo <= t.loc["goalie_reach_margin", "auc"] <= hi
    assert t.loc["defender_6_x", "missing_pct"] == 50.0 and t.loc["defender_6_x", "n"] == 200
    assert t.loc["goalie_reach_margin", "selected"]
    # Deterministic for a seed.
    again = analysis.univariate(_synthetic(), n_boot=200, seed=1).set_index("variable")
    pd.testing.assert_frame_equal(t, again)


def test_analyze_writes_the_report(tmp_path: Path) -> None:
    result = analysis.analyze(_synthetic(), tmp_path, n_boot=50)
    for name in ("summary.md", "summary.csv", "index.html"):
        assert (tmp_path / name).is_file()
    assert result.figures and all(p.is_file() for p in result.figures)
    csv = pd.read_csv(tmp_path / "summary.csv")
    assert len(csv) == 36
    html = (tmp_path / "index.html").read_text()
    assert all(p.name in html for p in result.figures)
    assert "winsoris" in (tmp_path / "summary.md").read_text()
    assert set(result.selected) | set(result.dropped) == set(data.feature_names())


def test_bad_options_and_missing_files() -> None:
    with pytest.raises(ParamError):
        data.extract([str(V6)], sigma="nope")
    ex = data.extract(["/nonexistent/x.rcg"])
    assert len(ex.errors) == 1 and len(ex.shots) == 0


@needs_logs
def test_extract_real_logs_goals_and_catches(tmp_path: Path) -> None:
    seen: list[int] = []
    ex = data.extract([R19], workers=2, progress=lambda done, total, path: seen.append(done))
    assert sorted(seen) == [1, 2, 3, 4, 5]
    s = ex.shots
    open_play = s[~s.penalty_shootout & ~s.own_goal & ~s.set_play]
    # 28 open-play goals in the five matches (none an own goal), all detected.
    assert int(open_play.goal.sum()) == 28 == sum(int(f["goals"]) for f in ex.files)
    assert set(s.outcome) <= {"goal", "caught", "out_left", "out_right", "own_goal", "penalty_miss"}
    assert (s.goal == (s.outcome == "goal")).all()
    shootout = s[s.penalty_shootout]
    assert len(shootout) == 7 and int(shootout.goal.sum()) == 6  # 2-4 on penalties
    assert (ex.blocked.touch != "").all()
    # Four of the five logs have their rcl beside them: every detected kick is a kick or tackle command there.
    with_rcl = [f for f in ex.files if f["rcl"]]
    assert len(with_rcl) == 4
    assert all(f["rcl_confirmed"] == f["shots"] + f["blocked"] for f in with_rcl), with_rcl
    assert s.target_y.abs().max() <= 7.01 + 2.0
    shots_path, blocked_path = data.write_shots(s, tmp_path / "shots.parquet", ex.blocked)
    assert blocked_path is not None and blocked_path.name == "shots-blocked.parquet"
    back = data.read_shots(shots_path)
    assert len(back) == len(s) and len(data.read_blocked(shots_path)) == len(ex.blocked)


@pytest.mark.parametrize("reader", ["polars", "duckdb"])
def test_shot_files_read_in_other_parquet_readers(reader: str, tmp_path: Path) -> None:
    """The dataset contract is plain Parquet: polars and DuckDB read every row and the schema's columns."""
    from goalmine import play

    lib = pytest.importorskip(reader)
    s = play.play_tournament_shots(["mid", "strong"], rounds=1, seed=4, workers=2, cycles=1500).shots
    assert len(s) > 0
    shots_path, _ = data.write_shots(s, tmp_path / "shots.parquet")
    if reader == "polars":
        frame = lib.read_parquet(shots_path)
        assert frame.height == len(s) and list(frame.columns) == list(data.read_shots(shots_path).columns)
    else:
        count = lib.connect().execute(f"select count(*), sum(goal) from '{shots_path}'").fetchall()[0]
        assert count == (len(s), int(s.goal.sum()))


@needs_logs
def test_cli_extract_and_analyze(tmp_path: Path) -> None:
    runner = CliRunner()
    out = tmp_path / "shots.parquet"
    r = runner.invoke(app, ["extract", str(V6), "-o", str(out), "--workers", "1"])
    assert r.exit_code == 0, r.output
    assert "goals (label 1)" in r.stdout and out.is_file() and (tmp_path / "shots-blocked.parquet").is_file()
    df = data.read_shots(out)
    assert len(df) == 10 and int(df.goal.sum()) == 6
    r = runner.invoke(app, ["analyze", str(out), "-o", str(tmp_path / "an"), "--bootstrap", "50"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "an" / "index.html").is_file()
    r = runner.invoke(app, ["extract", str(tmp_path / "nothing-here"), "-o", str(out)])
    assert r.exit_code == 2


def test_the_margin_default_and_kok_constants_are_the_rust_ones() -> None:
    import inspect

    from goalmine import _core, physics

    assert f"margin={_core.DEFAULT_MARGIN}" in (_core.extract_files.__text_signature__ or "")
    assert inspect.signature(data.extract).parameters["margin"].default == _core.DEFAULT_MARGIN == 2.0
    # the paper's eq. 6: sigma(d) = -1.88 ln(1 - d / 45)
    assert (physics.KOK_A, physics.KOK_D_MAX) == (_core.KOK_SIGMA_A, _core.KOK_SIGMA_D_MAX) == (1.88, 45.0)


def test_min_goal_line_speed_default_is_the_rust_one() -> None:
    from goalmine import _core

    sig = _core.extract_files.__text_signature__ or ""
    assert f"min_goal_line_speed={data.DEFAULT_MIN_GOAL_LINE_SPEED}" in sig, sig
    with pytest.raises(ParamError):
        data.extract([str(V6)], min_goal_line_speed=float("nan"))


@needs_logs
def test_min_goal_line_speed_drops_the_slow_balls_of_one_log() -> None:
    log = R19 / "20261213193640-HELIOS_A_1-vs-HELIOS_B_4.rcg.gz"
    new, paper = data.extract([log]), data.extract([log], min_goal_line_speed=0.0)
    key = ["side", "shooter_unum", "cycle"]
    gone = paper.shots.merge(new.shots[key], on=key, how="left", indicator=True)
    gone = gone[gone["_merge"] == "left_only"]
    # A long ball from 47 m after kick-off (0.22 m/cycle at the line) and a 1.3 m/cycle ball from 36 m
    # (0.33): both caught, both no kick at the goal; every goal stays.
    assert sorted(gone.cycle.astype(int)) == [47, 2392] and set(gone.outcome) == {"caught"}
    assert int(new.shots.goal.sum()) == int(paper.shots.goal.sum())
    v_line = gone.kick_speed - 0.06 * gone.dist_ball_target
    assert (v_line < data.DEFAULT_MIN_GOAL_LINE_SPEED).all()


def test_selection_needs_data_enough() -> None:
    df = _synthetic(400)
    goal = df["goal"].to_numpy()
    # Perfectly informative where present, but present in only 12 shots (97% missing).
    sparse = np.where(goal == 1, 5.0, -5.0)
    sparse[12:] = np.nan
    # Informative, 85% missing: 60 rows, but under 30 of them goals.
    few = np.where(goal == 1, 1.0, 0.0) + np.linspace(0, 0.1, 400)
    keep = np.zeros(400, bool)
    keep[np.flatnonzero(goal == 1)[:20]] = True
    keep[np.flatnonzero(goal == 0)[:40]] = True
    few[~keep] = np.nan
    df = df.assign(defender_6_x=sparse, defender_5_x=few)
    t = analysis.univariate(df, n_boot=0).set_index("variable")
    assert t.loc["defender_6_x", "auc"] == 1.0 and not t.loc["defender_6_x", "selected"]
    assert t.loc["defender_6_x", "dropped_why"] == "97.0% missing > 90%"
    assert (t.loc["defender_5_x", "n_goal"], t.loc["defender_5_x", "n_no_goal"]) == (20, 40)
    assert t.loc["defender_5_x", "auc"] == 1.0 and not t.loc["defender_5_x", "selected"]
    assert t.loc["defender_5_x", "dropped_why"] == "20 rows in a class < 30"
    assert t.loc["goalie_reach_margin", "selected"] and t.loc["goalie_reach_margin", "dropped_why"] == ""
    # The AUC test alone (the old rule): both are kept.
    old = analysis.univariate(df, n_boot=0, max_missing=1.0, min_class_rows=0).set_index("variable")
    assert old.loc["defender_6_x", "selected"] and old.loc["defender_5_x", "selected"]
    with pytest.raises(ValueError):
        analysis.univariate(df, max_missing=1.5)


def test_summary_states_the_selection_rule(tmp_path: Path) -> None:
    analysis.analyze(_synthetic(), tmp_path, n_boot=0, max_missing=0.8, min_class_rows=25)
    md = (tmp_path / "summary.md").read_text()
    assert "at most 80% of its values are missing" in md and "at least 25 rows" in md
    assert "dropped_why" in pd.read_csv(tmp_path / "summary.csv").columns
