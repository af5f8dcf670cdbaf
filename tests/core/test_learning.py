"""Q-learning: the kernel against the reference, learning reaches the optimum, transfer changes only the speed."""

from __future__ import annotations

import numpy as np
import pytest

from demoshape.core import maze, qlearning
from demoshape.core.experiment import Condition, LearningSettings, run_condition
from demoshape.core.maze import parse
from demoshape.core.transfer import KINDS, ORACLES, ValueScale, condition_values, initial_q, start_for

SMALL = """\
S....C...
.CC..C.W.
.C...C.W.
.C.......
...CCC.WG
"""


@pytest.mark.parametrize("shaped", [False, True])
@pytest.mark.parametrize("epsilon", [0.0, 0.1, 0.5])
def test_kernel_equals_the_python_reference_bit_for_bit(shaped: bool, epsilon: float) -> None:
    m = maze.load("cliff-walk")
    nxt, rew, terminal = m.tables()
    start, goal = m.index(m.start), m.index(m.goal)
    phi = np.linspace(0, 3, m.n_states) if shaped else None
    q0 = np.random.default_rng(1).normal(size=(m.n_states, 4)).round(1)  # rounding makes ties
    q = q0[None].copy()
    rng = qlearning.seed_states(9, 1)
    seed = int(rng[0])
    returns, steps = qlearning.learn(
        q, rng, nxt, rew, terminal, phi, start, 0.1, 0.99, epsilon, 30, 20_000, parallel=False
    )
    ref_q = q0.tolist()
    ref_returns, ref_steps, ref_state = qlearning.learn_python(
        ref_q,
        seed,
        nxt.tolist(),
        rew.tolist(),
        goal,
        None if phi is None else phi.tolist(),
        start,
        0.1,
        0.99,
        epsilon,
        30,
        20_000,
    )
    assert returns[0].tolist() == ref_returns
    assert steps[0].tolist() == ref_steps
    assert q[0].tolist() == ref_q
    assert int(rng[0]) == ref_state


def test_parallel_runs_equal_serial_runs_and_blocks_equal_one_call() -> None:
    m = maze.load("cliff-walk")
    nxt, rew, terminal = m.tables()
    args = (nxt, rew, terminal, None, m.index(m.start), 0.1, 0.99, 0.1)
    q1, r1 = np.zeros((6, m.n_states, 4)), qlearning.seed_states(3, 6)
    a, _ = qlearning.learn(q1, r1, *args, 20, 50_000, parallel=True)
    q2, r2 = np.zeros((6, m.n_states, 4)), qlearning.seed_states(3, 6)
    b1, _ = qlearning.learn(q2, r2, *args, 7, 50_000, parallel=False)
    b2, _ = qlearning.learn(q2, r2, *args, 13, 50_000, parallel=False)
    np.testing.assert_array_equal(a, np.hstack([b1, b2]))
    np.testing.assert_array_equal(q1, q2)


def _values(m: maze.Maze) -> np.ndarray:
    """Some transferred values with a shape: higher towards beacon 5."""
    readings = m.agent_space.readings(m.cell_centres())
    return readings[:, 4] / readings[:, 4].max()


@pytest.mark.parametrize("kind", KINDS)
def test_every_condition_learns_the_bfs_optimum_and_never_beats_it(kind: str) -> None:
    m = parse(SMALL)
    settings = LearningSettings(runs=8, episodes=800, epsilon=0.1, seed=2)
    if kind in ORACLES:  # the solved maze: V* (rescaled for oracle-shape)
        values = condition_values(kind, m, None, ValueScale(), settings.gamma)
    else:
        values = None if kind in ("none", "reward-only") else 5 * _values(m)
    result = run_condition(m, Condition(kind, kind, values=values), settings)
    assert np.all(np.nan_to_num(result.greedy, nan=-np.inf) <= m.optimal_return())
    assert np.all(result.greedy == m.optimal_return())
    assert np.all(result.returns <= m.optimal_return())


