"""Flappy Bird, the source task: deterministic physics, episodes and bit-exact replay.

Description
    The bird flies right at one unit per tick through tubes whose windows sit at seeded random heights
    (eq. 12 of the paper): ``x += 1; y += v; v += g``, and a flap sets ``v`` to a fixed impulse instead.
Coordinates
    ``y`` is height: 0 is the floor, ``height`` (200) the ceiling. Gravity is therefore negative as applied
    (``v`` becomes ``v + gravity`` each tick) and a flap sets ``v = flap_velocity`` (positive, upwards).
    The paper's impulse of 40 would lift the bird thousands of units on a 200-high screen; 2.5 lifts it about
    23 units and peaks after about 18 ticks, which a person can play at 30 ticks per second.
Action
    One bit per tick: flap or not. The inputs (the ticks on which a flap was applied) are the truth that is
    stored; every state is derived from them by :func:`replay`.
Tubes
    Tube ``k`` has its right edge at ``first_tube + k * tube_spacing`` and is ``tube_width`` wide; its window
    is ``window`` high with its middle drawn from ``[window_middle_min, window_middle_max]`` by a generator
    seeded with the game's seed.
Episodes
    Play is cut from tube to tube. Episode ``k`` runs while tube ``k`` is the next tube: from the state in
    which the bird passed tube ``k - 1`` (or the start) to the state in which it reaches tube ``k``'s right edge
    (success) or the game ends (failure). The passing state ends one episode and starts the next, so a full
    episode has ``tube_spacing + 1`` states and the counting state ``dx`` runs ``tube_spacing .. 0``.
Counting state
    ``dx`` = horizontal distance from the bird to the right edge of the next tube, ``dy`` = the bird's height
    above the middle line of that tube's window.
Game end
    Touching the floor or the ceiling, or a tube, ends the game (``terminated``). A game may also be cut short
    from outside (a disconnect, a tick cap): then the episode in flight is incomplete, never successful.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

TRAJECTORY_FIELDS = ("t", "x", "y", "v", "flap", "dx", "dy")


@dataclass(frozen=True)
class Physics:
    """Every constant of the game. Stored with each game so that replay never depends on today's defaults."""

    gravity: float = -0.1356
    """Added to v every tick without a flap (units/tick^2; negative: y is height)."""
    flap_velocity: float = 2.5
    """v after a tick with a flap (units/tick)."""
    height: float = 200.0
    """Ceiling height; the floor is at 0."""
    start_y: float = 100.0
    """Height of the bird when a game starts, with v = 0 and x = 0."""
    bird_radius: float = 2.0
    """Half the bird's size: the floor, the ceiling and the tubes are touched at this distance."""
    tube_spacing: int = 80
    """Distance between the right edges of consecutive tubes; also the ticks of a full episode."""
    tube_width: int = 20
    """Width of a tube."""
    first_tube: int = 80
    """Right edge of the first tube, measured from the start."""
    window: float = 60.0
    """Height of the opening in a tube."""
    window_middle_min: float = 50.0
    """Lowest middle of a window."""
    window_middle_max: float = 150.0
    """Highest middle of a window."""
    tick_rate: float = 30.0
    """Ticks per second when a person plays; the physics itself counts ticks, not seconds."""

    def to_dict(self) -> dict[str, float]:
        """Every constant by name, stored with a game."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Physics:
        """The inverse of :meth:`to_dict`; an unknown name is an error, a missing one takes today's default."""
        known = set(cls.__dataclass_fields__)
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"unknown physics parameters: {sorted(unknown)}")
        return cls(**data)


@dataclass(frozen=True)
class BirdState:
    """The bird after ``t`` ticks."""

    t: int
    x: float
    y: float
    v: float


class Course:
    """The tube windows of one game, drawn lazily and in order from the game's seed."""

    def __init__(self, seed: int, physics: Physics) -> None:
        self._rng = np.random.default_rng(seed)
        self._physics = physics
        self._middles: list[float] = []

    def window_middle(self, k: int) -> float:
        """Middle height of tube ``k``'s window (0-based), drawing the windows up to it if needed."""
        while len(self._middles) <= k:
            p = self._physics
            self._middles.append(float(self._rng.uniform(p.window_middle_min, p.window_middle_max)))
        return self._middles[k]

    def right_edge(self, k: int) -> int:
        """The x of tube ``k``'s right edge, where episode ``k`` ends."""
        return self._physics.first_tube + k * self._physics.tube_spacing


def step(state: BirdState, flap: bool, physics: Physics) -> BirdState:
    """Eq. 12: the pure transition. A flap replaces gravity's change of v on this tick."""
    v = physics.flap_velocity if flap else state.v + physics.gravity
    return BirdState(t=state.t + 1, x=state.x + 1.0, y=state.y + state.v, v=v)


