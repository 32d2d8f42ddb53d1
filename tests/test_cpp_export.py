"""`goalmine export-cpp`: the header compiles with g++ -std=c++17 -Wall -Wextra -Werror and scores the
shared test vectors of every model kind within 1e-9 (skipped only when g++ is absent)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from goalmine.cli import app
from goalmine.testing.model_fixtures import CASES, read_vectors

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "crates" / "model" / "tests" / "fixtures"
GXX = shutil.which("g++")


@pytest.mark.skipif(GXX is None, reason="g++ is not installed")
@pytest.mark.parametrize("case", list(CASES))
def test_header_compiles_and_matches(case: str, tmp_path: Path, runner: CliRunner) -> None:
    header = tmp_path / "shoot_model.hpp"
    result = runner.invoke(app, ["export-cpp", str(FIXTURES / f"{case}.model.json"), "-o", str(header)])
    assert result.exit_code == 0, result.output
    text = header.read_text()
    assert "kFeatureNames" in text and "double goalmine_shot_score(const double* features)" in text
    assert "#include <" in text and text.count("#include") == 3  # standard headers only
    x, expected = read_vectors(FIXTURES / f"{case}.vectors.json")
    lines = [f"{x.shape[0]} {x.shape[1]}"]
    lines += [" ".join("nan" if np.isnan(v) else repr(float(v)) for v in row) + f" {float(e)!r}"
              for row, e in zip(x, expected)]
    vectors = tmp_path / "vectors.txt"
    vectors.write_text("\n".join(lines) + "\n")
    exe = tmp_path / "check"
    assert GXX is not None
    build = subprocess.run([GXX, "-std=c++17", "-O2", "-Wall", "-Wextra", "-Werror", "-I", str(tmp_path),
                            str(ROOT / "tests" / "cpp" / "check_model.cpp"), "-o", str(exe)],
                           capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(exe), str(vectors)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert f"{x.shape[0]} rows" in run.stdout


def test_export_refuses_a_bad_file(tmp_path: Path, runner: CliRunner) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"format_version": 9}')
    result = runner.invoke(app, ["export-cpp", str(bad), "-o", str(tmp_path / "x.hpp")])
    assert result.exit_code == 2
    assert "format_version 9 is not supported" in result.output
