"""``goalmine log info``: what it prints, in one place, without typer or rich.

The typer command (:mod:`goalmine.cli.data`) and the fast path of :func:`goalmine.cli.main` both
call :func:`print_log_info`, so the two cannot drift apart. Reading a 25 MB log takes ~0.1 s; the
typer app around it took twice that (BENCHMARKS.md, "Command-line start-up"), hence the fast path
for the plain form ``log info FILES... [--json] [--lenient]`` (:func:`fast_argv`); anything else
(``--help``, ``--no-lenient``, ``--``, an unknown option) goes through typer as before.
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

__all__ = ["fast_argv", "print_log_info", "summary_lines"]

_BOLD, _YELLOW, _BOLD_RED = "1", "33", "1;31"


def _styled(text: str, sgr: str, stream: TextIO) -> str:
    """``text`` in the ANSI style ``sgr`` on a colour terminal (as rich would print it), else plain."""
    if not stream.isatty() or "NO_COLOR" in os.environ or os.environ.get("TERM") == "dumb":
        return text
    return f"\x1b[{sgr}m{text}\x1b[0m"


def summary_lines(summary: dict[str, Any], stream: TextIO) -> list[str]:
    """The text lines of one log's summary (:func:`goalmine.logs.info`), styled for ``stream``."""
    goals = ", ".join(f"{g['cycle']}{g['side']}{' (own goal)' if g['own_goal'] else ''}" for g in summary["goals"])
    teams, score = summary["teams"], summary["score"]
    lines = [
        _styled(str(summary["file"]), _BOLD, stream),
        f"  format {summary['version']} ({summary['server_hint']}), {teams[0]} {score[0]}-{score[1]} {teams[1]}",
        f"  {summary['frames']} frames, cycles {summary['first_cycle']}..{summary['last_cycle']}; "
        f"kicks {summary['kicks']}, catches {summary['catches']}, tackles {summary['tackles']}",
        f"  goals: {goals or 'none'}",
    ]
    lines += [f"  {_styled('warning', _YELLOW, stream)}: {w}" for w in summary["warnings"]]
    return lines


def print_log_info(files: Sequence[Path], *, as_json: bool, lenient: bool) -> int:
    """Prints each log's summary (one JSON object a line with ``as_json``) on stdout and each
    unreadable log's error on stderr; returns the exit code (2 when any log failed, else 0)."""
    from goalmine import logs
    from goalmine.errors import GoalmineError

    failed = False
    for path in files:
        try:
            summary = logs.info(path, lenient=lenient)
        except GoalmineError as e:
            print(f"{_styled('error', _BOLD_RED, sys.stderr)} ({e.kind}) {path}: {e}", file=sys.stderr)
            failed = True
            continue
        if as_json:
            print(json.dumps(summary))
        else:
            print("\n".join(summary_lines(summary, sys.stdout)))
    return 2 if failed else 0


def fast_argv(args: Sequence[str]) -> tuple[list[Path], bool, bool] | None:
    """``(files, as_json, lenient)`` when ``args`` (argv without the program) is
    ``log info FILES... [--json] [--lenient]`` in any order, else None (typer parses it)."""
    if len(args) < 3 or args[0] != "log" or args[1] != "info":
        return None
    files: list[Path] = []
    flags: set[str] = set()
    for arg in args[2:]:
        if arg in ("--json", "--lenient"):
            flags.add(arg)
        elif arg.startswith("-"):
            return None
        else:
            files.append(Path(arg))
    if not files:
        return None
    return files, "--json" in flags, "--lenient" in flags
