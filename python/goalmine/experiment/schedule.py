"""The experiment's schedule: seed pairs, each played twice with the sides swapped.

The seeds are goalmine-play's (``paired_schedule`` in ``crates/play/src/experiment.rs``), so the
schedule Python shows and the matches Rust plays come from one function.

>>> schedule = paired_seeds(4, base_seed=7)
>>> [(pair, side) for pair, _seed, side in schedule]
[(0, 'l'), (0, 'r'), (1, 'l'), (1, 'r')]
"""

from __future__ import annotations

from goalmine import _core
from goalmine.errors import ParamError

__all__ = ["paired_seeds"]


def paired_seeds(n_matches: int, base_seed: int) -> list[tuple[int, int, str]]:
    """The match schedule: ``(pair, seed, a_side)`` for each of ``n_matches`` matches.

    ``n_matches`` must be even and positive. Pair ``i`` (``0 <= i < n_matches / 2``)
    is played twice with the same seed: first with team A on the left
    (``a_side == "l"``), then with A on the right (``"r"``). The seed of pair ``i``
    is ``splitmix64((base_seed << 32) + i) & (2**63 - 1)``: a pure function of
    ``(base_seed, i)``, different for different base seeds (``base_seed`` 1 and 2
    share no seed, unlike ``base_seed + i``), and below 2**63 so it fits every
    integer column. ``base_seed`` must be in ``[0, 2**31)``.
    """
    if isinstance(n_matches, bool) or not isinstance(n_matches, int) or n_matches <= 0 or n_matches % 2:
        raise ParamError(
            "n_matches must be a positive even integer (each seed pair is played twice, sides swapped), "
            f"got {n_matches!r}",
            kind="invalid_matches",
            loc=("n_matches",),
        )
    if isinstance(base_seed, bool) or not isinstance(base_seed, int) or not 0 <= base_seed < 1 << 31:
        raise ParamError(
            f"base_seed must be an integer in [0, 2**31), got {base_seed!r}", kind="invalid_seed", loc=("base_seed",)
        )
    schedule = _core.paired_schedule(n_matches, base_seed)
    if schedule is None:  # the checks above are Rust's: never reached
        raise ParamError(f"no paired schedule for {n_matches} matches, base seed {base_seed}", kind="invalid_matches")
    return schedule
