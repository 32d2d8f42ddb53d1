"""The command line's one progress display: rich bars on stderr, drawn on terminals only.

A command opens :func:`bars` around its long work and adds one :class:`Bar` per job; the bar is
the ``progress(done, total)`` callback the runners take. :func:`step` is the same display with one
bar of unknown length (a spinner) for a step that reports no progress.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

from goalmine.cli.app import err

if TYPE_CHECKING:
    from rich.progress import Progress, ProgressColumn, TaskID

# rich.progress is imported when a display opens, not when a command module registers its
# commands: `goalmine --help` never draws a bar (BENCHMARKS.md, "Command-line start-up").


def _when_sized(column: ProgressColumn) -> ProgressColumn:
    """``column``, shown only for a bar of known length (a count or time left means nothing without it)."""
    from rich.progress import ProgressColumn, Task
    from rich.text import Text

    class WhenSized(ProgressColumn):
        def render(self, task: Task) -> Any:
            return Text("") if task.total is None else column.render(task)

    return WhenSized()


class Bar:
    """One line of the display."""

    def __init__(self, progress: Progress, task: TaskID) -> None:
        self._progress, self._task = progress, task

    def __call__(self, done: int, total: int | None = None) -> None:
        """The runners' ``progress(done, total)`` callback (``total`` may be learnt as they go)."""
        if total is None:
            self._progress.update(self._task, completed=done)
        else:
            self._progress.update(self._task, completed=done, total=total)

    def describe(self, description: str) -> None:
        self._progress.update(self._task, description=description)


class Bars:
    """The open display; :meth:`add` puts a bar on it."""

    def __init__(self, progress: Progress) -> None:
        self._progress = progress

    def add(self, description: str, total: int | None = None) -> Bar:
        return Bar(self._progress, self._progress.add_task(description, total=total))


@contextmanager
def bars(*, transient: bool = False) -> Iterator[Bars]:
    """The progress display on stderr for the duration of the block; off when stderr is no terminal."""
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, SpinnerColumn, TextColumn,
                               TimeElapsedColumn, TimeRemainingColumn)

    with Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), _when_sized(MofNCompleteColumn()),
                  TimeElapsedColumn(), _when_sized(TimeRemainingColumn()), console=err, transient=transient,
                  disable=not err.is_terminal) as progress:
        yield Bars(progress)


@contextmanager
def step(text: str) -> Iterator[None]:
    """A spinner with elapsed time while a step that reports no progress runs."""
    with bars(transient=True) as display:
        display.add(text)
        yield
