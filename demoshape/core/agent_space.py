"""The agent space shared by both tasks (sec. 3.3): five beacons and their signals.

Each task places its beacons in its own coordinates, relative to its goal: the 5th near the goal, the other
four at fixed random offsets (or where the researcher puts them). A state's reading of beacon j is
``1 / ((dist_j / unit)^2 + 0.1)`` (eq. 10 with unit 1). In the paper's units the reading is a spike: it exceeds
10 % of its peak within about one unit of the beacon only, so on the 16,281 counting states it says almost nothing
about most of them; a larger ``unit`` spreads it. Both tasks must read with the same unit: a model fitted on one
task's readings transfers to the other only because the readings mean the same thing in both.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

N_BEACONS = 5
SIGNAL_BIAS = 0.1
"""Eq. 10's bias: keeps the reading finite on the beacon itself."""


@dataclass(frozen=True)
class AgentSpace:
    """Where one task's five beacons stand; a state is described to L only by its readings of them."""

    beacons: np.ndarray
    """``(5, 2)`` beacon positions in the task's own coordinates; row 4 is the beacon near the goal."""
    unit: float = 1.0
    """The distance that counts as 1 in eq. 10 (1: the paper's units)."""

    def __post_init__(self) -> None:
        if self.beacons.shape != (N_BEACONS, 2):
            raise ValueError(f"expected {N_BEACONS} beacons as (x, y) pairs, got shape {self.beacons.shape}")
        if not self.unit > 0:
            raise ValueError(f"the distance unit must be > 0, got {self.unit}")

    def readings(self, points: np.ndarray) -> np.ndarray:
        """Eq. 10 for every point: ``(n, 2)`` points give ``(n, 5)`` readings (unit 1 divides exactly)."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        sq = (((pts[:, None, :] - self.beacons[None, :, :]) / self.unit) ** 2).sum(axis=2)
        signal: np.ndarray = 1.0 / (sq + SIGNAL_BIAS)
        return signal

    def to_list(self) -> list[list[float]]:
        """The beacons as ``[[x, y], ...]`` for JSON documents and figures."""
        pairs: list[list[float]] = self.beacons.tolist()
        return pairs


def beacons_around(
    goal: tuple[float, float],
    near_goal: tuple[float, float],
    low: tuple[float, float],
    high: tuple[float, float],
    seed: int,
) -> AgentSpace:
    """Four beacons at seeded uniform positions in the box ``[low, high]`` and the 5th at ``goal + near_goal``.

    The positions are integer so that a beacon sits on a state (or a cell) of its task.
    """
    rng = np.random.default_rng(seed)
    lo = np.asarray(low, dtype=float)
    hi = np.asarray(high, dtype=float)
    others = np.rint(lo + rng.random((N_BEACONS - 1, 2)) * (hi - lo))
    fifth = np.asarray(goal, dtype=float) + np.asarray(near_goal, dtype=float)
    return AgentSpace(np.vstack([others, fifth]))


def given_beacons(
    goal: tuple[float, float], near_goal: tuple[float, float], positions: tuple[float, ...] | np.ndarray
) -> AgentSpace:
    """The four random beacons where the researcher puts them (``x1, y1, ..., x4, y4``), the 5th at its place.

    Unlike :func:`beacons_around` the positions are kept as given (a beacon between states is allowed).
    """
    others = np.asarray(positions, dtype=float).reshape(-1, 2)
    if others.shape != (N_BEACONS - 1, 2):
        raise ValueError(f"expected {N_BEACONS - 1} beacons as x, y values, got {np.asarray(positions).size} values")
    fifth = np.asarray(goal, dtype=float) + np.asarray(near_goal, dtype=float)
    return AgentSpace(np.vstack([others, fifth]))
