"""Greedy optimum at block boundaries: the compiled walk against a plain one, BFS, and the document by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape.core import maze as maze_mod
from demoshape.core import qlearning
from demoshape.core.configs import LearningSettings
from demoshape.core.experiment import Condition, run_condition
from demoshape.core.greedy_optimum import goal_distances, greedy_optimum_document, greedy_outcomes
from demoshape.core.maze import SHIPPED
from demoshape.core.transfer import ValueScale, condition_values

TINY = "S.W.\n..C.\n...G\n"


def _plain_walk(q: np.ndarray, maze: maze_mod.Maze, dist: np.ndarray) -> tuple[float, int]:
    """The greedy walk written out: first best action, at most states + 1 moves."""
    nxt, rew, terminal = maze.tables()
    s, total, best = maze.index(maze.start), 0.0, int(dist[maze.index(maze.start)])
    for _ in range(maze.n_states + 1):
        a = max(range(4), key=lambda b: (q[s, b], -b))
        total += rew[s, a]
        s = int(nxt[s, a])
        if dist[s] >= 0:
            best = min(best, int(dist[s]))
        if terminal[s]:
            return total, best
    return math.nan, best


def test_goal_distances_by_hand_and_against_bfs_from_the_start() -> None:
    maze = maze_mod.parse(TINY)
    dist = goal_distances(maze).reshape(maze.rows, maze.cols)
    assert dist.tolist() == [[5, 4, -1, 2], [4, 3, -1, 1], [3, 2, 1, 0]]  # -1: the wall and the cliff
    for name in SHIPPED:
        m = maze_mod.load(name)
        assert goal_distances(m)[m.index(m.start)] == m.shortest_path()


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["tiny", *SHIPPED]), st.integers(0, 2**32 - 1), st.sampled_from([1.0, 1e-3]))
def test_the_compiled_walk_is_the_plain_walk_and_the_kernels_greedy_return(name: str, seed: int, spread: float) -> None:
    maze = maze_mod.parse(TINY) if name == "tiny" else maze_mod.load(name)
    nxt, rew, terminal = maze.tables()
    rng = np.random.default_rng(seed)
    q = np.round(rng.normal(size=(3, maze.n_states, 4)) * spread, 2)  # rounding makes ties too
    dist = goal_distances(maze)
    returns, closest = greedy_outcomes(q, nxt, rew, terminal, maze.index(maze.start), dist)
    for i in range(3):
        want_return, want_closest = _plain_walk(q[i], maze, dist)
        kernel = qlearning.greedy_return(q[i], nxt, rew, terminal, maze.index(maze.start))
        assert (math.isnan(returns[i]) and math.isnan(want_return)) or returns[i] == want_return
        assert (math.isnan(kernel) and math.isnan(returns[i])) or kernel == returns[i]
        assert closest[i] == want_closest


def test_document_by_hand() -> None:
    returns = np.array([[np.nan, -12.0, -10.0], [np.nan, np.nan, np.nan]])
    closest = np.array([[4, 0, 0], [10, 6, 5]])
    doc = greedy_optimum_document(returns, closest, np.array([10, 20, 25]), -10.0, 10)
    assert doc["runs_optimal"] == 1 and doc["first_optimal"] == [25, None]
    assert doc["runs_reaching"] == 1 and doc["first_reaching"] == [20, None]
    assert doc["optimal_share"] == [0.0, 0.0, 0.5]
    assert doc["mean_progress"] == pytest.approx([0.3, 0.7, 0.75])  # (0.6 + 0), (1 + 0.4), (1 + 0.5) over 2
    assert doc["final_progress"] == [1.0, 0.5]


def test_block_boundaries_and_the_last_one_is_the_final_greedy_return() -> None:
    maze = maze_mod.load("cliff-walk")
    settings_ = LearningSettings(runs=4, episodes=25, block=10)
    res = run_condition(maze, Condition("none", "none"), settings_)
    assert res.greedy_episodes.tolist() == [10, 20, 25]
    assert res.greedy_curve.shape == res.closest_curve.shape == (4, 3)
    np.testing.assert_array_equal(res.greedy_curve[:, -1], res.greedy)


def test_oracle_q_is_optimal_from_the_first_boundary() -> None:
    maze = maze_mod.load("cliff-walk")
    settings_ = LearningSettings(runs=4, episodes=20)
    values = condition_values("oracle-q", maze, None, ValueScale(), settings_.gamma)
    oracle = run_condition(maze, Condition("oracle-q", "oracle-q", values=values), settings_)
    d = goal_distances(maze)[maze.index(maze.start)]
    doc = greedy_optimum_document(
        oracle.greedy_curve, oracle.closest_curve, oracle.greedy_episodes, maze.optimal_return(), int(d)
    )
    assert doc["runs_optimal"] == 4 and doc["first_optimal"] == [10] * 4 and doc["mean_progress"] == [1.0, 1.0]
