"""The C loop of ``demoshape bench`` does the kernel's work: same Q tables, returns, steps and generator states."""

from __future__ import annotations

import numpy as np
import pytest

from demoshape.core import maze, qlearning
from demoshape.tools import c_reference


@pytest.fixture(scope="module", autouse=True)
def _compiler() -> None:
    why = c_reference.available()
    if why is not None:  # scripts/test installs gcc where no cc exists: a missing compiler is a failure, not a skip
        pytest.fail(f"no C compiler for the reference loop: {why}")


@pytest.mark.parametrize(("shaped", "epsilon", "cut"), [(False, 0.0, 20_000), (True, 0.1, 20_000), (False, 0.5, 40)])
def test_the_c_loop_equals_the_python_reference_and_the_kernel(shaped: bool, epsilon: float, cut: int) -> None:
    m = maze.load("cliff-walk")
    nxt, rew, terminal = m.tables()
    start, goal = m.index(m.start), m.index(m.goal)
    phi = np.linspace(0, 3, m.n_states) if shaped else None
    q0 = np.random.default_rng(3).normal(size=(3, m.n_states, 4)).round(1)  # rounding makes ties
    states = qlearning.seed_states(5, 3)
    qc, rc = q0.copy(), states.copy()
    returns, steps = c_reference.learn_c(qc, rc, nxt, rew, terminal, phi, start, 0.1, 0.99, epsilon, 20, cut)
    for run in range(3):
        ref_q = q0[run].tolist()
        ref_returns, ref_steps, ref_state = qlearning.learn_python(
            ref_q,
            int(states[run]),
            nxt.tolist(),
            rew.tolist(),
            goal,
            None if phi is None else phi.tolist(),
            start,
            0.1,
            0.99,
            epsilon,
            20,
            cut,
        )
        assert returns[run].tolist() == ref_returns
        assert steps[run].tolist() == ref_steps
        assert qc[run].tolist() == ref_q
        assert int(rc[run]) == ref_state
    qk, rk = q0.copy(), states.copy()
    k_returns, k_steps = qlearning.learn(qk, rk, nxt, rew, terminal, phi, start, 0.1, 0.99, epsilon, 20, cut)
    np.testing.assert_array_equal(qk, qc)
    np.testing.assert_array_equal(k_returns, returns)
    np.testing.assert_array_equal(k_steps, steps)
    np.testing.assert_array_equal(rk, rc)


def test_the_c_loop_rejects_arrays_it_cannot_write_in_place() -> None:
    m = maze.load("cliff-walk")
    nxt, rew, terminal = m.tables()
    q = np.zeros((2, m.n_states, 4))[:, :, ::-1]  # not C-contiguous
    with pytest.raises(ValueError, match="C-contiguous"):
        c_reference.learn_c(q, qlearning.seed_states(1, 2), nxt, rew, terminal, None, 0, 0.1, 0.99, 0.1, 1, 10)
