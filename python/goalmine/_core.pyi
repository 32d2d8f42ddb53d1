"""Stubs for goalmine's Rust extension module (private: use the public modules)."""

from typing import Any, Literal, TypedDict

__all__ = ["__version__", "build_profile", "profile_names", "server_params", "kick_noise", "read_rcg", "read_rcl", "log_info"]

__version__: str

class _KickNoiseDict(TypedDict):
    profile: str
    trials: int
    distances: list[float]
    std: list[float]
    mean: list[float]
    reached: list[int]
    kok: list[float]
    v0: float
    d_max: float
    fit_a: float

def build_profile() -> Literal["release", "debug"]: ...
def profile_names() -> list[str]: ...
def server_params(profile: str) -> dict[str, float | int | bool | str]: ...
def kick_noise(
    profile: str,
    trials: int,
    seed: int,
    distances: list[float],
    source: str = "kick",
) -> _KickNoiseDict: ...
def read_rcg(path: str, lenient: bool = False) -> dict[str, Any]: ...
def read_rcl(path: str, lenient: bool = False) -> dict[str, Any]: ...
def log_info(path: str, lenient: bool = False) -> str: ...