def start_state(physics: Physics) -> BirdState:
    """The bird at tick 0: at ``start_y``, not moving."""
    return BirdState(t=0, x=0.0, y=physics.start_y, v=0.0)


def collides(state: BirdState, tube: int, course: Course, physics: Physics) -> bool:
    """Whether the bird touches the floor, the ceiling or tube ``tube`` (the only one it can overlap)."""
    r = physics.bird_radius
    if state.y - r <= 0.0 or state.y + r >= physics.height:
        return True
    right = course.right_edge(tube)
    if right - physics.tube_width - r <= state.x <= right:
        return abs(state.y - course.window_middle(tube)) > physics.window / 2 - r
    return False


@dataclass
class Episode:
    """One tube-to-tube stretch of play, with the per-tick arrays of :data:`TRAJECTORY_FIELDS`.

    ``flap[i]`` is 1 when a flap was applied on the tick that leaves state ``i``.
    ``complete`` is False when the game was cut short from outside during this episode.
    """

    index: int
    success: bool
    complete: bool
    window_middle: float
    t: list[int] = field(default_factory=list)
    x: list[float] = field(default_factory=list)
    y: list[float] = field(default_factory=list)
    v: list[float] = field(default_factory=list)
    flap: list[int] = field(default_factory=list)
    dx: list[float] = field(default_factory=list)
    dy: list[float] = field(default_factory=list)

    @property
    def length(self) -> int:
        """Ticks recorded in the episode."""
        return len(self.t)

    @property
    def start_tick(self) -> int:
        """Game tick of the episode's first state."""
        return self.t[0]

    def arrays(self) -> dict[str, list[float] | list[int]]:
        """The per-tick arrays by field name, in :data:`TRAJECTORY_FIELDS` order."""
        return {name: getattr(self, name) for name in TRAJECTORY_FIELDS}

    def counting_states(self) -> np.ndarray:
        """The (dx, dy) states visited, as an ``(n, 2)`` float array."""
        return np.column_stack([np.asarray(self.dx, dtype=float), np.asarray(self.dy, dtype=float)])


@dataclass(frozen=True)
class TickResult:
    """What one tick produced: the new state, and the episode it finished, if any."""

    state: BirdState
    finished: Episode | None
    game_over: bool


