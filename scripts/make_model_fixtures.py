"""Rewrites the model parity fixtures in crates/model/tests/fixtures (models of every kind + test vectors).

Run after a change to the model file format or the estimators:
    python scripts/make_model_fixtures.py
"""

from pathlib import Path

from goalmine.testing.model_fixtures import write_fixtures

if __name__ == "__main__":
    out = Path(__file__).resolve().parent.parent / "crates" / "model" / "tests" / "fixtures"
    for p in write_fixtures(out):
        print(p.relative_to(out.parent.parent.parent.parent), p.stat().st_size, "bytes")
