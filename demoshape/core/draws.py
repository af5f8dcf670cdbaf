"""Beacon draws: is a result a property of the method, or of where the five beacons happened to stand?

The four random beacons of each task are a random factor of the experiment, not a fixed part of it. With
``beacon_draws`` K, a study is run K times over independent placements (issue 11, item 4):

- draw 0 is the study as configured: the source beacons from ``beacon_seed`` (or ``agent.source_beacons``) and
  the maze's own beacon cells ``1``-``5``;
- draw j >= 1 uses the seed :func:`draw_seed` = ``beacon_seed + j``: the source task's four beacons are placed
  by it exactly as ``beacon_seed`` places them (unless the researcher gave them: then only the maze's move), and
  the maze's four non-goal beacons go to open cells drawn with the same seed
  (:func:`~demoshape.core.maze.with_random_beacons`); beacon 5 stays next to the goal in both tasks.

The demonstrations, the learning seeds and the maze's dynamics are the same in every draw, so the spread across
draws is the beacons' alone. Conditions that read no beacons (``none``, ``reward-only``, the oracles) give the
same numbers in every draw; they are computed once and reported with a spread of 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from demoshape.core.maze import Maze, with_random_beacons


def draw_seed(beacon_seed: int, draw: int) -> int:
    """The seed of draw ``draw``: ``beacon_seed + draw`` (draw 0 is the configured study itself)."""
    return beacon_seed + draw


def draw_maze(maze: Maze, beacon_seed: int, draw: int) -> Maze:
    """The target maze of a draw: as it is for draw 0, else with its four non-goal beacons drawn at random."""
    return maze if draw == 0 else with_random_beacons(maze, draw_seed(beacon_seed, draw))


@dataclass(frozen=True)
class Draw:
    """One draw's placement and, per condition, every run's episode-1 and summed return."""

    draw: int
    beacon_seed: int
    source_beacons: list[list[float]]
    """The source task's five beacons of this draw (those of its first analysis; all analyses share them)."""
    target_beacons: list[list[float]]
    first: dict[str, np.ndarray]
    """Per condition name: ``(runs,)`` episode-1 returns."""
    summed: dict[str, np.ndarray]
    """Per condition name: ``(runs,)`` returns summed over the episodes."""


def _spread(per_run: list[np.ndarray]) -> dict[str, Any]:
    """Across draws (of the per-draw means) and within them (the runs' sd, per draw and its mean)."""
    means = np.array([float(r.mean()) for r in per_run])
    run_sd = [float(r.std(ddof=1)) if r.size > 1 else 0.0 for r in per_run]
    return {
        "per_draw": means.tolist(),
        "mean": float(means.mean()),
        "sd": float(means.std(ddof=1)) if means.size > 1 else 0.0,
        "min": float(means.min()),
        "max": float(means.max()),
        "run_sd_per_draw": run_sd,
        "run_sd": float(np.mean(run_sd)),
    }


def draws_document(draws: list[Draw]) -> dict[str, Any]:
    """``results.json``'s ``draws`` section (docs/formats.md): each draw's placement and each condition's spread.

    ``sd`` is the sample sd (ddof 1) of the K per-draw means; ``run_sd`` the mean over draws of the runs' sample
    sd within a draw. The sd of a mean of N runs is about ``run_sd / sqrt(N)``: a ``sd`` well above that is the
    beacons' doing.
    """
    names = list(draws[0].summed) if draws else []
    return {
        "count": len(draws),
        "seed_rule": "draw j >= 1: beacon_seed + j (source beacons and maze cells); draw 0: the configured study",
        "placements": [
            {
                "draw": d.draw,
                "beacon_seed": d.beacon_seed,
                "source_beacons": d.source_beacons,
                "target_beacons": d.target_beacons,
            }
            for d in draws
        ],
        "conditions": [
            {
                "name": name,
                "runs": int(draws[0].summed[name].size),
                "episode_1": _spread([d.first[name] for d in draws]),
                "summed": _spread([d.summed[name] for d in draws]),
            }
            for name in names
        ],
    }
