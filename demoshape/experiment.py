"""Experiments: a condition x N seeded runs x E episodes of Q-learning in a maze.

Run ``i`` of every condition starts from the same generator state (common random numbers), so conditions are
compared run against run as far as their choices agree. Runs are independent and go through the parallel
kernel in blocks of episodes; the block size changes when progress is reported, never the numbers.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from demoshape import qlearning
from demoshape.maze import Maze
from demoshape.transfer import start_for

Progress = Callable[[int, int], None]
"""Called with (episodes done, episodes in all) summed over runs."""


@dataclass(frozen=True)
class LearningSettings:
    runs: int = 40
    """Independent runs per condition."""
    episodes: int = 100
    """Episodes per run."""
    alpha: float = 0.1
    """Learning rate of eq. 1."""
    gamma: float = 0.99
    """Discount factor."""
    epsilon: float = 0.05
    """Probability of a random action."""
    max_steps: int = 5_000_000
    """Agent steps after which an episode is cut (counted in ``truncated``)."""
    seed: int = 0
    """Seed of the runs' generators."""
    block: int = 10
    """Episodes per kernel call: progress granularity only."""

    def to_dict(self) -> dict[str, float | int]:
        return asdict(self)


@dataclass(frozen=True)
class Condition:
    """One learning condition: its kind and, for transfer kinds, the values V it transfers."""

    name: str
    kind: str
    demos: int | None = None
    radius: float | None = None
    values: np.ndarray | None = field(default=None, repr=False)


@dataclass
class ConditionResult:
    condition: Condition
    returns: np.ndarray
    """``(runs, episodes)`` undiscounted returns (the task's rewards, never shaped ones)."""
    steps: np.ndarray
    """``(runs, episodes)`` agent steps."""
    greedy: np.ndarray
    """``(runs,)`` return of each run's final greedy policy from the start; NaN where it never arrives."""
    mean_q: np.ndarray
    """``(states, 4)`` Q averaged over the runs, for the policy and value figures."""
    wall_s: float
    truncated: int
    """Episodes cut at ``max_steps`` (their returns are partial)."""


def run_condition(maze: Maze, condition: Condition, settings: LearningSettings,
                  progress: Progress | None = None, parallel: bool = True) -> ConditionResult:
    nxt, rew, terminal = maze.tables()
    start = start_for(condition.kind, maze, condition.values, settings.gamma)
    q = np.repeat(start.q[None, :, :], settings.runs, axis=0)
    rng = qlearning.seed_states(settings.seed, settings.runs)
    returns = np.zeros((settings.runs, settings.episodes))
    steps = np.zeros((settings.runs, settings.episodes), dtype=np.int64)
    began = time.perf_counter()
    done = 0
    while done < settings.episodes:
        n = min(settings.block, settings.episodes - done)
        r, s = qlearning.learn(q, rng, nxt, rew, terminal, start.potential, maze.index(maze.start),
                               settings.alpha, settings.gamma, settings.epsilon, n, settings.max_steps,
                               parallel=parallel)
        returns[:, done:done + n] = r
        steps[:, done:done + n] = s
        done += n
        if progress:
            progress(done * settings.runs, settings.episodes * settings.runs)
    greedy = np.array([qlearning.greedy_return(q[i], nxt, rew, terminal, maze.index(maze.start))
                       for i in range(settings.runs)])
    return ConditionResult(condition, returns, steps, greedy, q.mean(axis=0), time.perf_counter() - began,
                           int((steps >= settings.max_steps).sum()))
