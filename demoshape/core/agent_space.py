"""The agent space shared by both tasks (sec. 3.3): five beacons and their signals.

Each task places its beacons in its own coordinates, relative to its goal: the 5th near the goal, the other
four at fixed random offsets. A state's reading of beacon j is ``1 / (dist_j^2 + 0.1)`` (eq. 10). Because the
readings mean the same thing in both tasks, a model fitted on one task's readings transfers to the other.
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

    def __post_init__(self) -> None:
        if self.beacons.shape != (N_BEACONS, 2):
            raise ValueError(f"expected {N_BEACONS} beacons as (x, y) pairs, got shape {self.beacons.shape}")

    def readings(self, points: np.ndarray) -> np.ndarray:
        """Eq. 10 for every point: ``(n, 2)`` points give ``(n, 5)`` readings."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        sq = ((pts[:, None, :] - self.beacons[None, :, :]) ** 2).sum(axis=2)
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
