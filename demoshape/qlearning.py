"""Tabular Q-learning (eq. 1) with optional potential-based shaping (eqs. 2-3), compiled with numba.

The maze is a table (``next_state[s, a]``, ``reward[s, a]``, ``terminal[s]``), so one agent step is a few loads
and one update. Random numbers come from an inline xorshift64* generator per run (a ``uint64`` state in an
array), not from numba's ``np.random``: drawing through the library costs about 4x in this loop.

Action choice is epsilon-greedy with random tie-breaking among the greedy actions. Shaping adds
``F = gamma * phi(s') - phi(s)`` to the learning target, with ``phi(goal) = 0`` so that the shaped episodic task
keeps its optimal policy (Ng et al. 1999). Returns are always the task's own rewards, never the shaped ones.

:func:`learn_python` is the same algorithm as a plain Python loop: the reference for tests and the benchmark.
"""

from __future__ import annotations

import random

import numba
import numpy as np
from numba import njit, prange

_MUL = np.uint64(0x2545F4914F6CDD1D)
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_UNIT = 1.0 / 9007199254740992.0  # 2**-53


@njit(inline="always")
def _next(state: np.uint64) -> np.uint64:
    state ^= state >> np.uint64(12)
    state ^= state << np.uint64(25)
    state ^= state >> np.uint64(27)
    return state


@njit(inline="always")
def _uniform(state: np.uint64) -> float:
    return float((state * _MUL) >> np.uint64(11)) * _UNIT


@njit(inline="always")
def _below(state: np.uint64, n: int) -> int:
    """An integer in ``[0, n)`` from the high bits (n is at most 4 here)."""
    return np.int64((((state * _MUL) >> np.uint64(32)) * np.uint64(n)) >> np.uint64(32))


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


@njit(cache=True, nogil=True)
def _episodes(q, rng, run, nxt, rew, terminal, potential, shaped, start, alpha, gamma, epsilon,
              n_episodes, max_steps, returns, steps):  # pragma: no cover - compiled
    state = rng[run]
    for e in range(n_episodes):
        s = start
        total = 0.0
        n = 0
        while n < max_steps:
            state = _next(state)
            if _uniform(state) < epsilon:
                state = _next(state)
                a = _below(state, 4)
            else:
                best = q[s, 0]
                for b in range(1, 4):
                    if q[s, b] > best:
                        best = q[s, b]
                ties = 0
                for b in range(4):
                    if q[s, b] == best:
                        ties += 1
                a = 0
                if ties == 1:
                    while q[s, a] != best:
                        a += 1
                else:
                    state = _next(state)
                    k = _below(state, ties)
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
            if terminal[s2]:
                target = r
                if shaped:
                    target -= potential[s]
            else:
                m = q[s2, 0]
                for b in range(1, 4):
                    if q[s2, b] > m:
                        m = q[s2, b]
                target = r + gamma * m
                if shaped:
                    target += gamma * potential[s2] - potential[s]
            q[s, a] += alpha * (target - q[s, a])
            s = s2
            if terminal[s2]:
                break
        returns[e] = total
        steps[e] = n
    rng[run] = state


@njit(cache=True, parallel=True)
def _episodes_parallel(q, rng, nxt, rew, terminal, potential, shaped, start, alpha, gamma, epsilon,
                       n_episodes, max_steps, returns, steps):  # pragma: no cover - compiled
    for run in prange(q.shape[0]):
        _episodes(q[run], rng, run, nxt, rew, terminal, potential, shaped, start, alpha, gamma, epsilon,
                  n_episodes, max_steps, returns[run], steps[run])


def learn(q: np.ndarray, rng: np.ndarray, nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray,
          potential: np.ndarray | None, start: int, alpha: float, gamma: float, epsilon: float,
          n_episodes: int, max_steps: int, parallel: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Continue ``q.shape[0]`` independent runs for ``n_episodes`` episodes each, in place.

    ``q`` is ``(runs, states, 4)`` and ``rng`` ``(runs,)`` generator states; both carry over between calls, so
    a long experiment can be cut into blocks (for progress) with the same result as one call. Returns the
    per-episode returns ``(runs, n_episodes)`` and agent steps. An episode that hits ``max_steps`` is cut there.
    """
    runs = q.shape[0]
    returns = np.zeros((runs, n_episodes))
    steps = np.zeros((runs, n_episodes), dtype=np.int64)
    shaped = potential is not None
    phi = potential if potential is not None else np.zeros(q.shape[1])
    if parallel:
        _episodes_parallel(q, rng, nxt, rew, terminal, phi, shaped, start, alpha, gamma, epsilon, n_episodes,
                           max_steps, returns, steps)
    else:
        for run in range(runs):
            _episodes(q[run], rng, run, nxt, rew, terminal, phi, shaped, start, alpha, gamma, epsilon,
                      n_episodes, max_steps, returns[run], steps[run])
    return returns, steps


@njit(cache=True)
def greedy_return(q, nxt, rew, terminal, start):  # pragma: no cover - compiled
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
            return total
    return np.nan


def set_threads(n: int | None) -> None:
    """Use ``n`` threads for the parallel kernel (all cores when None)."""
    numba.set_num_threads(n or numba.config.NUMBA_NUM_THREADS)


def learn_python(q: list[list[float]], seed: int, nxt: list[list[int]], rew: list[list[float]],
                 terminal: list[bool], potential: list[float] | None, start: int, alpha: float, gamma: float,
                 epsilon: float, n_episodes: int, max_steps: int) -> tuple[list[float], list[int]]:
    """The same algorithm, straightforwardly in Python (``random`` for the draws): the reference."""
    rnd = random.Random(seed)
    returns: list[float] = []
    steps: list[int] = []
    for _ in range(n_episodes):
        s, total, n = start, 0.0, 0
        while n < max_steps:
            row = q[s]
            if rnd.random() < epsilon:
                a = rnd.randrange(4)
            else:
                best = max(row)
                a = rnd.choice([b for b in range(4) if row[b] == best])
            s2, r = nxt[s][a], rew[s][a]
            total += r
            n += 1
            if terminal[s2]:
                target = r - (potential[s] if potential else 0.0)
            else:
                target = r + gamma * max(q[s2])
                if potential:
                    target += gamma * potential[s2] - potential[s]
            row[a] += alpha * (target - row[a])
            s = s2
            if terminal[s2]:
                break
        returns.append(total)
        steps.append(n)
    return returns, steps
