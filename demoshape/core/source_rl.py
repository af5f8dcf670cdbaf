"""Q-learning in the source task, for the paper's comparison (Fig. 7, "transfer from state value of RL").

Instead of counting a person's visits, an agent learns Flappy Bird itself and L is fitted to its state values.
The MDP mirrors the maze's reward convention: -1 per tick, -100 for touching anything (the episode ends), and
the episode ends with success when the bird reaches the next tube's right edge. The state is the counting state
(dx, rounded dy) plus the bird's speed in buckets of ``V_STEP`` (the counting state alone is not Markov). The
value of a counting state is the visit-weighted mean over speeds of ``max_a Q``. The physics is eq. 12 with the
same :class:`~demoshape.core.flappy.Physics`, compiled here for speed; it is not the bit-exact replay path.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from demoshape.core.flappy import Physics
from demoshape.core.qlearning import seed_states
from demoshape.core.visits import Domain
from demoshape.core.xorshift import _below, _next, _uniform

V_STEP = 0.5
DEATH_REWARD = -100.0


def counting_domain(physics: Physics) -> Domain:
    """The counting states of :mod:`demoshape.core.visits` for this physics: dx in [0, spacing], |dy| <= height/2."""
    half = math.floor(physics.height / 2)
    return Domain(0, physics.tube_spacing, -half, half)


@njit(cache=True)
def _learn(
    q: np.ndarray,
    visits: np.ndarray,
    rng: np.ndarray,
    n_ticks: int,
    g: float,
    flap_v: float,
    height: float,
    radius: float,
    spacing: int,
    first: int,
    width: int,
    window: float,
    mid_lo: float,
    mid_hi: float,
    start_y: float,
    v_min: float,
    alpha: float,
    gamma: float,
    epsilon: float,
    half: int,
) -> None:  # pragma: no cover - compiled
    n_v = q.shape[2]
    state = rng[0]
    y = start_y
    v = 0.0
    dx = first
    state = _next(state)
    mid = mid_lo + _uniform(state) * (mid_hi - mid_lo)
    top = q.shape[0] - 1
    for _ in range(n_ticks):
        i = min(dx, top)
        j = min(max(int(np.rint(y - mid)), -half), half) + half
        k = min(max(int(np.rint((v - v_min) / V_STEP)), 0), n_v - 1)
        visits[i, j, k] += 1
        state = _next(state)
        a: int | np.int64  # a draw or a comparison: numba makes both int64
        if _uniform(state) < epsilon or q[i, j, k, 0] == q[i, j, k, 1]:
            state = _next(state)
            a = _below(state, 2)
        else:
            a = 0 if q[i, j, k, 0] > q[i, j, k, 1] else 1
        y = y + v
        v = flap_v if a == 1 else v + g
        dx -= 1
        dead = y - radius <= 0.0 or y + radius >= height
        if not dead and dx <= width + radius and abs(y - mid) > window / 2 - radius:
            dead = True
        if dead:
            q[i, j, k, a] += alpha * (DEATH_REWARD - q[i, j, k, a])
            y = start_y
            v = 0.0
            dx = first
            state = _next(state)
            mid = mid_lo + _uniform(state) * (mid_hi - mid_lo)
        elif dx == 0:
            q[i, j, k, a] += alpha * (-1.0 - q[i, j, k, a])
            dx = spacing
            state = _next(state)
            mid = mid_lo + _uniform(state) * (mid_hi - mid_lo)
        else:
            j2 = min(max(int(np.rint(y - mid)), -half), half) + half
            k2 = min(max(int(np.rint((v - v_min) / V_STEP)), 0), n_v - 1)
            i2 = min(dx, top)
            best = max(q[i2, j2, k2, 0], q[i2, j2, k2, 1])
            q[i, j, k, a] += alpha * (-1.0 + gamma * best - q[i, j, k, a])
    rng[0] = state


def state_values(
    physics: Physics,
    ticks: int = 3_000_000,
    seed: int = 0,
    alpha: float = 0.1,
    gamma: float = 0.99,
    epsilon: float = 0.05,
) -> tuple[np.ndarray, np.ndarray]:
    """Learn the source task for ``ticks`` ticks; return V over the counting domain and the visit mask.

    Both are indexed ``[dx, dy - y_min]`` like :func:`demoshape.core.visits.count_visits`.
    """
    domain = counting_domain(physics)
    half = -domain.y_min
    v_min = -math.ceil(math.sqrt(2 * abs(physics.gravity) * physics.height)) - 1.0
    n_v = round((physics.flap_velocity - v_min) / V_STEP) + 1
    nx, ny = domain.shape
    q = np.zeros((nx, ny, n_v, 2))
    visits = np.zeros((nx, ny, n_v), dtype=np.int64)
    _learn(
        q,
        visits,
        seed_states(seed, 1),
        ticks,
        physics.gravity,
        physics.flap_velocity,
        physics.height,
        physics.bird_radius,
        physics.tube_spacing,
        physics.first_tube,
        physics.tube_width,
        physics.window,
        physics.window_middle_min,
        physics.window_middle_max,
        physics.start_y,
        v_min,
        alpha,
        gamma,
        epsilon,
        half,
    )
    best = q.max(axis=3)
    weight = visits.sum(axis=2)
    values = np.where(weight > 0, (best * visits).sum(axis=2) / np.maximum(weight, 1), 0.0)
    return values, weight > 0
