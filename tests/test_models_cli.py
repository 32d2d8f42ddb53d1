"""`goalmine train` and `goalmine evaluate` end to end on a synthetic shot file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

import goalmine.models as gm
from goalmine import testing
from goalmine.cli import app


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, Path]]:
    d = tmp_path_factory.mktemp("cli")
    data = d / "shots.parquet"
    testing.write_shots(testing.synthetic_shots(2400, seed=7, n_matches=40), data)
    runner = CliRunner()
    models = {}
    for name, extra in (("paper-mlp", []), ("kok-lda", []), ("logreg", ["--features", "all"]),
                        ("gbm", ["--features", "all"]), ("paper-mlp", ["--calibration", "platt"])):
        out = d / f"{name}{'-' + extra[-1] if extra else ''}.json"
        result = runner.invoke(app, ["train", str(data), "--model", name, "--seed", "2", "-o", str(out), *extra])
        assert result.exit_code == 0, result.output
        models[out.stem] = out
    return data, models


def test_train_writes_valid_model_files(trained: tuple[Path, dict[str, Path]]) -> None:
    _, models = trained
    kinds = {k: gm.load_model(p)["kind"] for k, p in models.items()}
    assert kinds == {"paper-mlp": "mlp", "kok-lda": "lda", "logreg-all": "logistic", "gbm-all": "gbm",
                     "paper-mlp-platt": "mlp"}
    doc = gm.load_model(models["paper-mlp"])
    assert doc["output"]["calibration"] is None and doc["training"]["epochs"] >= 1
    assert "time" not in doc["features"]  # "selected" without a stored list: paper's raw set minus time


def test_evaluate_json_and_report(trained: tuple[Path, dict[str, Path]], tmp_path: Path,
                                  runner: CliRunner) -> None:
    data, models = trained
    result = runner.invoke(app, ["evaluate", *map(str, models.values()), "--data", str(data), "--seed", "2",
                                 "--n-boot", "200", "-o", str(tmp_path / "report"), "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    names = [m["name"] for m in out["models"]]
    assert names == ["paper-mlp", "kok-lda", "logreg", "logreg [uncalibrated]", "gbm", "paper-mlp+platt",
                     "paper-mlp+platt [uncalibrated]"]
    # Kok's LDA learns whether the ball passes the goalie: scored, and labelled, as Kok's P(goal)
    kok = "kok-lda (P(inside) x P(passes goalie))"
    assert [m["label"] for m in out["models"]][:3] == ["paper-mlp", kok, "logreg"]
    assert [m["scored_as"] for m in out["models"]][:2] == ["model", "p_inside_posts x model"]
    for m in out["models"]:
        assert set(m) >= {"name", "auc", "auc_ci", "ks2", "brier", "log_loss", "ece"}
        assert m["auc_ci"][0] <= m["auc"] <= m["auc_ci"][1]
        assert 0.5 < m["auc"] < 1 and 0 < m["ks2"] < 1
    by = {m["name"]: m for m in out["models"]}
    # the truth is logistic, so the logistic regression beats Kok's two variables
    assert by["logreg"]["auc"] > by["kok-lda"]["auc"]
    # calibration leaves the MLP's order (AUC) and improves its probabilities
    assert by["paper-mlp+platt"]["auc"] == pytest.approx(by["paper-mlp+platt [uncalibrated]"]["auc"])
    assert by["paper-mlp+platt"]["ece"] < by["paper-mlp+platt [uncalibrated]"]["ece"]
    page = (tmp_path / "report" / "index.html").read_text()
    assert "not output a probability" in page and "roc.png" in page and kok in page
    for png in ("cdf.png", "roc.png", "reliability.png"):
        assert (tmp_path / "report" / png).stat().st_size > 1000


def test_evaluate_refuses_a_test_set_seen_in_training(trained: tuple[Path, dict[str, Path]], tmp_path: Path,
                                                       runner: CliRunner) -> None:
    data, models = trained
    result = runner.invoke(app, ["evaluate", str(models["kok-lda"]), "--data", str(data), "--seed", "3",
                                 "-o", str(tmp_path / "r")])
    assert result.exit_code == 2
    assert "test_not_independent" in result.output and "--seed 3" in result.output
    ok = runner.invoke(app, ["evaluate", str(models["kok-lda"]), "--data", str(data), "--split", "all",
                             "--n-boot", "50", "-o", str(tmp_path / "r"), "--json"])
    assert ok.exit_code == 0, ok.output
    assert json.loads(ok.stdout)["test"]["split"] == "all"


def test_train_errors(tmp_path: Path, runner: CliRunner, trained: tuple[Path, dict[str, Path]]) -> None:
    data, _ = trained
    r = runner.invoke(app, ["train", str(data), "--model", "svm", "-o", str(tmp_path / "m.json")])
    assert r.exit_code == 2 and "unknown model 'svm'" in r.output
    r = runner.invoke(app, ["train", str(data), "--model", "logreg", "--features", "ball_x,bogus",
                            "-o", str(tmp_path / "m.json")])
    assert r.exit_code == 2 and "unknown feature(s): bogus" in r.output
    r = runner.invoke(app, ["train", str(tmp_path / "none.parquet"), "--model", "gbm", "-o", str(tmp_path / "m.json")])
    assert r.exit_code == 2 and "no such shot file" in r.output


def test_kok_lda_computes_its_variables_when_the_file_lacks_them(tmp_path: Path, runner: CliRunner) -> None:
    df = testing.synthetic_shots(800, seed=9, n_matches=16)
    data = tmp_path / "lean.parquet"
    feats = [f for f in testing.FEATURES if f not in gm.KOK_FEATURES]
    testing.write_shots(df.drop(columns=list(gm.KOK_FEATURES)), data, features=feats,
                        paper_features=[f for f in testing.PAPER_FEATURES if f not in gm.KOK_FEATURES])
    model = tmp_path / "lda.json"
    r = runner.invoke(app, ["train", str(data), "--model", "kok-lda", "-o", str(model)])
    assert r.exit_code == 0, r.output
    assert gm.load_model(model)["features"] == list(gm.KOK_FEATURES)
    r = runner.invoke(app, ["evaluate", str(model), "--data", str(data), "--n-boot", "50", "-o",
                            str(tmp_path / "rep"), "--json"])
    assert r.exit_code == 0, r.output
    # the computed variables equal the generator's own, so the model scores like one trained on them
    assert json.loads(r.stdout)["models"][0]["auc"] > 0.65
