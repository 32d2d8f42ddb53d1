"""goalmine.models._evaluate: Kok's LDA scored as Kok's P(goal), and choosing a learner without the test set."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import goalmine.models as gm
from goalmine import testing
from goalmine.errors import DatasetError, ParamError
from goalmine.models._data import ShotData
from goalmine.models._evaluate import KOK_PRODUCT_SUFFIX, evaluate, kok_goal_probability, select_best
from goalmine.models._train import TEST_FRACTION


def shot_data(n: int = 2400, n_matches: int = 40, seed: int = 7) -> ShotData:
    df = testing.synthetic_shots(n, seed=seed, n_matches=n_matches)
    feats = testing.FEATURES
    return ShotData(frame=df, features=list(feats), paper_features=list(testing.PAPER_FEATURES),
                    path="synthetic")


def write(doc: dict[str, Any], path: Path) -> Path:
    path.write_text(json.dumps(doc))
    return path


def test_kok_goal_probability_by_hand() -> None:
    score, missing = kok_goal_probability(np.array([0.5, 0.8, 0.4]), np.array([0.5, np.nan, 1.0]))
    np.testing.assert_allclose(score, [0.25, 0.8, 0.4])
    assert missing == 1


def test_kok_lda_is_scored_as_p_inside_times_passes_goalie(tmp_path: Path) -> None:
    data = shot_data()
    df = data.frame
    # a few shots without P(inside posts): their score must be the LDA's alone, and be counted
    test_rows = gm.holdout_mask(data.usable(), 3, TEST_FRACTION)
    usable_index = data.usable().index[test_rows]
    blank = usable_index[:7]
    df.loc[blank, "p_inside_posts"] = np.nan
    est, doc = gm.train(data, "kok-lda", seed=3)
    assert doc["training"]["label"] == "passes_goalie"
    path = write(doc, tmp_path / "kok.json")
    ev = evaluate([path], data, seed=3, n_boot=50)
    (row,) = ev.results
    assert row.name == "kok-lda" and row.scored_as == "p_inside_posts x model"
    assert row.label == "kok-lda" + KOK_PRODUCT_SUFFIX == row.to_json()["label"]
    test = df.loc[usable_index]
    lda = est.predict_proba(gm.feature_matrix(test, list(gm.KOK_FEATURES)))[:, 1]
    p_in = test["p_inside_posts"].to_numpy()
    expected = np.where(np.isnan(p_in), lda, p_in * lda)
    np.testing.assert_allclose(row.scores, expected, atol=1e-12)
    assert any("7 of" in w and "p_inside_posts" in w for w in ev.warnings)
    # scored against goal, not against the label it learned
    np.testing.assert_array_equal(ev.y, test["goal"].to_numpy())
    # without the column the product cannot be formed: a clear error, not a silent LDA-only score
    lacking = ShotData(frame=df.drop(columns=["p_inside_posts"]), features=[f for f in data.features
                                                                              if f != "p_inside_posts"],
                       paper_features=data.paper_features, path="lean")
    with pytest.raises(DatasetError, match="p_inside_posts"):
        evaluate([path], lacking, seed=3, n_boot=50)


def test_a_goal_labelled_kok_model_is_scored_as_it_is(tmp_path: Path) -> None:
    data = shot_data(1200, 24)
    data.frame = data.frame.drop(columns=["outcome"])  # no outcome: train falls back to goal labels
    _, doc = gm.train(data, "kok-lda", seed=1)
    assert doc["training"]["label"] == "goal"
    (row,) = evaluate([write(doc, tmp_path / "k.json")], data, seed=1, n_boot=50).results
    assert row.label == "kok-lda" and row.scored_as == "model"


FAST = {"paper-mlp": gm.PaperMLP(max_epochs=30, random_state=0)}


def test_select_best_uses_only_the_training_matches() -> None:
    data = shot_data()
    sel = select_best(["paper-mlp", "kok-lda", "logreg", "gbm"], data, seed=2, estimators=FAST)
    assert sel.excluded.keys() == {"kok-lda"} and set(sel.log_loss) == {"paper-mlp", "logreg", "gbm"}
    assert sel.best == min(sel.log_loss, key=lambda k: sel.log_loss[k])
    assert sel.log_loss[sel.best] < sel.log_loss["paper-mlp"]  # the balanced MLP score is no probability
    # 40 matches: 10 test, 30 training of which a quarter (8) validate and 22 fit
    assert (sel.n_fit_matches, sel.n_validation_matches) == (22, 8)
    # the test set plays no part: scrambling its labels changes nothing
    scrambled = shot_data()
    is_test = gm.holdout_mask(scrambled.usable(), 2, TEST_FRACTION)
    idx = scrambled.usable().index[is_test]
    scrambled.frame.loc[idx, "goal"] = 1 - scrambled.frame.loc[idx, "goal"]
    again = select_best(["paper-mlp", "kok-lda", "logreg", "gbm"], scrambled, seed=2, estimators=FAST)
    assert again.log_loss == sel.log_loss and again.best == sel.best
    # ...while scrambling the training labels does change the losses
    train_idx = scrambled.usable().index[~is_test]
    scrambled.frame.loc[train_idx, "goal"] = 1 - scrambled.frame.loc[train_idx, "goal"]
    assert select_best(["logreg"], scrambled, seed=2).log_loss["logreg"] != sel.log_loss["logreg"]
    assert sel.to_json()["best"] == sel.best


def test_select_best_errors() -> None:
    data = shot_data(600, 12)
    with pytest.raises(ParamError, match="no goal model"):
        select_best(["kok-lda"], data)
    with pytest.raises(ParamError, match="unknown learner"):
        select_best(["svm"], data)
    with pytest.raises(ParamError):
        select_best([], data)
    sel = select_best(["logreg+platt", "logreg"], data, seed=0)
    assert set(sel.log_loss) == {"logreg+platt", "logreg"}
