"""Throughput figures, each against a reference measured in the same run (``demoshape bench``).

The one-core figures are measured in CPU time of the calling thread (``time.thread_time``): the kernels and the
C loop run in that thread, and on a shared machine wall time also counts the time other processes held the core,
which made same-run ratios swing by 1.5x. Each one-core figure is the best of ``REPEATS`` rounds, the rounds
alternating the variants so that all see the same conditions. The all-cores figures are wall time (best of
``REPEATS`` too), with the default lanes and with one lane a thread.
"""

from __future__ import annotations

import time
from typing import Any

import numba
import numpy as np

from demoshape.core import maze as maze_mod
from demoshape.core import qlearning
from demoshape.core.qlearning_lanes import LANES
from demoshape.core.study import bot_demonstrations
from demoshape.core.visits import Domain, count_visits, count_visits_brute
from demoshape.tools import c_reference

ALPHA, GAMMA, EPSILON = 0.1, 0.99, 0.05
REPEATS = 9
ONE_CORE_RUNS, ONE_CORE_EPISODES = 8, 30


def _parallel_rates(maze: maze_mod.Maze, runs: int, episodes: int, lanes: tuple[int, ...]) -> dict[int, float]:
    """Agent-steps per wall-second of the threaded kernel for each lane count, best of REPEATS alternating rounds."""
    nxt, rew, terminal = maze.tables()
    args = (nxt, rew, terminal, None, maze.index(maze.start), ALPHA, GAMMA, EPSILON)
    best = dict.fromkeys(lanes, 0.0)
    for n in lanes:  # compile outside the timing
        qlearning.learn(np.zeros((1, maze.n_states, 4)), qlearning.seed_states(1, 1), *args, 1, 1000, lanes=n)
    for _ in range(REPEATS):
        for n in lanes:
            q = np.zeros((runs, maze.n_states, 4))
            rng = qlearning.seed_states(1, runs)
            t = time.perf_counter()
            _, steps = qlearning.learn(q, rng, *args, episodes, 5_000_000, parallel=True, lanes=n)
            best[n] = max(best[n], float(steps.sum()) / (time.perf_counter() - t))
    return best


def _one_core_rates(maze: maze_mod.Maze, variants: list[str]) -> dict[str, float]:
    """Agent-steps per CPU-second of each variant ("C", or "lanes=R" for the kernel), best of REPEATS rounds.

    Every variant does the same work (the same runs, seeds and episodes); the first round also checks that they
    all end with the same Q tables, which is what makes the ratios compare like with like.
    """
    nxt, rew, terminal = maze.tables()
    start = maze.index(maze.start)
    args = (nxt, rew, terminal, None, start, ALPHA, GAMMA, EPSILON)

    def once(variant: str) -> tuple[float, np.ndarray]:
        q = np.zeros((ONE_CORE_RUNS, maze.n_states, 4))
        rng = qlearning.seed_states(1, ONE_CORE_RUNS)
        t = time.thread_time()
        if variant == "C":
            _, steps = c_reference.learn_c(q, rng, *args, ONE_CORE_EPISODES, 5_000_000)
        else:
            lanes = int(variant.removeprefix("lanes="))
            _, steps = qlearning.learn(q, rng, *args, ONE_CORE_EPISODES, 5_000_000, parallel=False, lanes=lanes)
        return float(steps.sum()) / max(time.thread_time() - t, 1e-9), q

    for variant in variants:  # compile (numba, cached on disk) and build (C) outside the timing
        q = np.zeros((1, maze.n_states, 4))
        if variant == "C":
            c_reference.learn_c(q, qlearning.seed_states(1, 1), *args, 1, 1000)
        else:
            lanes = int(variant.removeprefix("lanes="))
            qlearning.learn(q, qlearning.seed_states(1, 1), *args, 1, 1000, parallel=False, lanes=lanes)
    best = dict.fromkeys(variants, 0.0)
    reference: np.ndarray | None = None
    for round_ in range(REPEATS):
        for variant in variants:
            rate, q = once(variant)
            if round_ == 0:
                if reference is None:
                    reference = q
                elif not np.array_equal(q, reference):
                    raise AssertionError(f"{variant} did not do the same work as {variants[0]}")
            best[variant] = max(best[variant], rate)
    return best


def _python_rate(maze: maze_mod.Maze, max_steps: int) -> float:
    nxt, rew, terminal = maze.tables()
    q = [[0.0] * 4 for _ in range(maze.n_states)]
    seed = int(qlearning.seed_states(1, 1)[0])
    t = time.thread_time()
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
    return sum(steps) / (time.thread_time() - t)


def run_core_bench(maze_name: str = "fig3") -> dict[str, Any]:
    """Kernel on one core, kernel on all cores, the pure-Python loop, and visit counting vs its brute force."""
    maze = maze_mod.load(maze_name)
    threads = numba.get_num_threads()
    why_no_c = c_reference.available()
    variants = [f"lanes={n}" for n in (1, *LANES)] + ([] if why_no_c else ["C"])
    rates = _one_core_rates(maze, variants)
    one = rates["lanes=1"]
    lane_rates = {n: rates[f"lanes={n}"] for n in (1, *LANES)}
    best_lanes = max(lane_rates, key=lambda n: lane_rates[n])
    c_rate = rates.get("C")
    parallel = _parallel_rates(maze, runs=8 * threads, episodes=30, lanes=(qlearning.DEFAULT_LANES, 1))
    many, many_serial = parallel[qlearning.DEFAULT_LANES], parallel[1]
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
            "parallel_speedup": many / lane_rates[qlearning.DEFAULT_LANES],
            "kernel_vs_python": one / python,
            "interleaved_steps_per_s": lane_rates[best_lanes],
            "interleaved_lanes": best_lanes,
            "default_lanes": qlearning.DEFAULT_LANES,
            "lanes_steps_per_s": {str(n): rate for n, rate in lane_rates.items()},
            "parallel_lanes1_steps_per_s": many_serial,
            "c_steps_per_s": c_rate,
            "kernel_vs_c": None if c_rate is None else lane_rates[best_lanes] / c_rate,
            "serial_kernel_vs_c": None if c_rate is None else one / c_rate,
            "c_compiler": None if why_no_c else f"{c_reference.compiler()} {' '.join(c_reference.FLAGS[:2])}",
            "c_unavailable": why_no_c,
            "timing": f"best of {REPEATS} rounds; one core in thread CPU time, all cores in wall time",
        },
        "visits": {
            "radius": radius,
            "points": len(points),
            "visits_per_s": fast,
            "brute_visits_per_s": brute,
            "vs_brute": fast / brute,
        },
    }
