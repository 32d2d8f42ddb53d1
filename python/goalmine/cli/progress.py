"""The command line's one progress display: rich bars on stderr, drawn on terminals only.

A command opens :func:`bars` around its long work and adds one :class:`Bar` per job; the bar is
the ``progress(done, total)`` callback the runners take. :func:`step` is the same display with one
bar of unknown length (a spinner) for a step that reports no progress.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from rich.progress import (BarColumn, MofNCompleteColumn, Progress, ProgressColumn, SpinnerColumn, Task, TaskID,
                           TextColumn, TimeElapsedColumn, TimeRemainingColumn)
from rich.console import RenderableType
from rich.text import Text

from goalmine.cli.app import err


class _WhenSized(ProgressColumn):
    """A column shown only for a bar of known length (a count or time left means nothing without it)."""

    def __init__(self, column: ProgressColumn) -> None:
        super().__init__()
        self.column = column

    def render(self, task: Task) -> RenderableType:
        return Text("") if task.total is None else self.column.render(task)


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
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), _WhenSized(MofNCompleteColumn()),
                  TimeElapsedColumn(), _WhenSized(TimeRemainingColumn()), console=err, transient=transient,
                  disable=not err.is_terminal) as progress:
        yield Bars(progress)


@contextmanager
def step(text: str) -> Iterator[None]:
    """A spinner with elapsed time while a step that reports no progress runs."""
    with bars(transient=True) as display:
        display.add(text)
        yield
