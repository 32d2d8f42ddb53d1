"""goalmine: when and where to shoot in RoboCup Soccer 2D.

The public API is small for now: the kick-noise report (:mod:`goalmine.physics`),
server parameters of the built-in profiles, and the error classes.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from goalmine import _core
from goalmine.errors import EngineError, GoalmineError, ParamError

if TYPE_CHECKING:
    from goalmine.physics import KickNoiseReport, kick_noise

__version__: str = _core.__version__

__all__ = [
    "__version__",
    "EngineError",
    "GoalmineError",
    "KickNoiseReport",
    "ParamError",
    "build_profile",
    "kick_noise",
    "profile_names",
    "server_params",
]


def build_profile() -> str:
    """``"release"`` or ``"debug"``: how the Rust extension was compiled."""
    return _core.build_profile()


def profile_names() -> list[str]:
    """The names of the built-in parameter profiles (``v19``, ``v11``)."""
    return _core.profile_names()


def server_params(profile: str = "v19") -> dict[str, float | int | bool | str]:
    """Every server parameter of a built-in profile, in rcssserver's names."""
    return _core.server_params(profile)


def __getattr__(name: str) -> Any:
    # The kick-noise report needs numpy: loaded on first use, so that `import goalmine` (and the
    # command line) stays light.
    if name in ("KickNoiseReport", "kick_noise"):
        from goalmine import physics

        return getattr(physics, name)
    raise AttributeError(f"module 'goalmine' has no attribute {name!r}")
