"""The typer application, its command groups, the two consoles and the error boundary.

Every command module registers itself on these objects; :mod:`goalmine.cli` imports them all.
"""

from __future__ import annotations

import importlib
import sys
import types
from collections.abc import Callable
from typing import Any, TypeVar


def _defer_rich_markdown() -> None:
    """Lets typer's rich help load without markdown-it and pygments.

    ``typer.rich_utils`` imports ``rich.markdown`` at its top for typer's markdown help mode, which
    goalmine does not use; that import (markdown_it, pygments) is about 35 ms of what ``goalmine
    --help`` takes (BENCHMARKS.md, "Command-line start-up"). Until something builds a ``Markdown``,
    ``rich.markdown`` is a stand-in whose ``Markdown`` loads the real module and returns the real
    object, so nothing is lost.
    """
    if "rich.markdown" in sys.modules:
        return
    stand_in = types.ModuleType("rich.markdown", "goalmine's stand-in until a Markdown is built")

    class Markdown:
        def __new__(cls, *args: Any, **kwargs: Any) -> Any:
            if sys.modules.get("rich.markdown") is stand_in:
                del sys.modules["rich.markdown"]
            return importlib.import_module("rich.markdown").Markdown(*args, **kwargs)

    stand_in.Markdown = Markdown  # type: ignore[attr-defined]
    import rich

    sys.modules["rich.markdown"] = stand_in
    rich.markdown = stand_in  # `import rich.markdown` binds the name there too


_defer_rich_markdown()

import typer  # noqa: E402
from rich.console import Console  # noqa: E402

from goalmine import _core  # noqa: E402
from goalmine.errors import GoalmineError  # noqa: E402

app = typer.Typer(help="goalmine: when and where to shoot in RoboCup Soccer 2D.", no_args_is_help=True,
                  add_completion=False, pretty_exceptions_enable=False)
physics_app = typer.Typer(help="Physics reports from goalmine's rcssserver-faithful engine.", no_args_is_help=True)
app.add_typer(physics_app, name="physics")
bench_app = typer.Typer(help="Benchmarks of the engine's teams against physical bounds.", no_args_is_help=True)
app.add_typer(bench_app, name="bench")
log_app = typer.Typer(help="Read rcssserver logs (.rcg any version, .rcl; gzip or not).", no_args_is_help=True)
app.add_typer(log_app, name="log")

out = Console()
err = Console(stderr=True)
T = TypeVar("T")

#: The help text of every ``--profile`` option.
PROFILE_HELP = f"Parameter profile: {', '.join(_core.profile_names())}."


def run(fn: Callable[[], T]) -> T:
    """Runs ``fn``; a goalmine error becomes a one-line message and exit code 2."""
    try:
        return fn()
    except GoalmineError as e:
        err.print(f"[bold red]error[/] ({e.kind}): {e}", highlight=False)
        raise typer.Exit(code=2) from None
    except OSError as e:  # an output directory that cannot be written, a full disk: no traceback
        err.print(f"[bold red]error[/] (os_error): {os_error_text(e)}", highlight=False)
        raise typer.Exit(code=2) from None


def os_error_text(e: OSError) -> str:
    where = f" ({e.filename})" if e.filename else ""
    return f"{e.strerror or e}{where}"


def comma_list(text: str) -> list[str]:
    """The non-empty, stripped items of a comma-separated option."""
    return [t.strip() for t in text.split(",") if t.strip()]


def workers_or_default(workers: int | None) -> int:
    """``--workers``, or every core when it is not given."""
    from goalmine import play

    return play.default_workers() if workers is None else workers


@app.command()
def version() -> None:
    """Print goalmine's version and how the Rust core was built."""
    from goalmine.cli import version_line

    out.print(version_line(), highlight=False)


def main() -> None:
    """Entry point of the ``goalmine`` console script: an OS error (an output path that cannot
    be written, a full disk) is a one-line message and exit code 2, not a traceback."""
    try:
        app()
    except OSError as e:
        err.print(f"[bold red]error[/] (os_error): {os_error_text(e)}", highlight=False)
        raise SystemExit(2) from None
