"""Shot models: the paper's MLP, Kok et al.'s LDA, a calibrated logistic regression, boosted trees.

All four follow the scikit-learn contract (``fit`` / ``predict_proba`` / ``predict`` /
``get_params``, ``feature_names_in_`` when fitted on a DataFrame) and export to the portable
model file (:func:`save_model`, format in :mod:`goalmine.models._file`) that
``crates/model`` (Rust) and the C++ header (:func:`export_cpp`) score identically.

Missing values: NaN (no goalie, fewer than k defenders) becomes the training median of the
column before standardisation in PaperMLP, KokLDA and CalibratedLogReg; GBM routes NaN in
its trees. Both rules are in the model file, so deployed scores match.
"""

from __future__ import annotations

from goalmine.models._common import Calibration, Preprocessing
from goalmine.models._cpp import export_cpp
from goalmine.errors import DatasetError
from goalmine.models._data import (FLAG_COLUMNS, KOK_FEATURES, SELECTION_DROPS, ShotData,
                                   add_kok_features, feature_matrix, holdout_mask, match_keys, read_shots,
                                   resolve_features)
from goalmine.models._file import (FORMAT_VERSION, KINDS, ModelFileError, check_features, describe, load_model,
                                   save_model, score_model, to_model_dict, validate_model)
from goalmine.models._gbm import GBM
from goalmine.models._kok_lda import KokLDA
from goalmine.models._logreg import CalibratedLogReg
from goalmine.models._paper_mlp import PaperMLP
from goalmine.models._train import training_rows, DEFAULT_CALIBRATION, MODEL_NAMES, make_estimator, train

__all__ = [
    "training_rows",
    "Calibration", "CalibratedLogReg", "DEFAULT_CALIBRATION", "DatasetError", "FLAG_COLUMNS", "FORMAT_VERSION",
    "GBM", "KINDS", "KOK_FEATURES", "KokLDA", "MODEL_NAMES", "ModelFileError", "PaperMLP", "Preprocessing",
    "SELECTION_DROPS", "ShotData", "add_kok_features", "check_features", "describe", "export_cpp",
    "feature_matrix", "holdout_mask", "load_model", "make_estimator", "match_keys", "read_shots",
    "resolve_features", "save_model", "score_model", "to_model_dict", "train", "validate_model",
]
