"""The conditions that separate the sources of the gain: value iteration, the oracles, and shaping's twin init-v."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape.core import maze, qlearning
from demoshape.core.experiment import Condition, LearningSettings, run_condition
from demoshape.core.maze import parse
from demoshape.core.transfer import (
    CONDITION_KINDS,
    ORACLES,
    ValueScale,
    condition_values,
    maze_values,
    rescaled,
    start_for,
)
from demoshape.core.value_iteration import optimal_q, optimal_values, reaches_goal
from demoshape.core.value_model import LinearValueModel


def _brute_force_values(m: maze.Maze, gamma: float) -> np.ndarray:
    """max over every deterministic stationary policy of its value, state by state (4**(states - 1) policies).

    A policy's value is followed exactly: its walk from a state either enters the goal or repeats a state, and
    from the repeat on it loops for ever (a geometric series of the loop's rewards).
    """
    nxt, rew, terminal = m.tables()
    n = m.n_states
    goal = int(np.flatnonzero(terminal)[0])
    others = [s for s in range(n) if s != goal]
    best = np.full(n, -np.inf)
    best[goal] = 0.0
    for actions in itertools.product(range(4), repeat=len(others)):
        policy = dict(zip(others, actions, strict=True))
        for s0 in others:
            seen: dict[int, int] = {}
            path: list[float] = []
            s = s0
            while s != goal and s not in seen:
                seen[s] = len(path)
                path.append(float(rew[s, policy[s]]))
                s = int(nxt[s, policy[s]])
            discounted = [r * gamma**k for k, r in enumerate(path)]
            if s == goal:
                value = sum(discounted)
            else:  # the walk loops from step seen[s] on
                head, loop = discounted[: seen[s]], discounted[seen[s] :]
                value = sum(head) + sum(loop) / (1 - gamma ** len(loop))
            best[s0] = max(best[s0], value)
    return best


SMALL_CASES = [
    "SG",
    "S.\n.G",
    "S.C\n..G",
    "SC.\n..G",
    "S.W\nC.G",
    "CS.\n.CG",
]


@pytest.mark.parametrize("layout", SMALL_CASES)
@pytest.mark.parametrize("gamma", [0.3, 0.9, 0.99])
def test_value_iteration_equals_the_best_of_every_policy(layout: str, gamma: float) -> None:
    m = parse(layout)
    got = optimal_values(*m.tables(), gamma)
    np.testing.assert_allclose(got, _brute_force_values(m, gamma), rtol=1e-12, atol=1e-12)


def test_a_hand_computed_value() -> None:
    """S . G in a row: V*(S) = -1 - gamma, V*(.) = -1; up and down bump (-1 and stay)."""
    m = parse("S.G")
    v = optimal_values(*m.tables(), 0.5)
    assert v.tolist() == [-1.5, -1.0, 0.0]
    q = optimal_q(*m.tables(), 0.5)
    assert q[0].tolist() == [-1 - 0.5 * 1.5, -1 - 0.5 * 1.5, -1 - 0.5 * 1.5, -1.5]


@pytest.mark.parametrize("name", maze.SHIPPED)
def test_value_iteration_meets_the_bfs_optimum(name: str) -> None:
    m = maze.load(name)
    nxt, rew, terminal = m.tables()
    start, d = m.index(m.start), m.shortest_path()
    undiscounted = optimal_values(nxt, rew, terminal, 1.0)
    assert undiscounted[start] == m.optimal_return() and np.isfinite(undiscounted).all()
    discounted = optimal_values(nxt, rew, terminal, 0.99)
    assert discounted[start] == pytest.approx(-(1 - 0.99**d) / (1 - 0.99), rel=1e-12)
    # a fixed point: one more backup changes nothing, bit for bit
    q = optimal_q(nxt, rew, terminal, 0.99)
    backup = q.max(axis=1)
    backup[terminal] = 0.0
    np.testing.assert_array_equal(backup, discounted)


@pytest.mark.parametrize("name", maze.SHIPPED)
@pytest.mark.parametrize("gamma", [0.99, 1.0])
def test_oracle_q_is_greedy_optimal_before_any_learning(name: str, gamma: float) -> None:
    m = maze.load(name)
    nxt, rew, terminal = m.tables()
    start = start_for("oracle-q", m, condition_values("oracle-q", m, None, ValueScale(), gamma), gamma)
    np.testing.assert_array_equal(start.q[~terminal], optimal_q(nxt, rew, terminal, gamma)[~terminal])
    assert qlearning.greedy_return(start.q, nxt, rew, terminal, m.index(m.start)) == m.optimal_return()


def test_a_walled_in_block_cannot_reach_the_goal_and_stays_finite() -> None:
    m = maze.load("rooms")  # it has a 2 x 2 block of walls inside walls
    nxt, rew, terminal = m.tables()
    stuck = ~reaches_goal(nxt, terminal)
    assert stuck.sum() == 4 and not m.open_cells()[stuck].any()
    v = optimal_values(nxt, rew, terminal, 1.0)
    assert np.all(v[stuck] == v[~stuck].min())


def test_oracle_shape_is_v_star_rescaled_as_v_is() -> None:
    m = maze.load("cliff-walk")
    scale = ValueScale(scale=3.0, offset=-2.0)
    got = condition_values("oracle-shape", m, None, scale, 0.9)
    assert got is not None
    open_ = m.open_cells()
    assert got[open_].min() == -2.0 and got[open_].max() == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_array_equal(got, rescaled(optimal_values(*m.tables(), 0.9), open_, scale))
    # the same rescaling as L's V: a model whose prediction is V* gives the same values
    v_star = optimal_values(*m.tables(), 0.9)
    lo, hi = v_star[open_].min(), v_star[open_].max()
    assert np.array_equal(rescaled(v_star, open_, scale), -2.0 + 3.0 * ((v_star - lo) / (hi - lo)))
    model = LinearValueModel(np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]), 1.0)  # constant: rescales to the offset
    assert np.all(maze_values(m, model, scale) == -2.0)


def test_the_registry_flags() -> None:
    kinds = {k.name: k for k in CONDITION_KINDS}
    assert ORACLES == ("oracle-shape", "oracle-q")
    assert kinds["init-v"].needs_model and kinds["init-v"].needs_demonstrations and not kinds["init-v"].oracle
    for name in ORACLES:
        assert not kinds[name].needs_model and not kinds[name].needs_demonstrations


LAYOUTS = [*maze.SHIPPED, "S....C...\n.CC..C.W.\n.C...C.W.\n.C.......\n...CCC.WG"]


@pytest.mark.parametrize("layout", LAYOUTS)
def test_init_v_and_shaping_give_the_same_runs(layout: str) -> None:
    """Wiewiora (2003): Q0 = phi without shaping learns as Q0 = 0 with F = gamma phi(s') - phi(s).

    In real numbers Q_init-v - phi = Q_shaping after every step, so the greedy choices and the ties are the
    same and, with the same generator states, so is every step. In floating point the two Q differ in the last
    bits (phi is added before the update in one, inside the target in the other); the returns are still equal
    unless two actions' values come within rounding of each other, which these runs never do (docs/formats.md).
    """
    m = maze.load(layout) if layout in maze.SHIPPED else parse(layout)
    readings = m.agent_space.readings(m.cell_centres())
    values = 3.0 * readings[:, 4] / readings[:, 4].max() + np.sin(np.arange(m.n_states))  # a V with a shape
    learning = LearningSettings(runs=6, episodes=40, seed=11)
    shaping = run_condition(m, Condition("s", "shaping", values=values), learning)
    twin = run_condition(m, Condition("v", "init-v", values=values), learning)
    np.testing.assert_array_equal(twin.returns, shaping.returns)
    np.testing.assert_array_equal(twin.steps, shaping.steps)
    phi = np.where(m.tables()[2], 0.0, values)
    np.testing.assert_allclose(twin.mean_q - phi[:, None], shaping.mean_q, rtol=0, atol=1e-9)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.floats(-5, 5), min_size=3, max_size=3), st.floats(0.0, 1.0))
def test_init_v_starts_at_phi_for_every_action(phi: list[float], gamma: float) -> None:
    m = parse("S.G")
    start = start_for("init-v", m, np.array(phi), gamma)
    assert start.potential is None
    assert start.q.tolist() == [[phi[0]] * 4, [phi[1]] * 4, [0.0] * 4]  # the goal's phi is 0, as in shaping
