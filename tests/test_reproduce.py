"""Live shot mining in tournaments, the detector's quality against the teams' intents, and
``goalmine reproduce`` (every step up to the evaluation on a tiny configuration)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from goalmine import data, logs, play, reproduce
from goalmine.detection import detection_quality
from goalmine.cli import app

SHORT = "2000"


# -- tournament --shots ---------------------------------------------------------------------------


def test_tournament_shots_writes_the_dataset(runner: CliRunner, tmp_path: Path) -> None:
    out, shots = tmp_path / "m.parquet", tmp_path / "shots.parquet"
    result = runner.invoke(app, ["tournament", "--teams", "mid,strong", "--rounds", "2", "--workers", "2",
                                 "--seed", "3", "--cycles", SHORT, "-o", str(out), "--shots", str(shots)])
    assert result.exit_code == 0, result.output
    assert "precision" in result.output and "recall" in result.output
    df = data.read_shots(shots)
    assert df.attrs["goalmine.schema_version"] == data.SCHEMA_VERSION
    assert list(df.columns[:9]) == ["source", "match_id", "cycle", "stoppage", "left_team", "right_team", "side",
                                    "shooter_unum", "profile"]
    assert set(data.feature_names()) <= set(df.columns)
    assert len(df) > 0, "four 2000-cycle mid/strong matches have shots"
    # Provenance: one source per match, in match order; preset names; the profile.
    order = [int(s.split(":")[1]) for s in df["source"]]
    assert order == sorted(order)
    assert set(df["source"]) <= {f"match:{i}" for i in range(4)}
    assert all(m.startswith(f"{int(s.split(':')[1]):04d}-") for s, m in zip(df["source"], df["match_id"]))
    assert set(df["left_team"]) | set(df["right_team"]) <= {"mid", "strong"}
    assert (df["profile"] == "v19").all()
    blocked = data.read_blocked(shots)
    assert "touch" in blocked.columns
    # The per-match rows are the same as without --shots (same matches).
    plain = tmp_path / "plain.parquet"
    again = runner.invoke(app, ["tournament", "--teams", "mid,strong", "--rounds", "2", "--workers", "1",
                                "--seed", "3", "--cycles", SHORT, "-o", str(plain)])
    assert again.exit_code == 0, again.output
    pd.testing.assert_frame_equal(pd.read_parquet(plain), pd.read_parquet(out))


def test_live_shots_equal_the_shots_extracted_from_the_logs(tmp_path: Path) -> None:
    """The independent check of the live path: the same matches written as logs and extracted
    by ``goalmine extract`` give the same shots and variables."""
    live = play.play_tournament_shots(["mid", "strong"], rounds=1, seed=11, workers=2, cycles=1000,
                                      log_dir=tmp_path / "logs")
    ex = data.extract([tmp_path / "logs"], workers=1)
    assert len(live.shots) == len(ex.shots) > 0
    ids = ["cycle", "side", "shooter_unum", "goal", "outcome", "set_play"]
    a = live.shots.sort_values(["source", "cycle"]).reset_index(drop=True)
    b = ex.shots.assign(src=ex.shots["source"].map(lambda p: int(Path(p).name[:4]))).sort_values(
        ["src", "cycle"]).reset_index(drop=True)
    assert a["match_id"].str[:4].astype(int).tolist() == b["src"].tolist()
    pd.testing.assert_frame_equal(a[ids], b[ids])
    # The logs keep 4 decimals of each position (rcssserver's text precision): the variables agree to that.
    names = data.feature_names()
    pd.testing.assert_frame_equal(a[names], b[names], check_exact=False, atol=0.02, rtol=0.005)
    assert len(live.blocked) == len(ex.blocked)


# -- detection quality on a hand-built match -------------------------------------------------------


def _hand_built() -> tuple[list[dict[str, Any]], pd.DataFrame]:
    # seq == time + 1 here; intents: A goal, B blocked, C caught but wide, D out after a parry, E no kick.
    intents = {
        "seq": [101, 201, 301, 401, 501], "time": [100, 200, 300, 400, 500],
        "side": ["l", "r", "l", "r", "l"], "unum": [10, 9, 11, 10, 8],
        "target_x": [52.5, -52.5, 52.5, -52.5, 52.5], "target_y": [2.0, 1.0, 5.0, -3.0, 0.0],
        "speed": [2.5] * 5,
    }
    # What the detector judged of each (goalmine_mining::KickFate): A from (40, 0) with (1, 0.1), path_y
    # 1.25 at 0.25 x |v| on the line; C's path 12.5 is wide of the posts + 2 m; D (right side) at 3.5.
    nan = float("nan")
    fates = {
        "fate": ["goal", "blocked", "caught", "out_right", "no_kick"], "shot": [True, False, True, True, False],
        "touch": ["", "kick", "", "", ""], "kick_seq": [101, 201, 301, 401, 501],
        "fate_seq": [120, 206, 311, 420, 501], "path_y": [1.25, 0.0, 12.5, 3.5, nan],
        "within_margin": [True, True, False, True, False],
        "line_speed": [float(np.hypot(1, 0.1)) * 0.25, -0.35, float(np.sqrt(2)) * 0.25, 0.25, nan],
        "goal_directed": [False, False, False, False, False],
    }
    live = [{"index": 0, "source": "match:0", "match_id": "0000-x-vs-y", "frames": 600, "intents": intents,
             "fates": fates}]
    shots = pd.DataFrame({
        "source": ["match:0"] * 3, "side": ["l", "r", "l"], "shooter_unum": [10, 10, 7], "cycle": [100, 400, 550],
        "target_y": [1.25, 3.5, 0.0], "outcome": ["goal", "out_right", "caught"], "own_goal": [False] * 3,
        "set_play": [True, False, False],
    })
    return live, shots


def test_intent_fates_are_the_detector_s_with_the_intents_normalised() -> None:
    live, _ = _hand_built()
    fates = play.intent_fates(live[0])
    assert fates["fate"].tolist() == live[0]["fates"]["fate"]
    assert fates["shot"].tolist() == [True, False, True, True, False]
    np.testing.assert_allclose(fates["target_y"], [2.0, -1.0, 5.0, 3.0, 0.0])  # normalised: right side flipped
    np.testing.assert_allclose(fates["path_y"].iloc[:4], [1.25, 0.0, 12.5, 3.5])
    assert fates["time"].tolist() == [100, 200, 300, 400, 500] and fates["kick_seq"].tolist()[0] == 101


def test_detection_quality_explains_a_miss_by_the_goal_line_speed() -> None:
    live, shots = _hand_built()
    # Without A's shot: A (0.25 m/cycle at the line) was dropped by the detector's goal-line speed test.
    q = detection_quality(live, shots.iloc[1:], min_goal_line_speed=0.5)
    assert q.missed["ball slower than 0.5 m/cycle at the goal line (min_goal_line_speed)"] == 1
    q = detection_quality(live, shots.iloc[1:], min_goal_line_speed=0.0)
    assert "no record, path within the posts + 2 m" in q.missed


def test_detection_quality_on_a_hand_built_match() -> None:
    live, shots = _hand_built()
    q = detection_quality(live, shots)
    assert (q.intents, q.outcome_intents, q.detected, q.matched) == (5, 3, 3, 2)
    assert q.precision == pytest.approx(2 / 3)
    assert q.recall == pytest.approx(2 / 3)           # C was missed ...
    assert q.recall_goal_directed == pytest.approx(1.0)  # ... but its path was wide of the posts + 2 m
    assert q.raw_recall == pytest.approx(2 / 5)
    assert q.outcome_agreement == pytest.approx(1.0)
    # |1.25 - 2.0| and |3.5 - 3.0|
    assert q.target_error_mean == pytest.approx(0.625)
    assert q.path_error_max == pytest.approx(0.0)
    assert list(q.missed) == ["path wide of the posts + 2 m at the kick (not goal-directed by the paper's rule)"]
    assert q.unmatched == {"open-play kick not made to shoot (caught)": 1}
    assert q.fates == {"goal": 1, "blocked": 1, "caught": 1, "out_right": 1, "no_kick": 1}
    assert q.precision_by_outcome == {"caught": 0.0, "goal": 1.0, "out": 1.0}
    assert "precision 0.667" in q.line()
    json.dumps(q.to_dict())


def test_detection_quality_in_engine_matches() -> None:
    """On real engine matches: the detector's target_y is the kicked ball's path, every outcome
    intent heading within the posts + 2 m is found, and a detected shot's outcome is its intent's fate
    (one judge)."""
    live = play.play_tournament_shots(["mid", "strong"], rounds=1, seed=2, workers=2)
    q = detection_quality(live.live, live.shots, live.blocked)
    assert q.intents > 10 and q.detected > 5
    assert q.path_error_max < 1e-9
    assert q.recall_goal_directed >= 0.95
    assert q.outcome_agreement == 1.0
    # An intent the detector found as a shot passed its candidate test.
    found = q.pairs.loc[q.pairs["detected"]]
    assert found["goal_directed"].all()


# -- reproduce -----------------------------------------------------------------------------------


def test_reproduce_tiny_run_writes_the_report(tmp_path: Path) -> None:
    steps: list[str] = []

    def progress(description: str, total: int | None) -> Any:
        steps.append(description)
        return lambda done: None

    res = reproduce.run(reproduce.tiny_config(), tmp_path / "r", progress=progress)
    assert res.index == tmp_path / "r" / "index.html"
    page = res.index.read_text()
    for text in ("0.941", "0.740", "precision", "Univariate", "paper-mlp", "kok-lda", "logreg", "gbm",
                 "goalmine reproduce", "evaluation/roc.png", "analysis/index.html"):
        assert text in page, text
    for sub in ("tournament/shots.parquet", "tournament/intents.parquet", "analysis/index.html",
                "evaluation/index.html", "models/paper-mlp.json", "summary.json"):
        assert (tmp_path / "r" / sub).exists(), sub
    assert res.shots == len(data.read_shots(tmp_path / "r" / "tournament" / "shots.parquet"))
    assert res.matches == 8
    assert {r["model"] for r in res.evaluation} >= {"paper-mlp", "kok-lda", "logreg", "gbm"}
    assert res.best_learner in {"kok-lda", "logreg", "gbm"}
    assert any(s.startswith("(a) tournament") for s in steps) and any(s.startswith("(c)") for s in steps)
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["config"]["seed"] == 0 and summary["shots"] == res.shots
    # the best and worst scored shots replayed: their matches played again are the same matches
    assert [r["label"] for r in res.shot_replays] == ["best", "worst"]
    assert res.shot_replays[0]["score"] > res.shot_replays[1]["score"]
    for r in res.shot_replays:
        assert "#shot=" in r["page"], "the replayed match has the shot at the same cycle"
        assert (tmp_path / "r" / r["page"].split("#")[0]).is_file() and r["page"].replace("&", "&amp;") in page


def test_reproduce_defaults_are_sized_for_the_paper() -> None:
    full, quick = reproduce.ReproduceConfig.full(), reproduce.ReproduceConfig.quick()
    n = len(full.teams)
    assert full.rounds * n * (n - 1) * 6 >= 5000, "at ~8 shots per match the full run has >= 5000 shots"
    assert full.experiment_matches == 100 and quick.experiment_matches < 100
    assert quick.command().startswith("goalmine reproduce --quick")


def test_reproduce_experiments_go_through_the_runner_api(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The experiment step calls goalmine.experiment.run.run_experiment(a, b, *, team, matches,
    profile, workers, seed, progress) (here a stand-in that plays no match) with the policies
    named as that API names them, and puts Table 2 in the report."""
    from goalmine import experiment
    from goalmine.experiment import run as runner

    calls: list[dict[str, Any]] = []

    def run_experiment(a: str, b: str, *, team: str = "mid", matches: int = 100, profile: str = "v19",
                       workers: int | None = None, seed: int = 0, progress: Any = None) -> pd.DataFrame:
        calls.append({"a": a, "b": b, "team": team, "matches": matches, "seed": seed})
        rows = []
        for k, (pair, s, side) in enumerate(experiment.paired_seeds(matches, seed)):
            # goals_b 50: a score no real match reaches, so the replay's check must refuse these rows.
            rows.append({"pair": pair, "seed": s, "a_side": side, "goals_a": k % 3, "goals_b": 50,
                         "kicks_a": 3, "kicks_b": 2})
            if progress is not None:
                progress(k + 1, matches)
        return pd.DataFrame(rows)

    monkeypatch.setattr(runner, "run_experiment", run_experiment)
    # A novice side in the tiny tournament: its goalie concedes enough goals for every model to train,
    # and six rounds give the analysis its 30 shots of each class (four gave 24 misses once the
    # goalie's restarts stopped going into touch).
    config = reproduce.tiny_config(teams=("novice", "strong"), rounds=6, run_experiments=True, experiment_matches=4,
                                   seed=3)
    res = reproduce.run(config, tmp_path / "r")
    # experiment 1, experiment 2, then experiment 1 with Kok's four other thresholds
    assert [c["matches"] for c in calls] == [4] * 6 and all(c["seed"] == 3 and c["team"] == "mid" for c in calls)
    mlp = str((tmp_path / "r" / "models" / "paper-mlp.json").resolve())
    lda = (tmp_path / "r" / "models" / "kok-lda.json").resolve()
    assert calls[0]["a"] == f"paper:{mlp}"
    assert calls[0]["b"] == f"kok:{lda}?threshold=0.5"
    assert [c["b"] for c in calls[2:]] == [f"kok:{lda}?threshold={t}" for t in ("0.6", "0.7", "0.8", "0.9")]
    assert all(c["a"] == f"paper:{mlp}" for c in calls[2:])
    assert [r["threshold"] for r in res.kok_sweep] == [0.5, 0.6, 0.7, 0.8, 0.9]
    assert res.kok_sweep[0]["dir"] == "experiment1" and res.kok_sweep[1]["dir"] == "kok-sweep/threshold-0.6"
    assert calls[1]["a"] == f"paper:{(tmp_path / 'r' / 'models' / (res.best_learner + '.json')).resolve()}"
    assert calls[1]["b"] == f"paper:{mlp}"
    assert set(res.experiments) == {"experiment1", "experiment2"}
    assert res.experiments["experiment1"]["results"]["a"]["goals"] == 0 + 1 + 2 + 0
    page = res.index.read_text()
    assert "Experiment 1" in page and "Experiment 2" in page and "Verdict" in page
    assert "Experiment 1 for each Kok threshold" in page and "kok-sweep/threshold-0.9/table.md" in page
    assert experiment.PAPER_TABLE2.a.name in page, "the paper's Table 2 beside ours"
    assert (tmp_path / "r" / "experiment1" / "table.md").exists()
    # The paper's MLP has one input per variable the analysis kept, raw and derived (the paper's
    # 22 inputs were its kept variables, new ones included), and never `time`.
    assert res.selected, "the novice side's goals let the analysis keep variables"
    mlp_doc = json.loads((tmp_path / "r" / "models" / "paper-mlp.json").read_text())
    assert mlp_doc["features"] == [f for f in res.selected if f != "time"]
    # the stand-in's rows are not the real matches: the replay played again does not match them, so none
    assert res.experiments["experiment1"]["replay"] is None


def test_experiment_replay_is_the_experiments_first_match(tmp_path: Path) -> None:
    from goalmine.experiment import run_experiment

    mlp = Path(__file__).resolve().parents[1] / "crates" / "model" / "tests" / "fixtures" / "mlp.model.json"
    cfg = reproduce.tiny_config(seed=5)
    a, b = f"paper:{mlp}", "naive"
    rows = run_experiment(a, b, team=cfg.experiment_team, matches=2, profile=cfg.profile, workers=1, seed=cfg.seed)
    link = reproduce.pipeline._experiment_replay(a, b, cfg, rows, tmp_path / "experiment1")
    assert link == "experiment1/replay.html"
    html = (tmp_path / link).read_text()
    assert '"model":{"name"' in html, "A's model scores the replay's shots"
    (rcg,) = (tmp_path / "experiment1" / "replay").glob("*.rcg.gz")
    final = logs.read(rcg).frames.iloc[-1]
    left_is_a = rows.iloc[0]["a_side"] == "l"
    assert (final["score_l"], final["score_r"]) == ((rows.iloc[0]["goals_a"], rows.iloc[0]["goals_b"]) if left_is_a
                                                    else (rows.iloc[0]["goals_b"], rows.iloc[0]["goals_a"]))
