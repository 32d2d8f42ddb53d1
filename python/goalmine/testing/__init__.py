"""Test support, not part of the models' API: seeded synthetic shot tables with a known truth
(:mod:`~goalmine.testing.synthetic`) and the model fixtures that Rust, Python and C++ must score
alike (:mod:`~goalmine.testing.model_fixtures`, written by ``scripts/make_model_fixtures.py``)."""

from __future__ import annotations

from goalmine.testing.synthetic import FEATURES, PAPER_FEATURES, synthetic_shots, truth_probability, write_shots

__all__ = ["FEATURES", "PAPER_FEATURES", "synthetic_shots", "truth_probability", "write_shots"]
