"""Shared fixtures: run the CLI in-process and parse its JSON."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import pytest
from typer.testing import CliRunner

from goalmine.cli import app


@pytest.fixture(scope="session")
def runner() -> CliRunner:
    return CliRunner()


@pytest.fixture(scope="session")
def kick_noise_json(runner: CliRunner) -> Callable[..., dict[str, Any]]:
    """``goalmine physics kick-noise --json`` with the given options, cached."""
    cache: dict[tuple[str, ...], dict[str, Any]] = {}

    def run(*args: str) -> dict[str, Any]:
        if args not in cache:
            result = runner.invoke(app, ["physics", "kick-noise", "--json", *args])
            assert result.exit_code == 0, result.output
            cache[args] = json.loads(result.stdout)
        return cache[args]

    return run
