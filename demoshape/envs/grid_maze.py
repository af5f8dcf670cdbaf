"""``demoshape/GridMaze-v0``: the target task as a Gymnasium environment, stepped through the kernel's own table.

Actions (``Discrete(4)``): 0 up, 1 down, 2 left, 3 right. Rewards and moves are ``Maze.tables()``, the arrays the
Q-learning kernel uses: -1 per move, a wall or the edge leaves the agent in place, a cliff gives -100 and puts it
back on the start (the episode goes on), entering the goal ends the episode (``terminated``). The observation is
the cell index ``row * cols + col`` (``Discrete(rows * cols)``); with ``readings=True`` it is a dict of that
``cell`` and the five agent-space ``readings`` of the cell (eq. 10, ``Box(0, 10, (5,), float64)``). The
registered id cuts an episode after 5,000,000 steps (``truncated``), the study's ``max_steps``. Reset needs no
randomness: every episode starts on ``S``.
"""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from demoshape.core.agent_space import N_BEACONS, SIGNAL_BIAS
from demoshape.core.maze import SHIPPED, Maze, load, parse

Observation = int | dict[str, Any]


def maze_of(layout: str, beacon_seed: int = 0) -> Maze:
    """A shipped layout by name, a layout's text (it has a newline) or a layout file's path."""
    if layout in SHIPPED:
        return load(layout)
    if "\n" in layout:
        return parse(layout, name="layout", beacon_seed=beacon_seed)
    return load(layout)


class GridMazeEnv(gym.Env[Observation, np.int64]):
    """A grid maze read from ASCII; see the module's docstring for spaces, rewards and ends."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}  # noqa: RUF012  (Gymnasium's own class attribute)

    def __init__(
        self, layout: str = "fig3", beacon_seed: int = 0, readings: bool = False, render_mode: str | None = None
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'ansi', got {render_mode!r}")
        self.maze = maze_of(layout, beacon_seed)
        self.next_state, self.reward_table, self.terminal = self.maze.tables()
        self.start = self.maze.index(self.maze.start)
        self.with_readings = readings
        self.render_mode = render_mode
        self._readings = self.maze.agent_space.readings(self.maze.cell_centres())
        cells = spaces.Discrete(self.maze.n_states)
        self.action_space = spaces.Discrete(4)
        self.observation_space: spaces.Space[Any] = (
            spaces.Dict({"cell": cells, "readings": spaces.Box(0.0, 1.0 / SIGNAL_BIAS, (N_BEACONS,), dtype=np.float64)})
            if readings
            else cells
        )
        self.state = self.start

    def _observe(self) -> Observation:
        if not self.with_readings:
            return int(self.state)
        return {"cell": int(self.state), "readings": self._readings[self.state].copy()}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        super().reset(seed=seed)
        self.state = self.start
        return self._observe(), {"cell": self.maze.cell(self.state)}

    def step(self, action: np.int64 | int) -> tuple[Observation, SupportsFloat, bool, bool, dict[str, Any]]:
        a = int(action)
        if not 0 <= a < 4:
            raise ValueError(f"actions are 0 up, 1 down, 2 left, 3 right; got {action!r}")
        reward = float(self.reward_table[self.state, a])
        self.state = int(self.next_state[self.state, a])
        return self._observe(), reward, bool(self.terminal[self.state]), False, {"cell": self.maze.cell(self.state)}

    def render(self) -> str | None:
        if self.render_mode != "ansi":
            return None
        r, c = self.maze.cell(self.state)
        rows = [list(row) for row in self.maze.grid]
        rows[r][c] = "A"
        return "\n".join("".join(row) for row in rows) + "\n"
