"""The experiment runner end to end: Rust matches, the paired schedule, the files, the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from goalmine import experiment
from goalmine.cli import app
from goalmine.errors import ParamError
from goalmine.experiment import ROW_COLUMNS, policy_label, run_experiment

FIXTURES = Path(__file__).resolve().parents[1] / "crates" / "model" / "tests" / "fixtures"


def test_cli_naive_vs_reach_writes_the_three_files(runner: CliRunner, tmp_path: Path) -> None:
    out = tmp_path / "exp"
    result = runner.invoke(app, ["experiment", "--a", "naive", "--b", "reach", "--matches", "2", "-o", str(out),
                                 "--json", "--cycles", "400", "--workers", "2", "--seed", "3"])
    assert result.exit_code == 0, result.output
    printed = json.loads(result.stdout)
    on_disk = json.loads((out / "results.json").read_text())
    assert printed == on_disk
    for side in ("a", "b"):
        assert {"name", "kicks", "goals", "effectiveness", "wins", "losses", "draws"} <= set(on_disk[side])
    assert (on_disk["a"]["name"], on_disk["b"]["name"]) == ("naive", "reach")
    assert {"effectiveness_two_proportion", "goals_wilcoxon", "wins_sign_test"} <= set(on_disk["tests"])
    assert on_disk["matches"] == 2 and on_disk["seeds"]["base_seed"] == 3
    assert on_disk["schedule"] == [list(x) for x in experiment.paired_seeds(2, 3)]
    rows = pd.read_parquet(out / "matches.parquet")
    assert list(rows.columns[:7]) == list(experiment.REQUIRED_COLUMNS)
    assert list(rows["a_side"]) == ["l", "r"] and rows["seed"].nunique() == 1
    assert (rows["cycles"] == 400).all()
    assert "Table 2" in (out / "table.md").read_text()
    # The totals in results.json are the rows' sums.
    assert on_disk["a"]["kicks"] == int(rows["kicks_a"].sum()) and on_disk["b"]["goals"] == int(rows["goals_b"].sum())


def test_rows_are_deterministic_and_independent_of_workers() -> None:
    one = run_experiment("naive", "reach", matches=2, workers=1, seed=5, cycles=400)
    two = run_experiment("naive", "reach", matches=2, workers=2, seed=5, cycles=400)
    pd.testing.assert_frame_equal(one, two)
    assert tuple(one.columns) == ROW_COLUMNS
    assert (one["caught_a"] <= one["kicks_a"]).all() and (one["caught_b"] <= one["kicks_b"]).all()


def test_paper_policy_with_a_fixture_model_runs(runner: CliRunner, tmp_path: Path) -> None:
    mlp = FIXTURES / "mlp.model.json"
    lda = FIXTURES / "lda.model.json"
    out = tmp_path / "paper"
    result = runner.invoke(app, ["experiment", "--a", f"paper:{mlp}", "--b", f"kok:{lda}?threshold=0.3",
                                 "--matches", "2", "-o", str(out), "--cycles", "600", "--workers", "2"])
    assert result.exit_code == 0, result.output
    assert "Kicks to goal" in result.stdout
    results = json.loads((out / "results.json").read_text())
    assert (results["a"]["name"], results["b"]["name"]) == ("paper:mlp.model.json", "kok:lda.model.json?threshold=0.3")
    assert results["seeds"]["a"] == f"paper:{mlp}"


@pytest.mark.parametrize(
    ("a", "words"),
    [
        ("magic", ["unknown policy", "naive, reach, paper, kok"]),
        ("paper", ["needs a model file"]),
        ("paper:/no/such/model.json", ["/no/such/model.json"]),
        (f"kok:{FIXTURES / 'mlp.model.json'}", ["kind lda", "mlp.model.json"]),
        (f"paper:{FIXTURES / 'mlp.model.json'}?pmin=0.7", ["unknown option", "p_min"]),
    ],
)
def test_bad_policies_are_param_errors_naming_the_problem(a: str, words: list[str]) -> None:
    with pytest.raises(ParamError) as info:
        run_experiment(a, "naive", matches=2, cycles=200)
    assert info.value.kind == "invalid_policy" and info.value.loc == ("a",)
    for w in words:
        assert w in str(info.value), str(info.value)


def test_bad_cli_input_exits_with_a_message(runner: CliRunner, tmp_path: Path) -> None:
    result = runner.invoke(app, ["experiment", "--a", "naive", "--b", "kok", "-o", str(tmp_path), "--matches", "2"])
    assert result.exit_code == 2
    assert "invalid_policy" in result.output and "needs a model file" in result.output
    result = runner.invoke(app, ["experiment", "--a", "naive", "--b", "reach", "-o", str(tmp_path), "--matches", "3"])
    assert result.exit_code == 2 and "even" in result.output
    result = runner.invoke(app, ["experiment", "--a", "naive", "--b", "reach", "-o", str(tmp_path), "--matches", "2",
                                 "--team", "galacticos"])
    assert result.exit_code == 2 and "galacticos" in result.output


def test_policy_labels() -> None:
    assert policy_label("naive") == "naive"
    assert policy_label("paper:/a/b/mlp.json") == "paper:mlp.json"
    assert policy_label("kok:/x/lda.json?threshold=0.4") == "kok:lda.json?threshold=0.4"