def test_init_and_shaping_end_at_the_same_greedy_policy() -> None:
    m = parse(SMALL)
    values = 5 * _values(m)
    settings = LearningSettings(runs=4, episodes=3000, epsilon=0.2, seed=4)
    a = run_condition(m, Condition("init", "init", values=values), settings)
    b = run_condition(m, Condition("shaping", "shaping", values=values), settings)
    np.testing.assert_array_equal(a.greedy, np.full(4, m.optimal_return()))
    np.testing.assert_array_equal(b.greedy, np.full(4, m.optimal_return()))
    # the greedy walk of each run-averaged Q is a shortest path, every step one move closer to the goal
    nxt = m.tables()[0]
    to_goal = _distance_to_goal(m)
    for result in (a, b):
        s = m.index(m.start)
        while s != m.index(m.goal):
            s2 = nxt[s, int(result.mean_q[s].argmax())]
            assert to_goal[s2] == to_goal[s] - 1
            s = s2


def _distance_to_goal(m: maze.Maze) -> np.ndarray:
    """Moves to ``target`` (the goal) by relaxation: a slow, obvious reference (moves are reversible here)."""
    nxt, rew, _ = m.tables()
    dist = np.full(m.n_states, np.inf)
    dist[m.index(m.goal)] = 0
    for _ in range(m.n_states):
        for s in range(m.n_states):
            for act in range(4):
                if rew[s, act] == -1 and nxt[s, act] != s:
                    dist[s] = min(dist[s], dist[nxt[s, act]] + 1)
    return dist


def test_eq13_initial_q() -> None:
    m = parse(SMALL)
    nxt, rew, terminal = m.tables()
    v = np.arange(m.n_states, dtype=float)
    q = initial_q(nxt, rew, terminal, v, 0.9)
    s = m.index((0, 0))
    assert q[s, 3] == -1 + 0.9 * v[m.index((0, 1))]
    into_goal = m.index((4, 7))
    assert q[into_goal, 3] == -1.0  # nothing follows the goal
    cliff_edge = m.index((0, 4))
    assert q[cliff_edge, 3] == -100 + 0.9 * v[m.index(m.start)]


def test_condition_starts() -> None:
    m = parse(SMALL)
    v = _values(m)
    nxt, rew, terminal = m.tables()
    assert not start_for("none", m, None, 0.9).q.any()
    np.testing.assert_array_equal(start_for("reward-only", m, None, 0.9).q, rew)
    flat = start_for("flat", m, v, 0.9).q
    free_moves = (rew == -1) & ~terminal[nxt]
    assert np.ptp(flat[free_moves]) == 0
    shaping = start_for("shaping", m, v, 0.9)
    assert shaping.potential is not None and shaping.potential[m.index(m.goal)] == 0
    with pytest.raises(ValueError, match="needs transferred values"):
        start_for("init", m, None, 0.9)
    with pytest.raises(ValueError, match="unknown condition"):
        start_for("magic", m, v, 0.9)


def test_greedy_return_is_nan_for_a_policy_that_loops() -> None:
    m = parse(SMALL)
    nxt, rew, terminal = m.tables()
    q = np.zeros((m.n_states, 4))
    q[:, 0] = 1.0  # always up: never arrives
    assert np.isnan(qlearning.greedy_return(q, nxt, rew, terminal, m.index(m.start)))


def test_blocks_of_runs_merge_into_exactly_one_call() -> None:
    from demoshape.core.experiment import blocks, merge, run_block

    m = maze.load("cliff-walk")
    cond = Condition("init", "init", values=_values(m))
    settings = LearningSettings(runs=7, episodes=25, seed=5)
    whole = run_condition(m, cond, settings)
    parts = [run_block(b, parallel=False) for b in reversed(blocks(m, cond, settings, 3))]
    split = merge(cond, settings, parts)
    np.testing.assert_array_equal(whole.returns, split.returns)
    np.testing.assert_array_equal(whole.greedy, split.greedy)
    np.testing.assert_allclose(whole.mean_q, split.mean_q, rtol=1e-12)
    with pytest.raises(ValueError, match="cover runs"):
        merge(cond, settings, parts[:-1])
