"""The ``goalmine`` command line."""

from __future__ import annotations

import json
import shutil
import subprocess
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import typer
from typer.testing import CliRunner

import goalmine
from goalmine.cli import app


def _command_paths(cmd: Any, prefix: tuple[str, ...] = ()) -> Iterator[tuple[str, ...]]:
    yield prefix
    for name, sub in (getattr(cmd, "commands", None) or {}).items():
        yield from _command_paths(sub, (*prefix, name))


ALL_COMMANDS = list(_command_paths(typer.main.get_command(app)))


def test_expected_commands_exist() -> None:
    assert {("version",), ("physics",), ("physics", "kick-noise")} <= set(ALL_COMMANDS)


@pytest.mark.parametrize("path", ALL_COMMANDS, ids=lambda p: " ".join(p) or "goalmine")
def test_every_command_has_help(runner: CliRunner, path: tuple[str, ...]) -> None:
    result = runner.invoke(app, [*path, "--help"])
    assert result.exit_code == 0, result.output
    assert "Usage" in result.output


def test_kick_noise_help_names_options(runner: CliRunner) -> None:
    text = runner.invoke(app, ["physics", "kick-noise", "--help"]).output
    for option in ("--profile", "--trials", "--seed", "--source", "--json", "--plot"):
        assert option in text


def test_version(runner: CliRunner) -> None:
    result = runner.invoke(app, ["version"])
    assert result.exit_code == 0
    assert goalmine.__version__ in result.output


def test_console_script_is_installed() -> None:
    exe = shutil.which("goalmine")
    assert exe is not None, "the goalmine console script is not on PATH"
    done = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and "physics" in done.stdout


DISTANCES = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0]


def test_kick_noise_json_shape(kick_noise_json: Callable[..., dict[str, Any]]) -> None:
    data = kick_noise_json("--profile", "v19", "--trials", "2000")
    assert {"profile", "distances", "std", "kok", "fit"} <= data.keys()
    assert data["profile"] == "v19"
    assert data["distances"] == DISTANCES
    assert len(data["std"]) == len(data["kok"]) == len(DISTANCES)
    assert set(data["fit"]) == {"A", "D_max"}
    assert all(isinstance(v, float) for v in [*data["std"], *data["kok"], data["fit"]["A"], data["fit"]["D_max"]])


# Lateral std (m) of a (kick 100 0) measured on a real rcssserver 19.
REAL_V19 = {10.0: 0.317, 20.0: 0.811, 30.0: 1.483}


@pytest.mark.parametrize("d", sorted(REAL_V19))
def test_v19_std_matches_real_server(kick_noise_json: Callable[..., dict[str, Any]], d: float) -> None:
    data = kick_noise_json("--profile", "v19", "--trials", "2000")
    std = dict(zip(data["distances"], data["std"]))[d]
    assert std == pytest.approx(REAL_V19[d], rel=0.08)


def test_v11_std_at_20m(kick_noise_json: Callable[..., dict[str, Any]]) -> None:
    data = kick_noise_json("--profile", "v11", "--trials", "2000")
    std = dict(zip(data["distances"], data["std"]))[20.0]
    assert std == pytest.approx(1.049, rel=0.08)


def test_kok_column_is_exact(kick_noise_json: Callable[..., dict[str, Any]]) -> None:
    data = kick_noise_json("--profile", "v19", "--trials", "2000")
    kok = dict(zip(data["distances"], data["kok"]))
    assert kok[10.0] == pytest.approx(0.472, abs=1e-3)
    assert kok[20.0] == pytest.approx(1.105, abs=1e-3)


def test_refit_is_close_to_engine_std(kick_noise_json: Callable[..., dict[str, Any]]) -> None:
    data = kick_noise_json("--profile", "v19", "--trials", "2000")
    assert data["fit"]["D_max"] == pytest.approx(45.0, abs=1e-6)
    assert 0.8 < data["fit"]["A"] < 1.88


def test_same_seed_same_numbers(kick_noise_json: Callable[..., dict[str, Any]], runner: CliRunner) -> None:
    a = kick_noise_json("--profile", "v19", "--trials", "200", "--seed", "7")
    result = runner.invoke(app, ["physics", "kick-noise", "--json", "--profile", "v19", "--trials", "200", "--seed", "7"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["std"] == a["std"]


def test_trainer_source_has_less_noise(kick_noise_json: Callable[..., dict[str, Any]]) -> None:
    kick = kick_noise_json("--profile", "v19", "--trials", "2000")
    trainer = kick_noise_json("--profile", "v19", "--trials", "2000", "--source", "trainer")
    assert trainer["std"][3] < kick["std"][3]


def test_table_output(runner: CliRunner) -> None:
    result = runner.invoke(app, ["physics", "kick-noise", "--trials", "200"])
    assert result.exit_code == 0, result.output
    assert "Kok" in result.output and "refit" in result.output
    assert "0.472" in result.output  # Kok's sigma at 10 m


@pytest.mark.parametrize(
    ("args", "kind", "words"),
    [
        (["--profile", "v12"], "unknown_profile", ["v12", "v19", "v11"]),
        (["--source", "boot"], "invalid_choice", ["boot", "kick", "trainer"]),
    ],
)
def test_bad_choice_is_an_error(runner: CliRunner, args: list[str], kind: str, words: list[str]) -> None:
    result = runner.invoke(app, ["physics", "kick-noise", "--trials", "10", *args])
    assert result.exit_code == 2
    assert kind in result.stderr
    for word in words:
        assert word in result.stderr
    assert result.stdout == ""


def test_plot_writes_png(runner: CliRunner, tmp_path: Path) -> None:
    path = tmp_path / "sub" / "kick_noise.png"
    result = runner.invoke(app, ["physics", "kick-noise", "--trials", "200", "--plot", str(path)])
    assert result.exit_code == 0, result.output
    data = path.read_bytes()
    assert len(data) > 1000 and data[:8] == b"\x89PNG\r\n\x1a\n"