class Game:
    """One game in progress: feed it one flap bit per tick; it cuts the play into episodes.

    This is the authoritative simulation used by the server, the demonstrator and :func:`replay` alike, so
    that a game played live and the same inputs replayed take exactly the same floating-point steps.

    :meth:`advance` is :func:`step` and :func:`collides` inlined, with the current tube's constants kept at hand:
    the server runs it for every live game 30 times a second. It does the same floating-point operations in the
    same order (``tests/core/test_flappy.py`` checks it against the two functions).
    """

    def __init__(self, seed: int, physics: Physics | None = None) -> None:
        self.seed = seed
        self.physics = p = physics or Physics()
        self.course = Course(seed, p)
        self.t, self.x, self.y, self.v = 0, 0.0, p.start_y, 0.0
        """The bird now (:attr:`state` as plain numbers)."""
        self.tube = 0
        self.over = False
        self.flap_ticks: list[int] = []
        self.episodes: list[Episode] = []
        self._gravity = p.gravity
        self._flap_velocity = p.flap_velocity
        self._radius = p.bird_radius
        self._height = p.height
        self._half_window = p.window / 2 - p.bird_radius
        self._tube_of_cache = -1
        self._right = 0
        self._left = 0.0
        self._middle = 0.0
        self._current = self._new_episode()
        self._record_now()

    @property
    def state(self) -> BirdState:
        """The bird after :attr:`t` ticks."""
        return BirdState(t=self.t, x=self.x, y=self.y, v=self.v)

    @state.setter
    def state(self, s: BirdState) -> None:
        self.t, self.x, self.y, self.v = s.t, s.x, s.y, s.v

    @property
    def tube_middle(self) -> float:
        """The middle of the current tube's window."""
        if self.tube != self._tube_of_cache:
            self._cache_tube()
        return self._middle

    @property
    def current(self) -> Episode:
        """The episode in flight (the last one, finished, once the game is over)."""
        return self._current

    def counting_state(self, state: BirdState | None = None) -> tuple[float, float]:
        """(dx, dy) of ``state`` (default: now) relative to the current tube's right edge and window middle."""
        s = state or self.state
        return (self.course.right_edge(self.tube) - s.x, s.y - self.course.window_middle(self.tube))

    def tick(self, flap: bool) -> TickResult:
        """Advance one tick, applying a flap if asked."""
        finished = self.advance(flap)
        return TickResult(state=self.state, finished=finished, game_over=self.over)

    def advance(self, flap: bool) -> Episode | None:
        """Advance one tick, applying a flap if asked; the episode this tick finished, if any.

        :meth:`tick` without building its result.
        """
        if self.over:
            raise RuntimeError("the game is over")
        if self.tube != self._tube_of_cache:
            self._cache_tube()
        e = self._current
        t, x, y, v = self.t, self.x, self.y, self.v
        if flap:
            self.flap_ticks.append(t)
            e.flap[-1] = 1
            nv = self._flap_velocity
        else:
            nv = v + self._gravity
        self.t = t = t + 1
        self.x = x = x + 1.0
        self.y = y = y + v
        self.v = nv
        r = self._radius
        right = self._right
        if (
            y - r <= 0.0
            or y + r >= self._height
            or (self._left <= x <= right and abs(y - self._middle) > self._half_window)
        ):
            self._record_now()
            self.over = True
            return self._finish(success=False)
        if x >= right:
            self._record_now()
            finished = self._finish(success=True)
            self.tube += 1
            self._cache_tube()
            self._current = self._new_episode()
            self._record_now()
            return finished
        e.t.append(t)
        e.x.append(x)
        e.y.append(y)
        e.v.append(nv)
        e.flap.append(0)
        e.dx.append(right - x)
        e.dy.append(y - self._middle)
        return None

    def abandon(self) -> Episode | None:
        """End the game from outside; the episode in flight is kept as incomplete and unsuccessful."""
        if self.over:
            return None
        self.over = True
        self._current.complete = False
        return self._finish(success=False)

    def _cache_tube(self) -> None:
        """The current tube's constants, computed as :func:`collides` and :meth:`counting_state` compute them."""
        k = self.tube
        course = self.course
        self._right = right = course.right_edge(k)
        self._left = right - self.physics.tube_width - self._radius
        self._middle = course.window_middle(k)
        self._tube_of_cache = k

    def _new_episode(self) -> Episode:
        return Episode(
            index=self.tube, success=False, complete=True, window_middle=self.course.window_middle(self.tube)
        )

    def _record(self, s: BirdState) -> None:
        e = self._current
        dx, dy = self.counting_state(s)
        e.t.append(s.t)
        e.x.append(s.x)
        e.y.append(s.y)
        e.v.append(s.v)
        e.flap.append(0)
        e.dx.append(dx)
        e.dy.append(dy)

    def _record_now(self) -> None:
        self._record(self.state)

    def _finish(self, success: bool) -> Episode:
        e = self._current
        e.success = success
        self.episodes.append(e)
        return e


def replay(seed: int, physics: Physics, flap_ticks: list[int], n_ticks: int | None = None) -> Game:
    """Rebuild a game from its inputs: the same seed, parameters and flap ticks give the same states, bit for bit.

    ``n_ticks`` cuts the game after that many ticks (as a disconnect did); without it the game runs until it
    ends by itself, which it must do within ``max(flap_ticks) + height`` ticks or so since the bird falls.
    """
    flaps = set(flap_ticks)
    if len(flaps) != len(flap_ticks) or any(t < 0 for t in flap_ticks):
        raise ValueError("flap ticks must be distinct and non-negative")
    game = Game(seed, physics)
    limit = n_ticks if n_ticks is not None else (max(flap_ticks, default=0) + 100_000)
    while not game.over and game.state.t < limit:
        game.tick(game.state.t in flaps)
    if not game.over:
        game.abandon()
    if any(t >= game.state.t for t in flap_ticks):
        raise ValueError("flap ticks after the end of the game")
    return game


def replay_from(seed: int, physics: Physics, start: BirdState, tube: int, flap_ticks: list[int], n_ticks: int) -> Game:
    """Replay a stretch of a game that starts as tube ``tube - 1`` is passed, in state ``start``, up to ``n_ticks``.

    A demonstration may be stored without the play before it (an export of the successful episodes only); the
    stretch is then replayed from its first stored state with the same course (the game's seed) and the same
    steps as :func:`replay`, so every later state is checked bit for bit. With ``tube == 0`` the game starts as
    every game does (``start`` is not used). Unlike :func:`replay`, flaps after the game ended are ignored: the
    caller compares the replay with what it was told and names the first difference.
    """
    game = Game(seed, physics)
    if tube > 0:
        game.state = start
        game.tube = tube
        game._current = game._new_episode()
        game._record(start)
    flaps = set(flap_ticks)
    while not game.over and game.state.t < n_ticks:
        game.tick(game.state.t in flaps)
    if not game.over:
        game.abandon()
    return game
