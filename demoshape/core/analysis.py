"""The source side of transfer: demonstrations -> visit counts -> L (sec. 3.3), and the RL-value variant.

:class:`~demoshape.core.configs.AgentSettings` holds the researcher's choices (distance unit, given beacons,
counting target, L model, cross-validation folds); its defaults are the paper's method, and the analysis
document records them so that the analysis can be rerun.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from demoshape.core.agent_space import AgentSpace, beacons_around, given_beacons
from demoshape.core.configs import AgentSettings
from demoshape.core.demos_format import Demonstration
from demoshape.core.flappy import Physics
from demoshape.core.source_rl import counting_domain, state_values
from demoshape.core.value_model import LinearValueModel, fit
from demoshape.core.visits import Domain, count_visits

GOAL = (0.0, 0.0)
"""The source task's goal in counting coordinates: at the next tube's right edge, on its window's middle line."""
NEAR_GOAL = (1.0, 0.0)
"""Beacon 5's offset from the goal: one unit before it, as the maze's beacon 5 is one cell from its goal."""


def source_agent_space(physics: Physics, beacon_seed: int = 0, agent: AgentSettings | None = None) -> AgentSpace:
    """The flappy beacons: 5th next to the goal, four seeded in the counting domain or given, in L's unit.

    The four are at ``agent.source_beacons`` when given, else at ``beacon_seed``'s offsets; all five are read in
    ``agent.distance_unit``.
    """
    agent = agent or AgentSettings()
    if agent.source_beacons:
        space = given_beacons(GOAL, NEAR_GOAL, agent.source_beacons)
    else:
        d = counting_domain(physics)
        space = beacons_around(GOAL, NEAR_GOAL, (d.x_min, d.y_min), (d.x_max, d.y_max), beacon_seed)
    return space if agent.distance_unit == 1.0 else replace(space, unit=agent.distance_unit)


def count_targets(counts: np.ndarray, target: str) -> np.ndarray:
    """What L is fitted to: the counts themselves (``n``) or ``log(1 + n)`` (``log1p``), flattened."""
    flat = np.asarray(counts).ravel()
    if target == "n":
        return flat
    if target == "log1p":
        logged: np.ndarray = np.log1p(flat.astype(float))
        return logged
    raise ValueError(f"unknown counting target {target!r}; expected n or log1p")


def fit_l(readings: np.ndarray, targets: np.ndarray, agent: AgentSettings) -> LinearValueModel:
    """L with the agent settings' model, penalty and cross-validation folds."""
    return fit(readings, targets, agent.l_model, agent.ridge_penalty, agent.cv_folds, agent.cv_seed)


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
    agent: AgentSettings = field(default_factory=AgentSettings)
    """The choices this analysis was made with."""

    def to_dict(self) -> dict[str, object]:
        """The analysis as JSON (what the server stores and a study document embeds)."""
        return {
            "demos": self.demos,
            "radius": self.radius,
            "domain": self.domain.to_dict(),
            "counts": self.counts.tolist(),
            "beacons": self.agent_space.to_list(),
            "coefficients": self.model.coefficients.tolist(),
            "r2": self.model.r2,
            "episode_ids": list(self.episode_ids),
            "cv_r2": self.model.cv_r2,
            "agent": self.agent.to_dict(),
        }


def successful(demos: Sequence[Demonstration]) -> list[Demonstration]:
    """The episodes that passed their tube: only these are counted."""
    return [d for d in demos if d.success]


def analyze(
    demos: Sequence[Demonstration],
    radius: float,
    physics: Physics | None = None,
    beacon_seed: int = 0,
    agent: AgentSettings | None = None,
) -> Analysis:
    """Count the successful demonstrations' visits within ``radius`` and fit L to them (eq. 11)."""
    agent = agent or AgentSettings()
    used = successful(demos)
    if not used:
        raise ValueError("no successful demonstrations to count")
    physics = physics or used[0].physics
    domain = counting_domain(physics)
    points = np.vstack([d.counting_states() for d in used])
    counts = count_visits(points, domain, radius)
    space = source_agent_space(physics, beacon_seed, agent)
    model = fit_l(space.readings(domain.states()), count_targets(counts, agent.count_target), agent)
    return Analysis(len(used), radius, domain, counts, space, model, tuple(d.episode_id for d in used), agent)


def analyze_rl(
    physics: Physics,
    beacon_seed: int = 0,
    ticks: int = 3_000_000,
    seed: int = 0,
    agent: AgentSettings | None = None,
) -> Analysis:
    """L fitted to the state values of Q-learning run in the source task, over the states it visited.

    The values are fitted as they are: ``agent.count_target`` concerns visit counts only.
    """
    agent = agent or AgentSettings()
    values, visited = state_values(physics, ticks=ticks, seed=seed)
    domain = counting_domain(physics)
    space = source_agent_space(physics, beacon_seed, agent)
    model = fit_l(space.readings(domain.states()[visited.ravel()]), values.ravel()[visited.ravel()], agent)
    return Analysis(0, 0.0, domain, values, space, model, agent=agent)
