"""goalmine's exceptions, declared once; the Rust bindings raise these classes.

Every error carries a stable ``kind`` slug (for example ``"unknown_profile"``
or ``"invalid_choice"``) and a ``loc`` tuple saying where the problem is.
"""

from __future__ import annotations

__all__ = ["GoalmineError", "ParamError", "EngineError", "LogError", "LogFileError", "DatasetError", "NetError"]


class GoalmineError(Exception):
    """Root of all goalmine errors."""

    kind: str
    loc: tuple[str | int, ...]

    def __init__(self, message: str, *, kind: str = "goalmine_error", loc: tuple[str | int, ...] = ()) -> None:
        super().__init__(message)
        self.kind = kind
        self.loc = loc

    @property
    def message(self) -> str:
        return str(self.args[0]) if self.args else ""


class ParamError(GoalmineError, ValueError):
    """A parameter, profile name or option value that is invalid."""


class EngineError(GoalmineError):
    """Something the match engine refuses (e.g. an unknown player type)."""


class LogError(GoalmineError, ValueError):
    """A log file that does not parse: ``loc`` is (path, line, column) or (path, offset)."""


class LogFileError(LogError, OSError):
    """A log file that cannot be opened or read."""


class DatasetError(GoalmineError, ValueError):
    """A shot dataset that does not follow the contract, or a feature set that does not fit it."""


class NetError(GoalmineError, OSError):
    """A server that refused, failed or fell silent while goalmine's team played on it as its clients."""
