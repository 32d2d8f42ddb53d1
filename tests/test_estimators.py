"""The estimators keep the scikit-learn contract; PaperMLP and KokLDA do what their docs say."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd
import pytest
from scipy.stats import norm
from sklearn.base import clone
from sklearn.model_selection import cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer
from sklearn.utils.estimator_checks import parametrize_with_checks

from goalmine.models import GBM, CalibratedLogReg, KokLDA, PaperMLP
from goalmine.models._paper_mlp import _balanced_rows, _two_node_targets

ESTIMATORS = [PaperMLP(max_epochs=30, random_state=0), KokLDA(), CalibratedLogReg(cv=3, random_state=0),
              GBM(max_iter=10, random_state=0)]


@parametrize_with_checks(ESTIMATORS)
def test_sklearn_compatible(estimator: Any, check: Any) -> None:
    check(estimator)


def _data(n: int = 600, seed: int = 0) -> tuple[pd.DataFrame, np.ndarray[Any, Any]]:
    rng = np.random.default_rng(seed)
    x = pd.DataFrame({"a": rng.normal(size=n), "b": rng.normal(size=n), "c": rng.normal(size=n)})
    x.loc[rng.random(n) < 0.1, "c"] = np.nan
    logit = 1.5 * x["a"] - x["b"] - 0.8
    y = (rng.random(n) < 1 / (1 + np.exp(-logit))).astype(int).to_numpy()
    return x, y


@pytest.mark.parametrize("est", ESTIMATORS, ids=lambda e: type(e).__name__)
def test_clone_params_pipeline_cv(est: Any) -> None:
    x, y = _data()
    c = clone(est)
    assert c.get_params() == est.get_params()
    c.set_params(random_state=7) if "random_state" in c.get_params() else c.set_params()
    fitted = clone(est).fit(x, y)
    assert list(fitted.feature_names_in_) == ["a", "b", "c"]
    p = fitted.predict_proba(x)
    assert p.shape == (len(y), 2) and np.allclose(p.sum(axis=1), 1) and (p >= 0).all() and (p <= 1).all()
    pipe = make_pipeline(FunctionTransformer(lambda d: d, feature_names_out="one-to-one"), clone(est))
    scores = cross_val_score(pipe, x, y, cv=3, scoring="roc_auc")
    assert scores.mean() > 0.7


@pytest.mark.parametrize("est", ESTIMATORS, ids=lambda e: type(e).__name__)
def test_deterministic_for_a_seed(est: Any) -> None:
    x, y = _data()
    a = clone(est).fit(x, y).predict_proba(x)
    b = clone(est).fit(x, y).predict_proba(x)
    np.testing.assert_array_equal(a, b)


def test_paper_mlp_targets_and_score() -> None:
    np.testing.assert_array_equal(_two_node_targets(np.array([1.0, 0.0])), [[1, -1], [-1, 1]])
    x, y = _data()
    m = PaperMLP(max_epochs=50, random_state=0).fit(x, y)
    w1, w2 = m.coefs_
    b1, b2 = m.intercepts_
    assert w1.shape == (5, 3) and w2.shape == (2, 5)
    # score by hand from the weights: (o1 - o2)/4 + 0.5 on standardised, median-imputed inputs
    xv = x.to_numpy()
    z = m.preprocessing_.transform(xv)
    # NaN becomes the median of the training part (2/3 of the rows), so close to the overall median
    assert abs(m.preprocessing_.impute[2] - np.nanmedian(xv[:, 2])) < 0.2 and np.isfinite(z).all()
    assert np.allclose(z[np.isnan(xv[:, 2]), 2], (m.preprocessing_.impute[2] - m.preprocessing_.mean[2])
                       / m.preprocessing_.scale[2])
    o = np.tanh(np.tanh(z @ w1.T + b1) @ w2.T + b2)
    np.testing.assert_allclose(m.predict_proba(x)[:, 1], (o[:, 0] - o[:, 1]) / 4 + 0.5, atol=1e-12)
    assert ((m.predict(x) == 1) == (m.predict_proba(x)[:, 1] >= 0.5)).all()


def test_paper_mlp_stops_on_validation_failures() -> None:
    x, y = _data(400)
    m = PaperMLP(max_epochs=10000, max_fail=5, random_state=1).fit(x, y)
    assert m.n_epochs_ < 10000
    assert m.n_epochs_ - m.best_epoch_ == 5  # five failures in a row after the best epoch
    v = m.validation_mse_
    assert v[m.best_epoch_ - 1] == v.min() and (v[m.best_epoch_:] >= v.min()).all()
    assert PaperMLP(max_epochs=3, random_state=1).fit(x, y).n_epochs_ == 3


def test_paper_mlp_learns_at_lr_0_001() -> None:
    x, y = _data(1500, seed=2)
    m = PaperMLP(random_state=0).fit(x, y)
    assert m.learning_rate == 0.001 and m.hidden_units == 5
    assert m.train_mse_[m.best_epoch_ - 1] < m.train_mse_[0]
    from goalmine.metrics import roc_auc

    assert roc_auc(y, m.predict_proba(x)[:, 1]) > 0.75


def test_balancing_replicates_the_minority() -> None:
    t = np.array([1.0] * 3 + [0.0] * 10)
    rows = _balanced_rows(t, np.random.RandomState(0))
    assert (t[rows] == 1).sum() == 10 and (t[rows] == 0).sum() == 10
    assert set(rows[t[rows] == 1]) == {0, 1, 2}  # copies of the same rows, none invented
    counts = np.bincount(rows[t[rows] == 1])
    assert sorted(counts.tolist()) == [3, 3, 4]  # 3 whole copies + 1 of the remainder


def test_paper_mlp_stopping_mse_weighs_the_classes_equally() -> None:
    """The early-stopping MSE is over the validation rows balanced as the training rows are.

    30 goals and 90 misses: the stratified third is 10 goals and 30 misses, so balancing
    replicates every goal exactly 3 times and the balanced MSE is the mean of the two
    class MSEs, whatever the weights; the plain mean over the rows would weigh misses 3:1.
    """
    rng = np.random.default_rng(5)
    y = np.r_[np.ones(30), np.zeros(90)].astype(int)
    x = rng.normal(size=(120, 3)) + 0.8 * y[:, None]
    m = PaperMLP(max_epochs=1, random_state=0).fit(x, y)  # one epoch: the kept weights are that epoch's
    val = m.validation_rows_
    assert (y[val] == 1).sum() == 10 and (y[val] == 0).sum() == 30
    z = m.preprocessing_.transform(x[val])
    out = np.tanh(np.tanh(z @ m.coefs_[0].T + m.intercepts_[0]) @ m.coefs_[1].T + m.intercepts_[1])
    per_row = ((out - _two_node_targets(y[val].astype(float))) ** 2).mean(axis=1)
    balanced = 0.5 * (per_row[y[val] == 1].mean() + per_row[y[val] == 0].mean())
    assert m.validation_mse_[0] == pytest.approx(balanced, rel=1e-12)
    assert abs(per_row.mean() - balanced) > 1e-3  # the unbalanced mean would be another number
    unbalanced = PaperMLP(max_epochs=1, balance=False, random_state=0).fit(x, y)
    z = unbalanced.preprocessing_.transform(x[unbalanced.validation_rows_])
    w, b = unbalanced.coefs_, unbalanced.intercepts_
    out = np.tanh(np.tanh(z @ w[0].T + b[0]) @ w[1].T + b[1])
    t = _two_node_targets(y[unbalanced.validation_rows_].astype(float))
    assert unbalanced.validation_mse_[0] == pytest.approx(((out - t) ** 2).mean(), rel=1e-12)


def test_paper_mlp_groups_keep_matches_whole() -> None:
    from goalmine.models._paper_mlp import _validation_split

    g = np.repeat(np.arange(12), 10)
    t = np.tile([0.0, 1.0], 60)
    tr, va = _validation_split(t, g, 1 / 3, np.random.RandomState(0))
    assert not set(g[tr]) & set(g[va]) and len(set(g[va])) == 4


def test_paper_mlp_init_range() -> None:
    x, y = _data(200)
    m = PaperMLP(max_epochs=1, learning_rate=1e-12, init_range=1e-4, random_state=0).fit(x, y)
    assert np.abs(m.coefs_[0]).max() <= 1e-4 + 1e-12
    m = PaperMLP(max_epochs=1, learning_rate=1e-12, random_state=0).fit(x, y)
    assert np.abs(m.coefs_[0]).max() <= np.sqrt(6 / (3 + 5)) and np.abs(m.coefs_[0]).max() > 0.2


def test_kok_lda_by_hand() -> None:
    # one feature: Fisher direction is +1; the posterior is Bayes' rule with the class Gaussians
    rng = np.random.default_rng(0)
    x0 = rng.normal(0.0, 1.0, 300)
    x1 = rng.normal(2.0, 0.5, 100)
    x = np.r_[x0, x1].reshape(-1, 1)
    y = np.r_[np.zeros(300), np.ones(100)].astype(int)
    m = KokLDA().fit(x, y)
    assert m.projection_[0] == pytest.approx(1.0)
    mu, sd = x.mean(), x.std()
    u0, u1 = (x0 - mu) / sd, (x1 - mu) / sd
    q = np.array([[-1.0], [1.0], [1.7], [3.0]])
    uq = (q[:, 0] - mu) / sd
    l1 = 0.25 * norm.pdf(uq, u1.mean(), u1.std(ddof=1))
    l0 = 0.75 * norm.pdf(uq, u0.mean(), u0.std(ddof=1))
    np.testing.assert_allclose(m.predict_proba(q)[:, 1], l1 / (l0 + l1), rtol=1e-10)


def test_kok_lda_direction_is_fisher() -> None:
    rng = np.random.default_rng(1)
    cov = np.array([[1.0, 0.8], [0.8, 1.0]])
    x0 = rng.multivariate_normal([0, 0], cov, 2000)
    x1 = rng.multivariate_normal([1, 0], cov, 2000)
    m = KokLDA().fit(np.r_[x0, x1], np.r_[np.zeros(2000), np.ones(2000)].astype(int))
    s = m.preprocessing_.scale
    w = m.projection_ / s  # direction in raw units
    expected = np.linalg.solve(cov, [1.0, 0.0])
    assert abs(np.dot(w / np.linalg.norm(w), expected / np.linalg.norm(expected))) > 0.995


@pytest.mark.parametrize("cal", ["platt", "isotonic"])
def test_calibration_turns_a_balanced_score_into_a_probability(cal: str) -> None:
    rng = np.random.default_rng(3)
    n = 3000
    x = rng.normal(size=(n, 2))
    y = (rng.random(n) < 1 / (1 + np.exp(-(2 * x[:, 0] - 2.0)))).astype(int)  # ~20% goals
    raw = PaperMLP(max_epochs=200, random_state=0).fit(x, y)
    calibrated = PaperMLP(max_epochs=200, calibration=cal, random_state=0).fit(x, y)
    # trained on a balanced copy, the raw score overstates goals; the calibrated one does not
    assert raw.predict_proba(x)[:, 1].mean() > y.mean() + 0.1
    assert abs(calibrated.predict_proba(x)[:, 1].mean() - y.mean()) < 0.03


def test_gbm_handles_nan_and_all_nan_columns() -> None:
    x, y = _data()
    x["d"] = np.nan
    m = GBM(max_iter=20, random_state=0).fit(x, y)
    assert np.isfinite(m.predict_proba(x)).all()


def test_binary_only_message() -> None:
    with pytest.raises(ValueError, match="Only binary classification"):
        KokLDA().fit(np.arange(9.0).reshape(-1, 1), [0, 1, 2] * 3)


@pytest.mark.parametrize("module", ["_paper_mlp", "_kok_lda", "_logreg", "_gbm"])
def test_docstring_examples_run(module: str) -> None:
    import doctest
    import importlib

    mod = importlib.import_module(f"goalmine.models.{module}")
    result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0


def test_gbm_fits_when_a_column_has_a_few_values_only() -> None:
    """A column with 1 or 3 values among 400 rows (a sixth defender in a tiny run): scikit-learn's
    binning fails when the calibration or early-stopping split leaves it no value; the booster fits
    it as a constant and still ranks by the rest."""
    from goalmine.models import GBM

    rng = np.random.default_rng(5)
    x = rng.normal(size=(400, 3))
    y = (x[:, 0] + 0.3 * rng.normal(size=400) > 0).astype(int)
    for kept in (1, 3):
        xs = x.copy()
        xs[kept:, 2] = np.nan
        for seed in range(8):
            p = GBM(calibration="isotonic", random_state=seed).fit(xs, y).predict_proba(xs)[:, 1]
            assert np.corrcoef(p, xs[:, 0])[0, 1] > 0.7
