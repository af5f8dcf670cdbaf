"""Tabular Q-learning (eq. 1) with optional potential-based shaping (eqs. 2-3), compiled with numba.

The maze is a table (``next_state[s, a]``, ``reward[s, a]``, ``terminal[s]``), so one agent step is a few loads
and one update. Random numbers come from an inline xorshift64* generator per run (a ``uint64`` state in an
array), not from numba's ``np.random``: drawing through the library costs about 4x in this loop.

Action choice is epsilon-greedy with random tie-breaking among the greedy actions. Shaping adds
``F = gamma * phi(s') - phi(s)`` to the learning target, with ``phi(goal) = 0`` so that the shaped episodic task
keeps its optimal policy (Ng et al. 1999). Returns are always the task's own rewards, never the shaped ones.

:func:`learn_python` is the same algorithm, generator included, as a plain Python loop: the bit-exact reference
for the tests and the baseline of the benchmark.
"""

from __future__ import annotations

import numba
import numpy as np
from numba import njit, prange

from demoshape.core.qlearning_lanes import LANES, run_lanes, run_lanes_parallel
from demoshape.core.xorshift import _MUL, _UNIT, _next


def seed_states(seed: int, runs: int) -> np.ndarray:
    """One non-zero generator state per run, by SplitMix64 over ``seed``: run ``i`` is the same in every condition."""
    out = np.empty(runs, dtype=np.uint64)
    mask = (1 << 64) - 1
    z = (seed * 0x9E3779B97F4A7C15 + 0x632BE59BD9B4E019) & mask
    for i in range(runs):
        z = (z + 0x9E3779B97F4A7C15) & mask
        x = z
        x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & mask
        x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & mask
        x ^= x >> 31
        out[i] = x or 1
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def _episodes(
    q: np.ndarray,
    rng: np.ndarray,
    run: int,
    nxt: np.ndarray,
    rew: np.ndarray,
    goal: int,
    potential: np.ndarray,
    shaped: bool,
    start: int,
    alpha: float,
    gamma: float,
    epsilon: float,
    n_episodes: int,
    max_steps: int,
    returns: np.ndarray,
    steps: np.ndarray,
) -> None:  # pragma: no cover - compiled
    state = rng[run]
    for e in range(n_episodes):
        s = start
        total = 0.0
        n = 0
        while n < max_steps:
            state = _next(state)
            draw = state * _MUL
            u = float(draw >> np.uint64(11)) * _UNIT
            a: int | np.int64  # a draw or a table index: numba makes both int64
            if u < epsilon:
                a = np.int64(u / epsilon * 4.0)
            else:
                q0 = q[s, 0]
                q1 = q[s, 1]
                q2 = q[s, 2]
                q3 = q[s, 3]
                best = max(max(q0, q1), max(q2, q3))
                e0 = q0 == best
                e1 = q1 == best
                e2 = q2 == best
                e3 = q3 == best
                ties = np.int64(e0) + np.int64(e1) + np.int64(e2) + np.int64(e3)
                if ties == 1:
                    a = np.int64(e1) + 2 * np.int64(e2) + 3 * np.int64(e3)
                else:
                    # the low 11 bits are not part of u: an independent pick among the tied actions
                    k = np.int64(((draw & np.uint64(0x7FF)) * np.uint64(ties)) >> np.uint64(11))
                    a = 3
                    for b in range(4):
                        if q[s, b] == best:
                            if k == 0:
                                a = b
                                break
                            k -= 1
            s2 = nxt[s, a]
            r = rew[s, a]
            total += r
            n += 1
            if s2 == goal:
                target = r
                if shaped:
                    target -= potential[s]
                q[s, a] += alpha * (target - q[s, a])
                break
            m = max(max(q[s2, 0], q[s2, 1]), max(q[s2, 2], q[s2, 3]))
            target = r + gamma * m
            if shaped:
                target += gamma * potential[s2] - potential[s]
            q[s, a] += alpha * (target - q[s, a])
            s = s2
        returns[e] = total
        steps[e] = n
    rng[run] = state


@njit(cache=True, parallel=True)
def _episodes_parallel(
    q: np.ndarray,
    rng: np.ndarray,
    nxt: np.ndarray,
    rew: np.ndarray,
    goal: int,
    potential: np.ndarray,
    shaped: bool,
    start: int,
    alpha: float,
    gamma: float,
    epsilon: float,
    n_episodes: int,
    max_steps: int,
    returns: np.ndarray,
    steps: np.ndarray,
) -> None:  # pragma: no cover - compiled
    for run in prange(q.shape[0]):
        _episodes(
            q[run],
            rng,
            run,
            nxt,
            rew,
            goal,
            potential,
            shaped,
            start,
            alpha,
            gamma,
            epsilon,
            n_episodes,
            max_steps,
            returns[run],
            steps[run],
        )


DEFAULT_LANES = 4
"""Runs interleaved on one core by :func:`learn` (1 or one of ``LANES``): the fastest in ``demoshape bench`` here."""


