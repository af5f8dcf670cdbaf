"""The source side of transfer: demonstrations -> visit counts -> L (sec. 3.3), and the RL-value variant."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from demoshape.core.agent_space import AgentSpace, beacons_around
from demoshape.core.demos_format import Demonstration
from demoshape.core.flappy import Physics
from demoshape.core.source_rl import counting_domain, state_values
from demoshape.core.value_model import LinearValueModel, fit
from demoshape.core.visits import Domain, count_visits

GOAL = (0.0, 0.0)
"""The source task's goal in counting coordinates: at the next tube's right edge, on its window's middle line."""
NEAR_GOAL = (1.0, 0.0)
"""Beacon 5's offset from the goal: one unit before it, as the maze's beacon 5 is one cell from its goal."""


def source_agent_space(physics: Physics, beacon_seed: int = 0) -> AgentSpace:
    """The flappy beacons: 5th next to the goal, four at seeded offsets inside the counting domain."""
    d = counting_domain(physics)
    return beacons_around(GOAL, NEAR_GOAL, (d.x_min, d.y_min), (d.x_max, d.y_max), beacon_seed)


@dataclass(frozen=True)
class Analysis:
    """Counts and L for one set of demonstrations and one radius."""

    demos: int
    radius: float
    domain: Domain
    counts: np.ndarray
    agent_space: AgentSpace
    model: LinearValueModel
    episode_ids: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, object]:
        return {
            "demos": self.demos,
            "radius": self.radius,
            "domain": self.domain.to_dict(),
            "counts": self.counts.tolist(),
            "beacons": self.agent_space.to_list(),
            "coefficients": self.model.coefficients.tolist(),
            "r2": self.model.r2,
            "episode_ids": list(self.episode_ids),
        }


def successful(demos: Sequence[Demonstration]) -> list[Demonstration]:
    return [d for d in demos if d.success]


def analyze(
    demos: Sequence[Demonstration], radius: float, physics: Physics | None = None, beacon_seed: int = 0
) -> Analysis:
    """Count the successful demonstrations' visits within ``radius`` and fit L to them (eq. 11)."""
    used = successful(demos)
    if not used:
        raise ValueError("no successful demonstrations to count")
    physics = physics or used[0].physics
    domain = counting_domain(physics)
    points = np.vstack([d.counting_states() for d in used])
    counts = count_visits(points, domain, radius)
    space = source_agent_space(physics, beacon_seed)
    model = fit(space.readings(domain.states()), counts.ravel())
    return Analysis(len(used), radius, domain, counts, space, model, tuple(d.episode_id for d in used))


def analyze_rl(physics: Physics, beacon_seed: int = 0, ticks: int = 3_000_000, seed: int = 0) -> Analysis:
    """L fitted to the state values of Q-learning run in the source task, over the states it visited."""
    values, visited = state_values(physics, ticks=ticks, seed=seed)
    domain = counting_domain(physics)
    space = source_agent_space(physics, beacon_seed)
    model = fit(space.readings(domain.states()[visited.ravel()]), values.ravel()[visited.ravel()])
    return Analysis(0, 0.0, domain, values, space, model)
