"""Experiments: a condition x N seeded runs x E episodes of Q-learning in a maze.

Run ``i`` of every condition starts from the same generator state (common random numbers), so conditions are
compared run against run as far as their choices agree. Runs are independent and go through the parallel
kernel in blocks of episodes; the block size changes when progress is reported, never the numbers.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from demoshape.core import greedy_optimum, qlearning
from demoshape.core.configs import LearningSettings as LearningSettings  # defined there, re-exported
from demoshape.core.maze import Maze
from demoshape.core.transfer import start_for

Progress = Callable[[int, int], None]
"""Called with (episodes done, episodes in all) summed over runs."""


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
    """Every run of one condition, merged: what the figures and the results document read."""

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
    greedy_episodes: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    """``(boundaries,)``: the episodes after which the greedy policies were evaluated (every ``block``)."""
    greedy_curve: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    """``(runs, boundaries)`` greedy return from the start at each boundary; NaN where it never arrives."""
    closest_curve: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.int64))
    """``(runs, boundaries)`` least BFS distance to the goal the greedy walk visits (:mod:`.greedy_optimum`)."""


@dataclass(frozen=True)
class RunBlock:
    """Runs ``first .. first + count - 1`` of one condition: an independent unit of work for any executor.

    Run ``i`` gives the same numbers whichever block computes it, so a condition can be split over processes
    or machines (Dask) and merged back with :func:`merge` into exactly what one call would give.
    """

    maze: Maze
    condition: Condition
    settings: LearningSettings
    first: int
    count: int


@dataclass
class BlockResult:
    """What one :class:`RunBlock` gives back; :func:`merge` puts the blocks of a condition together."""

    first: int
    returns: np.ndarray
    steps: np.ndarray
    greedy: np.ndarray
    q_sum: np.ndarray
    """Q summed over the block's runs (summed, so that blocks merge into the mean)."""
    wall_s: float
    greedy_episodes: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    greedy_curve: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    closest_curve: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.int64))


def blocks(maze: Maze, condition: Condition, settings: LearningSettings, runs_per_block: int) -> list[RunBlock]:
    """The condition's runs cut into blocks of at most ``runs_per_block``."""
    size = max(1, runs_per_block)
    return [
        RunBlock(maze, condition, settings, first, min(size, settings.runs - first))
        for first in range(0, settings.runs, size)
    ]


def generator_states(settings: LearningSettings, first: int = 0, count: int | None = None) -> np.ndarray:
    """The generator states runs ``first .. first + count - 1`` start from (all runs when ``count`` is None)."""
    count = settings.runs - first if count is None else count
    return qlearning.seed_states(settings.seed, first + count)[first:].copy()


def run_block(block: RunBlock, progress: Progress | None = None, parallel: bool = True) -> BlockResult:
    """Learn the block's runs, episode block by episode block; ``progress`` counts run-episodes of the block."""
    maze, settings = block.maze, block.settings
    nxt, rew, terminal = maze.tables()
    start = start_for(block.condition.kind, maze, block.condition.values, settings.gamma)
    q = np.repeat(start.q[None, :, :], block.count, axis=0)
    rng = generator_states(settings, block.first, block.count)
    returns = np.zeros((block.count, settings.episodes))
    steps = np.zeros((block.count, settings.episodes), dtype=np.int64)
    dist = greedy_optimum.goal_distances(maze)
    evaluated: list[int] = []
    curve: list[np.ndarray] = []
    closest: list[np.ndarray] = []
    began = time.perf_counter()
    done = 0
    while done < settings.episodes:
        n = min(settings.block, settings.episodes - done)
        r, s = qlearning.learn(
            q,
            rng,
            nxt,
            rew,
            terminal,
            start.potential,
            maze.index(maze.start),
            settings.alpha,
            settings.gamma,
            settings.epsilon,
            n,
            settings.max_steps,
            parallel=parallel,
        )
        returns[:, done : done + n] = r
        steps[:, done : done + n] = s
        done += n
        ret, near = greedy_optimum.greedy_outcomes(q, nxt, rew, terminal, maze.index(maze.start), dist)
        evaluated.append(done)
        curve.append(ret)
        closest.append(near)
        if progress:
            progress(done * block.count, settings.episodes * block.count)
    greedy = np.array(
        [qlearning.greedy_return(q[i], nxt, rew, terminal, maze.index(maze.start)) for i in range(block.count)]
    )
    return BlockResult(
        block.first,
        returns,
        steps,
        greedy,
        q.sum(axis=0),
        time.perf_counter() - began,
        np.asarray(evaluated, dtype=np.int64),
        np.column_stack(curve) if curve else np.zeros((block.count, 0)),
        np.column_stack(closest) if closest else np.zeros((block.count, 0), dtype=np.int64),
    )


def merge(condition: Condition, settings: LearningSettings, parts: list[BlockResult]) -> ConditionResult:
    """Blocks (in any order) back into one condition's result."""
    parts = sorted(parts, key=lambda b: b.first)
    covered = [i for b in parts for i in range(b.first, b.first + len(b.greedy))]
    if covered != list(range(settings.runs)):
        raise ValueError(f"blocks cover runs {covered}, expected 0..{settings.runs - 1}")
    steps = np.vstack([b.steps for b in parts])
    return ConditionResult(
        condition,
        np.vstack([b.returns for b in parts]),
        steps,
        np.concatenate([b.greedy for b in parts]),
        sum((b.q_sum for b in parts), np.zeros_like(parts[0].q_sum)) / settings.runs,
        sum(b.wall_s for b in parts),
        int((steps >= settings.max_steps).sum()),
        parts[0].greedy_episodes,
        np.vstack([b.greedy_curve for b in parts]),
        np.vstack([b.closest_curve for b in parts]),
    )


def run_condition(
    maze: Maze,
    condition: Condition,
    settings: LearningSettings,
    progress: Progress | None = None,
    parallel: bool = True,
) -> ConditionResult:
    """All runs of a condition in this process (the parallel kernel spreads them over the cores)."""
    block = RunBlock(maze, condition, settings, 0, settings.runs)
    return merge(condition, settings, [run_block(block, progress, parallel)])
