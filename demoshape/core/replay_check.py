"""Whether imported demonstrations are what the physics produces: every game replayed from its seed and inputs.

An import (JSON Lines, ``.npz``, Minari) is a claim: "this seed, these physics and these flaps gave these
states". It is checked before anything is stored. A game's episodes are grouped into runs of consecutive
indices; a run that starts at episode 0 is replayed from the start of the game (:func:`flappy.replay`), a run
that starts later (an export of the successful episodes only) from its first stored state, which must be the
passing of the tube before it (:func:`flappy.replay_from`). Every stored array, and the success and complete
flags, must then equal the replay's bit for bit; the first difference is reported with its game, episode, step
and field, so a hovering bird labelled successful, a seed that does not give the stored tubes or a gravity that
contradicts the stored states are all refused.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from demoshape.core.demos_format import Demonstration
from demoshape.core.flappy import TRAJECTORY_FIELDS, BirdState, Course, Episode, Game, collides, replay_from


@dataclass(frozen=True)
class Divergence:
    """The first place where a stored demonstration is not its replay."""

    game_id: str
    episode_index: int
    step: int | None
    """Index into the episode's per-tick arrays (0 = its first state); None for a per-episode value."""
    field: str
    """A trajectory field, ``success``, ``complete``, ``length``, ``seed``, ``physics`` or ``episode_index``."""
    stored: Any
    replayed: Any

    def message(self) -> str:
        """One sentence naming the game, the episode, the step and the field."""
        where = f"game {self.game_id!r}, episode {self.episode_index}"
        if self.step is not None:
            where += f", step {self.step}"
        return (
            f"{where}, field {self.field!r}: stored {self.stored!r}, but replaying the game from its seed, "
            f"physics and inputs gives {self.replayed!r}"
        )

    def details(self) -> dict[str, Any]:
        """The fields of an error body (game_id, episode_index, step, field)."""
        return {"game_id": self.game_id, "episode_index": self.episode_index, "step": self.step, "field": self.field}


class NotReplayable(ValueError):
    """Raised by an import whose demonstrations do not replay; nothing of the import is stored."""

    def __init__(self, divergence: Divergence) -> None:
        self.divergence = divergence
        super().__init__(divergence.message())


def first_divergence(demos: Sequence[Demonstration]) -> Divergence | None:
    """The first difference between the demonstrations and their games' replays, or None when all replay."""
    games: dict[str, list[Demonstration]] = {}
    for d in demos:
        games.setdefault(d.game_id, []).append(d)
    for game_id, episodes in games.items():
        found = _check_game(game_id, episodes)
        if found is not None:
            return found
    return None


def check_replays(demos: Sequence[Demonstration]) -> None:
    """:func:`first_divergence`, raising :class:`NotReplayable` when there is one."""
    found = first_divergence(demos)
    if found is not None:
        raise NotReplayable(found)


def _check_game(game_id: str, episodes: list[Demonstration]) -> Divergence | None:
    first = episodes[0]
    seen: set[int] = set()
    for d in episodes:
        for name in ("seed", "physics"):
            if getattr(d, name) != getattr(first, name):
                return Divergence(game_id, d.episode_index, None, name, getattr(d, name), getattr(first, name))
        if d.episode_index in seen:
            return Divergence(game_id, d.episode_index, None, "episode_index", "twice", "once")
        seen.add(d.episode_index)
    ordered = sorted(episodes, key=lambda d: d.episode_index)
    runs: list[list[Demonstration]] = [[ordered[0]]]
    for d in ordered[1:]:
        if d.episode_index == runs[-1][-1].episode_index + 1:
            runs[-1].append(d)
        else:
            runs.append([d])
    for run in runs:
        found = _check_run(game_id, run)
        if found is not None:
            return found
    return None


def _check_run(game_id: str, run: list[Demonstration]) -> Divergence | None:
    head = run[0]
    k = head.episode_index
    physics = head.physics
    a = head.arrays
    start = BirdState(t=int(a["t"][0]), x=float(a["x"][0]), y=float(a["y"][0]), v=float(a["v"][0]))
    if k > 0:
        course = Course(head.seed, physics)
        edge = course.right_edge(k - 1)
        for name, value, want in (("t", start.t, edge), ("x", start.x, float(edge))):
            if value != want:
                return Divergence(game_id, k, 0, name, value, want)
        if collides(start, k - 1, course, physics):
            return Divergence(game_id, k, 0, "y", start.y, "a height that passes the tube before")
    flaps: set[int] = set()
    for d in run:
        flaps |= {int(t) for t in d.arrays["t"][d.arrays["flap"] == 1]}
    end = int(run[-1].arrays["t"][-1])
    game = replay_from(head.seed, physics, start, k, sorted(flaps), end)
    return compare_with_replay(game_id, run, game)


def compare_with_replay(game_id: str, stored: Sequence[Demonstration], game: Game) -> Divergence | None:
    """The first difference between a game's stored stretches and a replay of it made by the caller.

    An export replays each game once, for its observations and for this check.
    """
    replayed = {e.index: e for e in game.episodes}
    for d in sorted(stored, key=lambda d: d.episode_index):
        r = replayed.get(d.episode_index)
        if r is None:
            return Divergence(game_id, d.episode_index, None, "episode_index", d.episode_index, "no such episode")
        found = _compare(game_id, d, r)
        if found is not None:
            return found
    return None


def _compare(game_id: str, d: Demonstration, r: Episode) -> Divergence | None:
    i = d.episode_index
    n = min(d.length, r.length)
    first: tuple[int, int, str] | None = None
    for order, name in enumerate(TRAJECTORY_FIELDS):
        differs = np.flatnonzero(d.arrays[name][:n] != np.asarray(getattr(r, name)[:n]))
        if differs.size and (first is None or (int(differs[0]), order) < first[:2]):
            first = (int(differs[0]), order, name)
    if first is not None:
        step, _, name = first
        return Divergence(game_id, i, step, name, _plain(d.arrays[name][step]), _plain(getattr(r, name)[step]))
    if d.length != r.length:
        return Divergence(game_id, i, n, "length", d.length, r.length)
    for name in ("success", "complete"):
        if getattr(d, name) != getattr(r, name):
            return Divergence(game_id, i, None, name, getattr(d, name), getattr(r, name))
    return None


def _plain(value: Any) -> Any:
    """A numpy scalar as the Python number it is (for messages and JSON error bodies)."""
    return value.item() if isinstance(value, np.generic) else value
