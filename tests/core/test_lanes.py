"""The interleaved kernel (lanes) against the pure-Python reference, run by run, bit for bit."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from demoshape.core import lanes_source, maze, qlearning, qlearning_lanes


def test_the_committed_lanes_module_is_what_the_template_renders() -> None:
    path = Path(qlearning_lanes.__file__)
    assert path.read_text() == lanes_source.render(), "run: python -m demoshape.core.lanes_source > " + str(path)


def _reference(
    q0: np.ndarray,
    states: np.ndarray,
    m: maze.Maze,
    phi: np.ndarray | None,
    epsilon: float,
    blocks: list[int],
    cut: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every run through learn_python on its own, block after block (its Q and generator carried over)."""
    nxt, rew, _ = m.tables()
    goal, start = m.index(m.goal), m.index(m.start)
    qs, rets, steps, ends = [], [], [], []
    for run in range(len(states)):
        q = q0[run].tolist()
        state = int(states[run])
        r_all: list[float] = []
        s_all: list[int] = []
        for n in blocks:
            r, s, state = qlearning.learn_python(
                q,
                state,
                nxt.tolist(),
                rew.tolist(),
                goal,
                None if phi is None else phi.tolist(),
                start,
                0.1,
                0.99,
                epsilon,
                n,
                cut,
            )
            r_all += r
            s_all += s
        qs.append(q)
        rets.append(r_all)
        steps.append(s_all)
        ends.append(state)
    return np.array(qs), np.array(rets), np.array(steps), np.array(ends, dtype=np.uint64)


@pytest.mark.parametrize("lanes", (1, *qlearning_lanes.LANES))
@pytest.mark.parametrize(("shaped", "epsilon", "cut"), [(False, 0.0, 20_000), (True, 0.1, 20_000), (False, 0.5, 40)])
@pytest.mark.parametrize("parallel", [False, True])
def test_every_run_on_lanes_equals_the_python_reference(
    lanes: int, shaped: bool, epsilon: float, cut: int, parallel: bool
) -> None:
    m = maze.load("cliff-walk")
    nxt, rew, terminal = m.tables()
    runs = 5  # not a multiple of the lanes: lanes take the next run, and some idle at the end
    phi = np.linspace(0, 3, m.n_states) if shaped else None
    q0 = np.random.default_rng(2).normal(size=(runs, m.n_states, 4)).round(1)  # rounding makes ties
    q0[::2] = 0.0  # and runs 0, 2, 4 start with all four actions tied everywhere
    q = q0.copy()
    rng = qlearning.seed_states(4, runs)
    ref = _reference(q0, rng.copy(), m, phi, epsilon, [7, 5], cut)
    args = (nxt, rew, terminal, phi, m.index(m.start), 0.1, 0.99, epsilon)
    r1, s1 = qlearning.learn(q, rng, *args, 7, cut, parallel=parallel, lanes=lanes)
    r2, s2 = qlearning.learn(q, rng, *args, 5, cut, parallel=parallel, lanes=lanes)
    np.testing.assert_array_equal(q, ref[0])
    np.testing.assert_array_equal(np.hstack([r1, r2]), ref[1])
    np.testing.assert_array_equal(np.hstack([s1, s2]), ref[2])
    np.testing.assert_array_equal(rng, ref[3])
    if cut == 40:
        assert (ref[2] == cut).any(), "the cut case must cut some episodes"


def test_lanes_cover_the_edge_cases_of_the_serial_kernel() -> None:
    m = maze.load("cliff-walk")
    nxt, rew, terminal = m.tables()
    args = (nxt, rew, terminal, None, m.index(m.start), 0.1, 0.99, 0.1)
    q, rng = np.zeros((3, m.n_states, 4)), qlearning.seed_states(1, 3)
    before = rng.copy()
    r, s = qlearning.learn(q, rng, *args, 0, 100, lanes=4)
    assert r.shape == (3, 0) and s.shape == (3, 0)
    np.testing.assert_array_equal(rng, before)
    r, s = qlearning.learn(q, rng, *args, 2, 0, lanes=4)  # no step allowed: empty episodes, as in the serial loop
    assert (s == 0).all() and (r == 0).all()
    np.testing.assert_array_equal(rng, before)
    with pytest.raises(ValueError, match="lanes"):
        qlearning.learn(q, rng, *args, 1, 10, lanes=3)
