"""`goalmine physics replay` and goalmine.replay on the real rcssserver-19 logs
(skipped when ../shared/data/real-logs is absent)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from goalmine import replay
from goalmine.cli import app
from goalmine.errors import LogError


def _real_logs() -> Path | None:
    for parent in Path(__file__).resolve().parents:
        d = parent / "shared" / "data" / "real-logs" / "rcssserver-19"
        if d.is_dir():
            return d
    return None


REAL = _real_logs()
pytestmark = pytest.mark.skipif(REAL is None, reason="real logs not found")
SHORT = "20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4"
OTHER = "20261213191635-HELIOS_A_3-vs-HELIOS_B_3"
NO_RCL = "20261213193640-HELIOS_A_1-vs-HELIOS_B_4"


def _log(name: str, ext: str) -> Path:
    assert REAL is not None
    return REAL / f"{name}.{ext}.gz"


def test_pairing_finds_rcl_beside_and_warns_for_a_log_without_one() -> None:
    assert REAL is not None
    pairs, warnings = replay.pair_logs([REAL])
    assert (_log(SHORT, "rcg"), _log(SHORT, "rcl")) in pairs
    assert all(NO_RCL not in str(g) for g, _ in pairs)
    assert any(NO_RCL in w for w in warnings)
    explicit, _ = replay.pair_logs([_log(SHORT, "rcg"), _log(OTHER, "rcl")])
    assert explicit == [(_log(SHORT, "rcg"), _log(OTHER, "rcl"))]


def test_a_real_match_replays_calibrated_where_it_has_samples() -> None:
    report = replay.replay([(_log(SHORT, "rcg"), _log(SHORT, "rcl"))], draws=40, threads=2)
    assert report.cycles > 2000
    dash = report.group("dash_forward")
    # The bulk group of a real match: uniform PITs, about 1 % outside the 99 % region.
    assert dash["samples"] > 50_000
    assert dash["ks_d"] < 0.03 and 0.005 < dash["outside_99"] < 0.02
    assert {c["check"] for c in report.checks} >= {"ball_decay", "player_decay", "stamina", "neck"}
    decay = next(c for c in report.checks if c["check"] == "ball_decay")
    assert decay["share_exact"] > 0.999


def test_cli_writes_table_json_and_plots(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["physics", "replay", str(_log(SHORT, "rcg")), str(_log(SHORT, "rcl")),
                                      "--draws", "20", "--threads", "2", "-o", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["draws"] == 20 and data["matches"][0]["name"] == SHORT
    assert (tmp_path / "report.json").is_file() and (tmp_path / "table.md").read_text().startswith("# One-step replay")
    assert (tmp_path / "pit_groups.png").stat().st_size > 1000
    assert (tmp_path / "pit_dash_forward.png").is_file()


def test_an_rcl_of_another_match_is_refused() -> None:
    with pytest.raises(LogError) as info:
        replay.replay([(_log(SHORT, "rcg"), _log(OTHER, "rcl"))], draws=5)
    assert info.value.kind == "rcl_not_this_match"
    result = CliRunner().invoke(app, ["physics", "replay", str(_log(SHORT, "rcg")), str(_log(OTHER, "rcl"))])
    assert result.exit_code == 2
    assert "rcl_not_this_match" in result.output


def test_an_unknown_parameter_override_is_refused() -> None:
    with pytest.raises(ValueError, match="no_such_param"):
        replay.replay([(_log(SHORT, "rcg"), _log(SHORT, "rcl"))], draws=2, overrides=[("no_such_param", "1")])
