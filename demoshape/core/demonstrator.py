"""A scripted player, so that demonstrations exist without a person.

It sees what a person's screen shows (the bird's height and speed, the next tube's window) and answers one bit
per tick, exactly like a key press; it never touches the physics. Its policy: aim for the middle of the next
window plus an offset drawn anew each episode, flap when below the aim and falling, miss a wanted flap with
probability ``miss`` and flap for no reason (while falling) with probability ``spurious``. ``skill`` in [0, 1]
shrinks the offset spread: skill 1 aims at the middle, skill 0 anywhere within the window.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from demoshape.core.flappy import Game, Physics


@dataclass(frozen=True)
class View:
    """What the player sees on a tick: enough to play, nothing of the future."""

    y: float
    v: float
    window_middle: float
    tube: int


@dataclass(frozen=True)
class Skill:
    """The scripted player's imprecision: where it aims, and how often its key press goes wrong."""

    skill: float = 0.8
    """1 aims at the window's middle; lower values aim anywhere in a band of the window."""
    miss: float = 0.2
    """Probability of not flapping on a tick when a flap is wanted."""
    spurious: float = 0.005
    """Probability of flapping on a tick when none is wanted."""


class Demonstrator:
    """Plays through :meth:`decide`, one view at a time, with its own seeded generator."""

    def __init__(self, seed: int, skill: Skill | None = None, physics: Physics | None = None) -> None:
        self.skill = skill or Skill()
        self.physics = physics or Physics()
        self._rng = np.random.default_rng(seed)
        self._tube = -1
        self._offset = 0.0

    def decide(self, view: View) -> bool:
        """Flap on this tick or not, from the view alone (as a person sees the screen)."""
        if view.tube != self._tube:
            self._tube = view.tube
            spread = (1.0 - self.skill.skill) * self.physics.window / 3
            self._offset = float(self._rng.uniform(-spread, spread)) - 6.0 * self.skill.skill
        below = view.window_middle + self._offset - view.y
        want = below > 0.0 and view.v <= min(1.5, below / 15.0)
        draw = self._rng.random()
        if want:
            return bool(draw >= self.skill.miss)
        return bool(view.v <= 0.0 and draw < self.skill.spurious)


def view_of(game: Game) -> View:
    """What the screen of ``game`` shows now."""
    return View(y=game.state.y, v=game.state.v, window_middle=game.course.window_middle(game.tube), tube=game.tube)


def play(
    seed: int, player_seed: int, skill: Skill | None = None, physics: Physics | None = None, max_ticks: int = 100_000
) -> Game:
    """One whole game by the demonstrator; cut at ``max_ticks`` (its last episode then incomplete)."""
    game = Game(seed, physics)
    player = Demonstrator(player_seed, skill, game.physics)
    while not game.over and game.state.t < max_ticks:
        game.tick(player.decide(view_of(game)))
    if not game.over:
        game.abandon()
    return game
