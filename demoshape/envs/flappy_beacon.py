"""``demoshape/FlappyBeacon-v0``: the source task as a Gymnasium environment, on the server's own physics.

An episode is one whole game: ``reset(seed=s)`` starts :class:`demoshape.core.flappy.Game` with game seed ``s``,
so its tube course is exactly that of a stored game whose ``seed`` is ``s``, and the same flaps give the same
states bit for bit (a stored game is one env episode). The tube-to-tube stretches the study calls episodes (and
stores as demonstrations) are sub-sequences of it; a Minari export names them in each episode's metadata.
``reset()`` without a seed draws the game seed from the env's generator.

Actions (``Discrete(2)``): 0 no flap, 1 flap on this tick. Observation (``Box``, float64, 8 values):
``dx, dy`` (the counting state: distance to the next tube's right edge, height above its window's middle),
``v`` (vertical speed, units/tick) and the five beacon readings of ``(dx, dy)`` (eq. 10, in (0, 10]; the
beacons of ``demoshape.core.analysis.source_agent_space`` for ``beacon_seed``). The bounds follow from the
physics (:func:`observation_bounds`). Reward: +1 on the tick the bird passes a tube (reaches its right edge),
0 otherwise. ``terminated`` when the bird touches the floor, the ceiling or a tube; the registered id truncates
at 54,000 ticks (the server's ``max_game_ticks``). ``info``: ``tick``, ``tube`` (the next tube's number),
``game_seed`` and, on the tick that ends a tube-to-tube stretch, ``stretch_success``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from demoshape.core.agent_space import N_BEACONS, SIGNAL_BIAS, AgentSpace
from demoshape.core.analysis import source_agent_space
from demoshape.core.flappy import Game, Physics

OBSERVATION_FIELDS = ("dx", "dy", "v", *(f"beacon_{j}" for j in range(1, N_BEACONS + 1)))
"""The observation's components by name, in order."""
MAX_GAME_SEED = 2**63 - 1
"""Stored seeds are below 2**63 (the database's BIGINT)."""


def observation_bounds(physics: Physics) -> tuple[np.ndarray, np.ndarray]:
    """Low and high of every observation component for these physics.

    The bird never rises faster than ``flap_velocity``, and it falls at most from the ceiling (plus one flap's
    climb) to the floor: ``|v| <= sqrt(flap_velocity^2 + 2 |gravity| height) + 2 |gravity|``. Its height stays in
    ``(-fall, height + flap_velocity)`` (the crash state may be past the floor or the ceiling by one step). With
    a gravity that is not negative nothing bounds the speed, and the bounds are infinite.
    """
    g = -physics.gravity
    fall = math.sqrt(physics.flap_velocity**2 + 2 * g * physics.height) + 2 * g if g > 0 else math.inf
    top = max(physics.flap_velocity, 0.0)
    dx_max = float(max(physics.first_tube, physics.tube_spacing))
    low = [0.0, -fall - physics.window_middle_max, -fall] + [0.0] * N_BEACONS
    high = [dx_max, physics.height + top - physics.window_middle_min, top] + [1.0 / SIGNAL_BIAS] * N_BEACONS
    return np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)


class FlappyBeaconEnv(gym.Env[np.ndarray, np.int64]):
    """Flappy Bird with beacon readings; see the module's docstring for what an episode, a step and a reward are."""

    metadata = {"render_modes": ["ansi"], "render_fps": 30}  # noqa: RUF012  (Gymnasium's own class attribute)

    def __init__(
        self, physics: dict[str, Any] | None = None, beacon_seed: int = 0, render_mode: str | None = None
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'ansi', got {render_mode!r}")
        self.physics = Physics.from_dict(dict(physics or {}))
        self.agent_space = source_agent_space(self.physics, beacon_seed)
        self.render_mode = render_mode
        low, high = observation_bounds(self.physics)
        self.action_space = spaces.Discrete(2)
        self.observation_space = spaces.Box(low, high, dtype=np.float64)
        self.game: Game | None = None

    def observation(self) -> np.ndarray:
        """The current observation (see :data:`OBSERVATION_FIELDS`)."""
        game = self._game()
        dx, dy = game.counting_state()
        readings = self.agent_space.readings(np.array([[dx, dy]]))[0]
        return np.concatenate([[dx, dy, game.state.v], readings]).astype(np.float64)

    def _game(self) -> Game:
        if self.game is None:
            raise RuntimeError("call reset() before step()")
        return self.game

    def _info(self) -> dict[str, Any]:
        game = self._game()
        return {"tick": game.state.t, "tube": game.tube, "game_seed": game.seed}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        game_seed = seed if seed is not None else int(self.np_random.integers(0, MAX_GAME_SEED))
        self.game = Game(game_seed, self.physics)
        return self.observation(), self._info()

    def step(self, action: np.int64 | int) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        a = int(action)
        if a not in (0, 1):
            raise ValueError(f"actions are 0 (no flap) and 1 (flap); got {action!r}")
        result = self._game().tick(a == 1)
        info = self._info()
        reward = 0.0
        if result.finished is not None:
            info["stretch_success"] = result.finished.success
            reward = 1.0 if result.finished.success else 0.0
        return self.observation(), reward, result.game_over, False, info

    def render(self) -> str | None:
        if self.render_mode != "ansi" or self.game is None:
            return None
        dx, dy = self.game.counting_state()
        return f"t={self.game.state.t} tube={self.game.tube} y={self.game.state.y:.2f} dx={dx:.0f} dy={dy:.2f}\n"


def rollout_of(game: Game, agent_space: AgentSpace) -> Rollout:
    """What the env gives for a finished (or cut) game, computed at once from its states: the env's episode.

    Stepping :class:`FlappyBeaconEnv` from ``reset(seed=game.seed)`` with these actions gives exactly these
    observations, rewards and ends (the round-trip tests check it); this is only faster, for exports.
    """
    n = game.state.t
    state = np.zeros((n + 1, 3))
    for e in game.episodes:  # a passing state ends one stretch and starts the next: the env is in the next
        state[np.asarray(e.t, dtype=np.int64)] = np.column_stack([e.dx, e.dy, e.v])
    readings = agent_space.readings(state[:, :2])
    actions = np.zeros(n, dtype=np.int64)
    flaps = np.asarray([t for t in game.flap_ticks if t < n], dtype=np.int64)
    actions[flaps] = 1
    rewards = np.zeros(n)
    for e in game.episodes:
        if e.success:
            rewards[e.t[-1] - 1] = 1.0
    last = game.episodes[-1]
    return Rollout(
        observations=np.column_stack([state, readings]).astype(np.float64),
        actions=actions,
        rewards=rewards,
        terminated=bool(last.complete and not last.success),
    )


@dataclass(frozen=True)
class Rollout:
    """One env episode as arrays: ``T + 1`` observations, ``T`` actions and rewards, and how it ended."""

    observations: np.ndarray
    actions: np.ndarray
    rewards: np.ndarray
    terminated: bool
    """The bird crashed on the last step (else the episode was cut: ``truncated``)."""

    @property
    def steps(self) -> int:
        """T, the number of actions."""
        return len(self.actions)
