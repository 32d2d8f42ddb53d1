"""The ``goalmine`` command line (typer + rich), one module per command group.

:mod:`~goalmine.cli.app` holds the typer application, the consoles and the error boundary;
:mod:`~goalmine.cli.progress` the one progress display. Each other module registers its commands:
``data`` (extract, analyze, log info), ``models`` (train, evaluate, export-cpp), ``play`` (presets,
match, tournament, experiment), ``compare`` (compare, view), ``reproduce``, ``physics``
(physics kick-noise and replay, bench goalie), ``serve`` (the engine as an rcssserver) and ``net`` (team connect;
matches through a server). Each command imports the modules it needs (numpy,
pandas, pyarrow, matplotlib behind them) when it runs, so that every command starts at once.
"""

from __future__ import annotations

from goalmine.cli.app import app, main

# Each import registers its commands; `goalmine --help` lists them in this order (groups last).
from goalmine.cli import play  # noqa: E402,F401,I001
from goalmine.cli import models  # noqa: E402,F401
from goalmine.cli import data  # noqa: E402,F401
from goalmine.cli import compare  # noqa: E402,F401
from goalmine.cli import reproduce  # noqa: E402,F401
from goalmine.cli import physics  # noqa: E402,F401
from goalmine.cli import serve  # noqa: E402,F401
from goalmine.cli import net  # noqa: E402,F401

__all__ = ["app", "main"]
