"""The two environment ids and their registration with Gymnasium (idempotent)."""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

from demoshape.core.configs import LearningSettings

GRID_MAZE_ID = "demoshape/GridMaze-v0"
FLAPPY_BEACON_ID = "demoshape/FlappyBeacon-v0"
GRID_MAZE_MAX_STEPS = LearningSettings().max_steps
"""The study's episode cap (5,000,000 agent steps; ``max_steps``): the same task, cut where the study cuts it."""
FLAPPY_BEACON_MAX_STEPS = 54_000
"""The server's ``max_game_ticks`` default (30 minutes at 30 ticks/s): no stored game of a default server is longer."""


def register_envs() -> None:
    """Register both ids (once per process; a second call changes nothing)."""
    if GRID_MAZE_ID not in registry:
        register(
            id=GRID_MAZE_ID,
            entry_point="demoshape.envs.grid_maze:GridMazeEnv",
            max_episode_steps=GRID_MAZE_MAX_STEPS,
        )
    if FLAPPY_BEACON_ID not in registry:
        register(
            id=FLAPPY_BEACON_ID,
            entry_point="demoshape.envs.flappy_beacon:FlappyBeaconEnv",
            max_episode_steps=FLAPPY_BEACON_MAX_STEPS,
        )
