"""The inline xorshift64* generator of the compiled kernels: one ``uint64`` state per run, advanced in place.

Drawing through numba's ``np.random`` costs about 4x in the learning loop, so the kernels carry their own
generator state. :func:`demoshape.core.qlearning.seed_states` makes the per-run states.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_MUL = np.uint64(0x2545F4914F6CDD1D)
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_UNIT = 1.0 / 9007199254740992.0  # 2**-53


@njit(inline="always")
def _next(state: np.uint64) -> np.uint64:
    state ^= state >> np.uint64(12)
    state ^= state << np.uint64(25)
    state ^= state >> np.uint64(27)
    return state


@njit(inline="always")
def _uniform(state: np.uint64) -> float:
    return float((state * _MUL) >> np.uint64(11)) * _UNIT


@njit(inline="always")
def _below(state: np.uint64, n: int) -> np.int64:
    """An integer in ``[0, n)`` from the high bits (n is at most 4 here)."""
    return np.int64((((state * _MUL) >> np.uint64(32)) * np.uint64(n)) >> np.uint64(32))
