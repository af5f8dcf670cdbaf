"""Gymnasium environments of the study's two tasks, registered when this package is imported.

``demoshape/GridMaze-v0`` is the target task (:mod:`demoshape.core.maze`'s table), ``demoshape/FlappyBeacon-v0``
the source task (:class:`demoshape.core.flappy.Game`, the server's physics). Gymnasium 1.0 dropped entry-point
plugins, so a fresh interpreter names the module in the id: ``gymnasium.make("demoshape.envs:demoshape/GridMaze-v0")``
imports this package and makes the env; after ``import demoshape.envs`` the plain id works. A Minari dataset
stores the entry point itself, so ``recover_environment`` needs neither. See docs/gymnasium-minari.md.
"""

from demoshape.envs.registration import FLAPPY_BEACON_ID, GRID_MAZE_ID, register_envs

register_envs()

__all__ = ["FLAPPY_BEACON_ID", "GRID_MAZE_ID", "register_envs"]
