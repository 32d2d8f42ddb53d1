"""Matches and tournaments: ``goalmine presets``, ``match``, ``tournament`` and ``goalmine.play``.

Short matches use the hidden ``--cycles`` option; one test plays the default full match.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd
import pytest
from typer.testing import CliRunner

from goalmine import logs, play
from goalmine.cli import app
from goalmine.errors import ParamError

SHORT = "200"


def _json(runner: CliRunner, *args: str) -> Any:
    result = runner.invoke(app, list(args))
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def _names() -> list[str]:
    return play.preset_names()


def test_presets_json_lists_every_preset_weakest_first(runner: CliRunner) -> None:
    listed = _json(runner, "presets", "--json")
    assert listed == [{"name": p.name, "description": p.description} for p in play.presets()]
    assert listed and len({p["name"] for p in listed}) == len(listed)
    assert all(p["description"].strip() and "\n" not in p["description"] for p in listed)
    table = runner.invoke(app, ["presets"])
    assert table.exit_code == 0 and all(p["name"] in table.output for p in listed)


def test_match_json_short(runner: CliRunner) -> None:
    weak, strong = _names()[0], _names()[-1]
    got = _json(runner, "match", "--left", weak, "--right", strong, "--seed", "3", "--cycles", SHORT, "--json")
    assert {"score", "shots", "catches", "cycles", "seed"} <= set(got)
    assert got["cycles"] == 200 and got["seed"] == 3 and got["halves"] == 2
    assert [s["goals"] for s in got["stats"]] == got["score"]
    assert [s["shots"] for s in got["stats"]] == got["shots"]
    assert [s["goalie_catches"] for s in got["stats"]] == got["catches"]
    assert sum(got["possession"]) == pytest.approx(1.0) or sum(got["possession"]) == 0
    # The CLI plays what the API plays: same seed, same match.
    api = play.play_match(weak, strong, seed=3, cycles=200)
    assert api.to_json_dict() == got
    assert len(api.intents) == sum(got["shots"])


def test_match_default_is_the_full_match(runner: CliRunner) -> None:
    mid = _names()[len(_names()) // 2]
    got = _json(runner, "match", "--left", mid, "--right", mid, "--json")
    assert got["cycles"] == 6000 and got["halves"] == 2 and got["seed"] == 1
    assert got["stats"][0]["kick_offs"] >= 1 and got["stats"][1]["kick_offs"] >= 1
    table = runner.invoke(app, ["match", "--left", mid, "--right", mid, "--cycles", SHORT])
    assert table.exit_code == 0
    for row in ("shots", "goals", "goalie catches", "possession", "passes"):
        assert row in table.output


def test_match_log_reads_back(runner: CliRunner, tmp_path: Path) -> None:
    name = _names()[0]
    got = _json(runner, "match", "--left", name, "--right", name, "--cycles", SHORT, "--log", str(tmp_path),
                "--gzip", "--json")
    rcg = Path(got["log"]["rcg"])
    assert rcg.parent == tmp_path and rcg.name.endswith(".rcg.gz") and Path(got["log"]["rcl"]).exists()
    log = logs.read(rcg)
    assert log.score == tuple(got["score"])
    assert int(log.frames["time"].iloc[-1]) == 200


def test_tournament_writes_parquet_rows(runner: CliRunner, tmp_path: Path) -> None:
    teams = [_names()[0], _names()[-1]]
    out = tmp_path / "results.parquet"
    result = runner.invoke(app, ["tournament", "--teams", ",".join(teams), "--rounds", "2", "--workers", "2",
                                 "--seed", "5", "--cycles", SHORT, "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "W" in result.output and "GF" in result.output
    df = pd.read_parquet(out)
    assert len(df) == 4
    for col in ("match", "seed", "left", "right", "score_l", "score_r", "shots_l", "shots_r", "catches_l",
                "catches_r", "possession_l", "passes_l", "passes_r", "cycles"):
        assert col in df.columns, col
    assert df["match"].tolist() == [0, 1, 2, 3]
    # rcssserver judges the clock only outside stoppages: a goal in the last cycles ends the match at 201.
    assert df["cycles"].between(200, 201).all()
    assert df["seed"].nunique() == 4
    # Both sides of each pairing, in schedule order.
    assert df["left"].tolist() == [teams[0], teams[1], teams[0], teams[1]]
    assert df["right"].tolist() == [teams[1], teams[0], teams[1], teams[0]]
    # One worker plays the same matches.
    out1 = tmp_path / "one.parquet"
    one = runner.invoke(app, ["tournament", "--teams", ",".join(teams), "--rounds", "2", "--workers", "1",
                              "--seed", "5", "--cycles", SHORT, "-o", str(out1)])
    assert one.exit_code == 0, one.output
    pd.testing.assert_frame_equal(pd.read_parquet(out1), df)


def test_tournament_json_standings_add_up(runner: CliRunner, tmp_path: Path) -> None:
    teams = [_names()[0], _names()[-1], _names()[0]]
    table = _json(runner, "tournament", "--teams", ",".join(teams), "--cycles", SHORT, "--json",
                  "-o", str(tmp_path / "r.parquet"))
    assert len(table) == 3
    assert all(r["played"] == 4 and r["won"] + r["drawn"] + r["lost"] == 4 for r in table)
    assert sum(r["goals_for"] for r in table) == sum(r["goals_against"] for r in table)
    df = pd.read_parquet(tmp_path / "r.parquet")
    assert sum(r["goals_for"] for r in table) == int(df["score_l"].sum() + df["score_r"].sum())


@pytest.mark.parametrize("args", [
    ["match", "--left", "no-such-team", "--right", "{ok}"],
    ["tournament", "--teams", "{ok},no-such-team", "-o", "x.parquet"],
])
def test_unknown_preset_is_a_clear_error(runner: CliRunner, args: list[str]) -> None:
    ok = _names()[0]
    result = runner.invoke(app, [a.format(ok=ok) for a in args])
    assert result.exit_code == 2
    text = result.output
    assert "no-such-team" in text and "preset" in text
    assert all(name in text for name in _names()), text


def test_api_errors_are_param_errors() -> None:
    name = _names()[0]
    with pytest.raises(ParamError) as e:
        play.play_match(name, name, profile="v7")
    assert e.value.kind == "unknown_profile"
    with pytest.raises(ParamError) as e:
        play.play_match(name, name, cycles=30)
    assert e.value.kind == "bad_cycles" and "multiple of 20" in str(e.value)
    with pytest.raises(ParamError) as e:
        play.play_tournament([name], cycles=200)
    assert e.value.kind == "not_enough_teams"


def test_tournament_progress_and_its_exceptions() -> None:
    name = _names()[0]
    seen: list[tuple[int, int]] = []
    matches = play.play_tournament([name, name], rounds=2, workers=2, cycles=200,
                                   progress=lambda d, t: seen.append((d, t)))
    assert sorted(seen) == [(1, 4), (2, 4), (3, 4), (4, 4)]
    assert [m.index for m in matches] == [0, 1, 2, 3]
    assert [(m.left_index, m.right_index) for m in matches] == [(0, 1), (1, 0), (0, 1), (1, 0)]

    def stop(done: int, total: int) -> None:
        raise RuntimeError(f"stop at {done}")

    with pytest.raises(RuntimeError, match="stop at 1"):
        play.play_tournament([name, name], rounds=3, workers=1, cycles=200, progress=stop)


def test_an_exception_in_the_progress_callback_cancels_and_is_re_raised() -> None:
    from goalmine import _core

    calls: list[int] = []

    def progress(done: int, total: int) -> None:
        calls.append(done)
        raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):
        _core.play_tournament(["mid", "weak"], 2, 1, 1, progress=progress, cycles=100)
    assert calls == [1], "the first report raised, so no other match was started"
