"""The goalie benchmark through Python and the CLI: shapes, determinism, the bound, errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from goalmine.bench import GoalieBenchReport, bench_goalie, plot_goalie_bench
from goalmine.cli import app
from goalmine.errors import GoalmineError


@pytest.fixture(scope="module")
def elite() -> GoalieBenchReport:
    return bench_goalie("elite", distances=[10.0, 25.0], shots=30, seed=3, workers=2)


def test_rows_add_up(elite: GoalieBenchReport) -> None:
    assert list(elite.rows.distance) == [10.0, 25.0]
    for r in elite.rows.itertuples(index=False):
        assert r.shots == 30
        assert r.goals + r.caught + r.cleared + r.out == r.shots
        assert r.saved == r.caught + r.cleared
        assert 0 <= r.saved_saveable <= r.saveable <= r.on_target <= r.shots
        needed = r.saveable - r.saveable_wide
        assert r.efficiency == pytest.approx(r.saved_saveable / needed)
    assert len(elite.shots) == 60
    # Saveable means on target and within the bound, shot by shot.
    assert (elite.shots.saveable == (elite.shots.on_target & elite.shots.catch_cycle.notna())).all()


def test_from_25_m_every_shot_on_target_is_saveable_and_the_goalie_stands_near_its_line(
        elite: GoalieBenchReport) -> None:
    far = elite.rows[elite.rows.distance == 25.0].iloc[0]
    assert far.saveable == far.on_target
    place = elite.goalie_depth()
    assert place.depth.between(0.5, 4.0).all()


def test_same_seed_same_report_whatever_the_workers(elite: GoalieBenchReport) -> None:
    again = bench_goalie("elite", distances=[10.0, 25.0], shots=30, seed=3, workers=1)
    assert again.rows.equals(elite.rows)


def test_an_unknown_preset_or_side_names_the_choices() -> None:
    with pytest.raises(GoalmineError, match="mid"):
        bench_goalie("nobody", shots=1)
    with pytest.raises(GoalmineError, match="right"):
        bench_goalie("mid", shots=1, goalie_side="up")


def test_the_right_goal_faces_the_same_shots_mirrored(elite: GoalieBenchReport) -> None:
    right = bench_goalie("elite", distances=[10.0, 25.0], shots=30, seed=3, workers=2, goalie_side="right")
    for col in ("distance", "angle_deg", "ball_x", "ball_y", "target_y"):
        assert right.shots[col].tolist() == pytest.approx(elite.shots[col].tolist())


def test_cli_json_and_plot(runner: CliRunner, tmp_path: Path) -> None:
    plot = tmp_path / "bench.png"
    result = runner.invoke(app, ["bench", "goalie", "--preset", "novice,elite", "--distances", "20", "--shots", "8",
                                 "--json", "--plot", str(plot)])
    assert result.exit_code == 0, result.output
    lines = [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]
    assert [d["preset"] for d in lines] == ["novice", "elite"]
    assert lines[0]["rows"][0]["shots"] == 8 and "goalie_place" in lines[0]
    assert plot.stat().st_size > 1000


def test_cli_max_angle_reaches_the_tight_angles_beside_the_goal(runner: CliRunner) -> None:
    result = runner.invoke(app, ["bench", "goalie", "--preset", "mid", "--distances", "12", "--shots", "20",
                                 "--max-angle", "85", "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout.splitlines()[-1])["rows"][0]["shots"] == 20
    wide = bench_goalie("mid", distances=[12.0], shots=40, seed=0, max_angle_deg=85.0)
    assert wide.shots.angle_deg.abs().max() > 60.0 and wide.shots.angle_deg.abs().max() <= 85.0
    assert runner.invoke(app, ["bench", "goalie", "--max-angle", "95"]).exit_code != 0


def test_cli_rejects_bad_distances(runner: CliRunner) -> None:
    result = runner.invoke(app, ["bench", "goalie", "--distances", "ten"])
    assert result.exit_code != 0


def test_plot_writes_a_png(elite: GoalieBenchReport, tmp_path: Path) -> None:
    out = plot_goalie_bench([elite], tmp_path / "p.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
