"""When does a run's greedy policy reach the maze's optimum? Evaluated at the study's block boundaries.

The kernel (:mod:`.qlearning`) is left alone: after each of its calls (every ``LearningSettings.block``
episodes) the runs' Q tables are read here, so the answer has block resolution (with the default block of 10,
"reached after episode 30" means somewhere in episodes 21-30).

Two measures, because the first is 0 of 40 under the defaults on every shipped layout (measured: after 100
episodes of the default study not one run's greedy policy reaches the goal at all; on fig3 not even after 5,000;
on cliff-walk every run's does after about 2,000):

- *optimal*: the greedy policy from the start reaches the goal with the BFS optimum's return; per run the first
  block boundary where it does (the question asked; ``None`` where never);
- *progress*: how far along the greedy walk gets before it enters the goal or a loop, as
  ``1 - d_min / d_start`` with ``d`` the BFS moves to the goal and ``d_min`` the least ``d`` the walk visits: 1
  reaches the goal, 0 never gets closer than the start. It tells a policy that stalls next to the goal from one
  that loops at the start, and is what moves within the study's horizon.

The greedy walk is :func:`~demoshape.core.qlearning.greedy_return`'s: the first best action, at most as many
moves as there are states.
"""

from __future__ import annotations

from collections import deque
from typing import Any

import numba
import numpy as np

from demoshape.core.maze import ACTIONS, CLIFF, WALL, Maze


def goal_distances(maze: Maze) -> np.ndarray:
    """BFS moves from every cell to the goal (-1 where it cannot be reached); cliffs are never entered.

    Moves are reversible between open cells, so the distance from the goal is the distance to it.
    """
    dist = np.full(maze.n_states, -1, dtype=np.int64)
    dist[maze.index(maze.goal)] = 0
    queue = deque([maze.goal])
    while queue:
        r, c = queue.popleft()
        for dr, dc in ACTIONS:
            nb = (r + dr, c + dc)
            inside = 0 <= nb[0] < maze.rows and 0 <= nb[1] < maze.cols
            if inside and maze.kind(nb) not in (WALL, CLIFF) and dist[maze.index(nb)] < 0:
                dist[maze.index(nb)] = dist[maze.index((r, c))] + 1
                queue.append(nb)
    return dist


@numba.njit(cache=True)
def greedy_outcomes(
    q: np.ndarray, nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray, start: int, dist: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Per run of ``q`` ``(runs, states, 4)``: the greedy return and the least goal distance the walk visits.

    The return is NaN where the walk never arrives; the distance is 0 where it does.
    """
    runs = q.shape[0]
    returns = np.empty(runs)
    closest = np.empty(runs, dtype=np.int64)
    for i in range(runs):
        s = start
        total = 0.0
        best = dist[s]
        returns[i] = np.nan
        for _ in range(q.shape[1] + 1):
            a = 0
            for b in range(1, 4):
                if q[i, s, b] > q[i, s, a]:
                    a = b
            total += rew[s, a]
            s = nxt[s, a]
            if 0 <= dist[s] < best:
                best = dist[s]
            if terminal[s]:
                returns[i] = total
                break
        closest[i] = best
    return returns, closest


def _first(hit: np.ndarray, episodes: np.ndarray) -> list[int | None]:
    """Per run (row of ``hit``), the first boundary episode where it holds, or None."""
    return [int(episodes[int(np.argmax(row))]) if row.any() else None for row in hit]


def greedy_optimum_document(
    returns: np.ndarray, closest: np.ndarray, episodes: np.ndarray, optimal_return: float, start_distance: int
) -> dict[str, Any]:
    """A condition's ``greedy_optimum`` (docs/formats.md) from its ``(runs, boundaries)`` greedy evaluations."""
    optimal = np.isfinite(returns) & (returns >= optimal_return)
    reaching = np.isfinite(returns)
    progress = 1.0 - closest / float(start_distance) if start_distance > 0 else np.ones(closest.shape)
    first_optimal = _first(optimal, episodes)
    return {
        "episodes": episodes.astype(int).tolist(),
        "optimal_return": float(optimal_return),
        "runs_optimal": sum(f is not None for f in first_optimal),
        "first_optimal": first_optimal,
        "runs_reaching": int(reaching.any(axis=1).sum()),
        "first_reaching": _first(reaching, episodes),
        "optimal_share": optimal.mean(axis=0).round(4).tolist(),
        "mean_progress": progress.mean(axis=0).round(4).tolist(),
        "final_progress": progress[:, -1].round(4).tolist() if progress.shape[1] else [],
    }