def learn(
    q: np.ndarray,
    rng: np.ndarray,
    nxt: np.ndarray,
    rew: np.ndarray,
    terminal: np.ndarray,
    potential: np.ndarray | None,
    start: int,
    alpha: float,
    gamma: float,
    epsilon: float,
    n_episodes: int,
    max_steps: int,
    parallel: bool = True,
    lanes: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Continue ``q.shape[0]`` independent runs for ``n_episodes`` episodes each, in place.

    ``q`` is ``(runs, states, 4)`` and ``rng`` ``(runs,)`` generator states; both carry over between calls, so
    a long experiment can be cut into blocks (for progress) with the same result as one call. Returns the
    per-episode returns ``(runs, n_episodes)`` and agent steps. An episode that hits ``max_steps`` is cut there.

    ``lanes`` runs advance interleaved on each core (:mod:`demoshape.core.qlearning_lanes`; default
    ``DEFAULT_LANES``); 1 is the plain serial loop per run (faster than one lane of the interleaved loop: 71 vs 64 M
    agent-steps/s measured on fig3). The results are the same bit for bit either way.
    """
    runs = q.shape[0]
    returns = np.zeros((runs, n_episodes))
    steps = np.zeros((runs, n_episodes), dtype=np.int64)
    shaped = potential is not None
    phi = potential if potential is not None else np.zeros(q.shape[1])
    goals = np.flatnonzero(terminal)
    if len(goals) != 1:
        raise ValueError(f"the kernel expects exactly one goal state, got {len(goals)}")
    goal = int(goals[0])
    lanes = DEFAULT_LANES if lanes is None else lanes
    if lanes != 1 and lanes not in LANES:
        raise ValueError(f"lanes must be 1 or one of {LANES}, got {lanes}")
    if lanes > 1 and n_episodes >= 1 and max_steps >= 1 and q.flags.c_contiguous:
        nxt_c, rew_c, phi_c = np.ascontiguousarray(nxt), np.ascontiguousarray(rew), np.ascontiguousarray(phi)
        if parallel:
            chunks = min(runs, numba.get_num_threads())
            run_lanes_parallel(
                chunks, lanes, q, rng, nxt_c, rew_c, goal, phi_c, shaped, start, alpha, gamma, epsilon, n_episodes,
                max_steps, returns, steps,
            )  # fmt: skip
        else:
            run_lanes(
                lanes, 0, runs, q, rng, nxt_c, rew_c, goal, phi_c, shaped, start, alpha, gamma, epsilon, n_episodes,
                max_steps, returns, steps,
            )  # fmt: skip
        return returns, steps
    if parallel:
        _episodes_parallel(
            q, rng, nxt, rew, goal, phi, shaped, start, alpha, gamma, epsilon, n_episodes, max_steps, returns, steps
        )
    else:
        for run in range(runs):
            _episodes(
                q[run],
                rng,
                run,
                nxt,
                rew,
                goal,
                phi,
                shaped,
                start,
                alpha,
                gamma,
                epsilon,
                n_episodes,
                max_steps,
                returns[run],
                steps[run],
            )
    return returns, steps


@njit(cache=True)
def greedy_return(
    q: np.ndarray, nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray, start: int
) -> float:  # pragma: no cover - compiled
    """Return of following argmax Q (first best action) from the start; NaN if it never reaches the goal.

    A deterministic policy that has not reached the goal after visiting as many states as there are has
    entered a loop (a cliff sends it back to the start, which it has seen), so the walk stops there.
    """
    s = start
    total = 0.0
    for _ in range(q.shape[0] + 1):
        a = 0
        for b in range(1, 4):
            if q[s, b] > q[s, a]:
                a = b
        total += rew[s, a]
        s = nxt[s, a]
        if terminal[s]:
            return float(total)
    return np.nan


def set_threads(n: int | None) -> None:
    """Use ``n`` threads for the parallel kernel (all cores when None)."""
    numba.set_num_threads(n or numba.config.NUMBA_NUM_THREADS)  # type: ignore[attr-defined]  # numba.config sets it through globals()


_M64 = (1 << 64) - 1


def learn_python(
    q: list[list[float]],
    seed_state: int,
    nxt: list[list[int]],
    rew: list[list[float]],
    goal: int,
    potential: list[float] | None,
    start: int,
    alpha: float,
    gamma: float,
    epsilon: float,
    n_episodes: int,
    max_steps: int,
) -> tuple[list[float], list[int], int]:
    """The same algorithm as a plain Python loop, with the same generator: the reference for the kernel.

    Given the kernel's generator state it makes the same draws and the same floating-point operations, so it
    returns the same returns and leaves the same Q, bit for bit. Returns (returns, steps, generator state).
    """
    state = seed_state
    returns: list[float] = []
    steps: list[int] = []
    for _ in range(n_episodes):
        s, total, n = start, 0.0, 0
        while n < max_steps:
            state ^= state >> 12
            state ^= (state << 25) & _M64
            state ^= state >> 27
            draw = (state * 0x2545F4914F6CDD1D) & _M64
            u = (draw >> 11) * _UNIT
            row = q[s]
            if u < epsilon:
                a = int(u / epsilon * 4.0)
            else:
                best = max(row)
                tied = [b for b in range(4) if row[b] == best]
                a = tied[((draw & 0x7FF) * len(tied)) >> 11]
            s2, r = nxt[s][a], rew[s][a]
            total += r
            n += 1
            if s2 == goal:
                target = r - (potential[s] if potential is not None else 0.0)
                row[a] += alpha * (target - row[a])
                break
            target = r + gamma * max(q[s2])
            if potential is not None:
                target += gamma * potential[s2] - potential[s]
            row[a] += alpha * (target - row[a])
            s = s2
        returns.append(total)
        steps.append(n)
    return returns, steps, state
