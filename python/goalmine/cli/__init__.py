"""The ``goalmine`` command line (typer + rich), one module per command group.

:mod:`~goalmine.cli.app` holds the typer application, the consoles and the error boundary;
:mod:`~goalmine.cli.progress` the one progress display. Each other module registers its commands:
``play`` (presets, match, tournament, experiment), ``models`` (train, evaluate, export-cpp),
``data`` (extract, analyze, log info), ``compare`` (compare, view), ``reproduce`` and ``physics``
(physics kick-noise and replay, bench goalie), ``serve`` (the engine as an rcssserver) and ``net``
(team connect; the server options of match, tournament and experiment).

Start-up time is part of the interface (BENCHMARKS.md, "Command-line start-up"): this package
imports nothing until :func:`main` knows what was asked. ``goalmine version`` and the plain form of
``goalmine log info`` (:mod:`~goalmine.cli.log_info`) are answered without typer or rich (what the
typer commands print, by the same code); any other command loads the typer app with
the one module that registers it (:data:`COMMAND_MODULES`), and each command imports the modules it
needs (numpy, pandas, pyarrow, matplotlib behind them) only when it runs.
"""

from __future__ import annotations

import importlib
import sys
from typing import Any

__all__ = ["COMMAND_MODULES", "app", "load", "main", "version_line"]


def version_line() -> str:
    """What ``goalmine version`` prints."""
    from goalmine import _core

    return f"goalmine {_core.__version__} ({_core.build_profile()} build)"


def load() -> Any:
    """The typer app with every command registered (``goalmine --help`` lists them in this order)."""
    # Each import registers its commands, in this order.
    from goalmine.cli import play, models, data, compare, reproduce, physics, serve, net  # noqa: F401,I001
    from goalmine.cli.app import app

    # Importing the submodule `goalmine.cli.app` bound the package's name `app` to it; the name
    # means the typer app, as `from goalmine.cli import app` promises.
    globals()["app"] = app
    return app


#: The module that registers each top-level command and group. For one of these, :func:`main`
#: imports that module only, so that typer builds the commands asked for and not all of them; for
#: anything else (``--help``, a typo, a command not listed here) it loads every command.
COMMAND_MODULES = {
    "presets": "play", "match": "play", "tournament": "play", "experiment": "play",
    "train": "models", "evaluate": "models", "export-cpp": "models",
    "extract": "data", "analyze": "data", "log": "data",
    "compare": "compare", "view": "compare", "reproduce": "reproduce",
    "physics": "physics", "bench": "physics", "serve": "serve", "team": "net",
}


def main() -> None:
    """Entry point of the ``goalmine`` console script."""
    if sys.argv[1:] == ["version"]:
        print(version_line())
        return
    from goalmine.cli.log_info import fast_argv

    plain_log_info = fast_argv(sys.argv[1:])
    if plain_log_info is not None:
        from goalmine.cli.log_info import print_log_info

        files, as_json, lenient = plain_log_info
        raise SystemExit(print_log_info(files, as_json=as_json, lenient=lenient))
    from goalmine.cli.app import main as run_app

    module = COMMAND_MODULES.get(sys.argv[1]) if len(sys.argv) > 1 else None
    if module is None:
        load()
    else:
        importlib.import_module(f"goalmine.cli.{module}")
    run_app()


def __getattr__(name: str) -> Any:
    if name == "app":  # `from goalmine.cli import app` (tests, typer's CliRunner)
        return load()
    raise AttributeError(f"module 'goalmine.cli' has no attribute {name!r}")
