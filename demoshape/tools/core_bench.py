"""Throughput figures, each against a reference measured in the same run (``demoshape bench``)."""

from __future__ import annotations

import time
from typing import Any

import numba
import numpy as np

from demoshape.core import maze as maze_mod
from demoshape.core import qlearning
from demoshape.core.study import bot_demonstrations
from demoshape.core.visits import Domain, count_visits, count_visits_brute

ALPHA, GAMMA, EPSILON = 0.1, 0.99, 0.05


def _kernel_rate(maze: maze_mod.Maze, runs: int, episodes: int, parallel: bool) -> float:
    nxt, rew, terminal = maze.tables()
    start = maze.index(maze.start)
    q = np.zeros((runs, maze.n_states, 4))
    rng = qlearning.seed_states(1, runs)
    qlearning.learn(
        q[:1].copy(), rng[:1].copy(), nxt, rew, terminal, None, start, ALPHA, GAMMA, EPSILON, 1, 1000, parallel=parallel
    )  # compile outside the timing
    t = time.perf_counter()
    _, steps = qlearning.learn(
        q, rng, nxt, rew, terminal, None, start, ALPHA, GAMMA, EPSILON, episodes, 5_000_000, parallel=parallel
    )
    return float(steps.sum()) / (time.perf_counter() - t)


def _python_rate(maze: maze_mod.Maze, max_steps: int) -> float:
    nxt, rew, terminal = maze.tables()
    q = [[0.0] * 4 for _ in range(maze.n_states)]
    seed = int(qlearning.seed_states(1, 1)[0])
    t = time.perf_counter()
    _, steps, _ = qlearning.learn_python(
        q,
        seed,
        nxt.tolist(),
        rew.tolist(),
        int(np.flatnonzero(terminal)[0]),
        None,
        maze.index(maze.start),
        ALPHA,
        GAMMA,
        EPSILON,
        1,
        max_steps,
    )
    return sum(steps) / (time.perf_counter() - t)


def run_core_bench(maze_name: str = "fig3") -> dict[str, Any]:
    """Kernel on one core, kernel on all cores, the pure-Python loop, and visit counting vs its brute force."""
    maze = maze_mod.load(maze_name)
    threads = numba.get_num_threads()
    one = _kernel_rate(maze, runs=2, episodes=30, parallel=False)
    many = _kernel_rate(maze, runs=8 * threads, episodes=30, parallel=True)
    python = _python_rate(maze, max_steps=300_000)

    demos = bot_demonstrations(100)
    points = np.vstack([d.counting_states() for d in demos if d.success])
    points = np.tile(points, (max(1, 1_000_000 // len(points)), 1))
    domain = Domain(0, 80, -100, 100)
    radius = 5.0
    count_visits(points[:10], domain, radius)
    t = time.perf_counter()
    count_visits(points, domain, radius)
    fast = len(points) / (time.perf_counter() - t)
    small = points[:2000]
    t = time.perf_counter()
    count_visits_brute(small, domain, radius)
    brute = len(small) / (time.perf_counter() - t)
    return {
        "qlearning": {
            "maze": maze_name,
            "threads": threads,
            "kernel_steps_per_s": one,
            "parallel_steps_per_s": many,
            "python_steps_per_s": python,
            "parallel_speedup": many / one,
            "kernel_vs_python": one / python,
        },
        "visits": {
            "radius": radius,
            "points": len(points),
            "visits_per_s": fast,
            "brute_visits_per_s": brute,
            "vs_brute": fast / brute,
        },
    }
