"""goalmine.logs and `goalmine log info` on the real rcssserver logs in
../shared/data/real-logs (skipped when the folder is absent)."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from goalmine import logs
from goalmine.cli import app
from goalmine.errors import LogError, LogFileError

REAL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "real-logs"
pytestmark = pytest.mark.skipif(not REAL.is_dir(), reason=f"real logs not found at {REAL}")

V6 = REAL / "rcssserver-19" / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz"
V3 = REAL / "librcsc-converted" / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v3.rcg.gz"
RCL = REAL / "rcssserver-19" / "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcl.gz"
NUL = REAL / "robocup-2018" / "incomplete-nul-padded.rcg"


@pytest.fixture(scope="module")
def v6() -> logs.GameLog:
    return logs.read(V6)


def test_read_gives_header_teams_score_and_one_row_per_show(v6: logs.GameLog) -> None:
    shows = sum(1 for line in gzip.open(V6, "rt") if line.startswith("(show "))
    assert len(v6.frames) == shows == 6749
    assert v6.teams == ("HELIOS_A", "HELIOS_B")
    assert v6.score == (3, 3)
    assert v6.format == "v6"
    assert v6.params["ball_speed_max"] == 3.0 and v6.params["half_time"] == 300
    assert len(v6.player_types) == 18
    goals = v6.playmodes[v6.playmodes["play_mode"].isin(["goal_l", "goal_r"])]
    assert len(goals) == 6


def test_frames_columns_match_the_text(v6: logs.GameLog) -> None:
    # The first show line, checked by hand: (show 1 ((b) 0 0 0 0) ((l 1) 0 0x9 -49.2071 -0.0484 ...
    first = v6.frames.iloc[0]
    assert first["time"] == 1 and first["play_mode"] == "kick_off_l"
    assert first["ball_x"] == 0.0
    assert first["l1_state"] == 0x9 and first["l1_x"] == pytest.approx(-49.2071)
    assert first["l1_body"] == pytest.approx(-134.817) and first["l1_neck"] == 90
    assert first["l2_type"] == 6 and first["l2_effort"] == pytest.approx(0.990609)
    # Repeated cycles in stoppages are counted in `stoppage`.
    assert v6.frames["stoppage"].max() >= 50
    assert v6.frames["time"].is_monotonic_increasing


def test_binary_v3_gives_the_same_frames_as_v6(v6: logs.GameLog) -> None:
    v3 = logs.read(V3)
    assert len(v3.frames) == len(v6.frames)
    for col in ("ball_x", "ball_y", "l10_x", "r5_y"):
        assert (v3.frames[col] - v6.frames[col]).abs().max() < 1e-4


def test_truncated_log_keeps_its_frames_and_warns() -> None:
    log = logs.read(NUL)
    assert len(log.frames) == 332
    assert any(w["kind"] == "truncated" and w["offset"] is not None for w in log.warnings)


def test_read_rcl_commands_and_referee_calls() -> None:
    rcl = logs.read_rcl(RCL)
    goals = rcl.referee[rcl.referee["text"].str.match(r"goal_[lr]_\d+$")]
    assert len(goals) == 6
    kicks = rcl.commands[rcl.commands["command"] == "kick"]
    assert len(kicks) >= 1292  # every successful kick of the rcg has its command


def test_malformed_line_names_file_line_and_column(tmp_path: Path) -> None:
    text = gzip.open(V6, "rt").read().splitlines()
    bad = tmp_path / "bad.rcg"
    lines = text[:40]
    lines[30] = "(show 28 ((b) 0 zero 0 0))"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(LogError) as e:
        logs.read(bad)
    assert e.value.kind == "syntax"
    assert e.value.loc[0] == str(bad) and e.value.loc[1] == 31
    assert "bad.rcg:31" in str(e.value)
    lenient = logs.read(bad, lenient=True)
    assert any(w["kind"] == "skipped_record" and w["line"] == 31 for w in lenient.warnings)


def test_missing_file_is_an_oserror(tmp_path: Path) -> None:
    with pytest.raises(LogFileError) as e:
        logs.read(tmp_path / "nope.rcg")
    assert isinstance(e.value, OSError) and e.value.kind == "io"


def test_log_info_json_shape_and_values() -> None:
    result = CliRunner().invoke(app, ["log", "info", "--json", str(V6), str(NUL)])
    assert result.exit_code == 0, result.output
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    first = rows[0]
    assert set(first) >= {"file", "version", "teams", "score", "frames", "last_cycle", "goals", "kicks", "catches",
                          "warnings"}
    assert first["teams"] == ["HELIOS_A", "HELIOS_B"] and first["score"] == [3, 3]
    assert first["frames"] == 6749 and first["last_cycle"] == 6000
    assert [g["side"] for g in first["goals"]].count("l") == 3
    assert first["kicks"] == 1292
    assert rows[1]["frames"] == 332 and rows[1]["warnings"]


def test_log_info_text_and_failure_exit_code(tmp_path: Path) -> None:
    ok = CliRunner().invoke(app, ["log", "info", str(V6)])
    assert ok.exit_code == 0 and "HELIOS_A 3-3 HELIOS_B" in ok.stdout
    bad = CliRunner().invoke(app, ["log", "info", str(tmp_path / "missing.rcg")])
    assert bad.exit_code == 2
