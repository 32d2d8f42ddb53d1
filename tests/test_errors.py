"""The one mapping from Rust errors to goalmine.errors."""

from __future__ import annotations

import pytest

import goalmine
from goalmine import _core
from goalmine.errors import EngineError, GoalmineError, ParamError


def test_hierarchy() -> None:
    assert issubclass(ParamError, GoalmineError) and issubclass(ParamError, ValueError)
    assert issubclass(EngineError, GoalmineError)
    assert not issubclass(EngineError, ValueError)
    assert goalmine.ParamError is ParamError


def test_error_carries_kind_and_loc() -> None:
    e = ParamError("bad", kind="param_bad_value", loc=("ball_decay",))
    assert (e.kind, e.loc, e.message, str(e)) == ("param_bad_value", ("ball_decay",), "bad", "bad")
    assert GoalmineError("x").kind == "goalmine_error"


@pytest.mark.parametrize("call", [
    lambda: _core.kick_noise("v12", 10, 1, [10.0], "kick"),
    lambda: _core.server_params("v12"),
    lambda: goalmine.kick_noise("v12", trials=10),
])
def test_unknown_profile_lists_valid_names(call: object) -> None:
    with pytest.raises(ParamError) as info:
        call()  # type: ignore[operator]
    err = info.value
    assert type(err) is ParamError
    assert err.kind == "unknown_profile"
    assert "v12" in str(err)
    for name in _core.profile_names():
        assert name in str(err)


def test_unknown_profile_is_a_value_error() -> None:
    with pytest.raises(ValueError):
        _core.server_params("nope")


def test_bad_source() -> None:
    with pytest.raises(ParamError) as info:
        _core.kick_noise("v19", 10, 1, [10.0], "boot")
    assert info.value.kind == "invalid_choice"
    assert str(info.value) == "source: `boot` is not one of kick, trainer"
