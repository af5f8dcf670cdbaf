"""The solved target task: V* and Q* by value iteration on the maze's own transition table.

The oracle conditions (``oracle-shape``, ``oracle-q``) start from these: what a learner could start with if it
knew the whole task, the reference that says how much of the reachable gain a transfer captures. The task is
episodic: entering the goal ends it (V*(goal) = 0), discounted by the study's gamma.

The iteration starts at V = 0, above V* (every reward is negative), so each sweep can only lower V, in floating
point too (rounding is monotone): the sequence stops at a fixed point after finitely many sweeps, which is where
it is stopped, without a tolerance (about 3,200 sweeps at gamma 0.99 on the 60 x 60 layouts, well under a
second).
"""

from __future__ import annotations

from collections import deque

import numpy as np

MAX_SWEEPS = 10_000_000
"""A guard only: at gamma 0.99 the iteration settles in a few thousand sweeps."""


def reaches_goal(nxt: np.ndarray, terminal: np.ndarray) -> np.ndarray:
    """Which states have some sequence of actions that enters the goal (a search backwards from it)."""
    n = nxt.shape[0]
    parents: list[list[int]] = [[] for _ in range(n)]
    for s in range(n):
        for s2 in set(nxt[s].tolist()):
            parents[s2].append(s)
    seen = terminal.copy()
    queue = deque(np.flatnonzero(terminal).tolist())
    while queue:
        for p in parents[queue.popleft()]:
            if not seen[p]:
                seen[p] = True
                queue.append(p)
    return seen


def optimal_q_from(
    values: np.ndarray, nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray, gamma: float
) -> np.ndarray:
    """One Bellman backup: Q(s, a) = r(s, a) + gamma V(s'), with nothing after the goal (eq. 13's form)."""
    return rew + gamma * np.where(terminal[nxt], 0.0, values[nxt])


def optimal_values(nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray, gamma: float) -> np.ndarray:
    """V* of the episodic task: value iteration from V = 0 to its floating-point fixed point.

    With gamma = 1 a state that cannot reach the goal (a block of walls, say) has V* = -inf; it is held at -inf
    while the others settle and then given the lowest V* of the others, a finite stand-in that no path to the
    goal reads and that leaves the open cells' range (and so the rescaled V) as it is.
    """
    stuck = ~reaches_goal(nxt, terminal) if gamma >= 1.0 else np.zeros(nxt.shape[0], dtype=bool)
    # one row per action (4 contiguous rows are faster than max over axis 1); V(goal) stays 0, so v[nxt] already
    # has "nothing after the goal" and the sweep is the backup of optimal_q_from, operation for operation
    to, r = np.ascontiguousarray(nxt.T), np.ascontiguousarray(rew.T)
    v = np.where(stuck, -np.inf, 0.0)
    for _ in range(MAX_SWEEPS):
        q = np.take(v, to)
        q *= gamma
        q += r
        new = np.maximum(np.maximum(q[0], q[1]), np.maximum(q[2], q[3]))
        new[terminal] = 0.0
        new[stuck] = -np.inf
        if np.array_equal(new, v):
            if stuck.any():
                v[stuck] = v[~stuck].min()
            return v
        v = new
    raise RuntimeError(f"value iteration did not settle in {MAX_SWEEPS} sweeps")  # pragma: no cover - a guard


def optimal_q(nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray, gamma: float) -> np.ndarray:
    """Q* = r + gamma V*(s'): the fixed point's backup (the goal's own row, never read, is 0)."""
    q = optimal_q_from(optimal_values(nxt, rew, terminal, gamma), nxt, rew, terminal, gamma)
    q[terminal] = 0.0
    return q
