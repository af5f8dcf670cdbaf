"""The source task: eq. 12 step by step, episodes, and bit-exact replay."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape.core.demonstrator import Skill, play
from demoshape.core.flappy import BirdState, Course, Game, Physics, collides, replay, start_state, step

PHYSICS = Physics()


def test_eq12_holds_on_every_tick_of_the_demonstrators_episodes() -> None:
    game = play(seed=3, player_seed=4, max_ticks=3000)
    assert len(game.episodes) > 3
    for e in game.episodes:
        for i in range(e.length - 1):
            if e.t[i + 1] == e.t[i]:  # the passing state, shared with the next episode
                continue
            assert e.t[i + 1] == e.t[i] + 1
            assert e.x[i + 1] == e.x[i] + 1.0
            assert e.y[i + 1] == e.y[i] + e.v[i]
            expected_v = PHYSICS.flap_velocity if e.flap[i] else e.v[i] + PHYSICS.gravity
            assert e.v[i + 1] == expected_v


def test_a_successful_episode_runs_from_one_tube_to_the_next() -> None:
    game = play(seed=5, player_seed=6, skill=Skill(skill=1.0, miss=0.0, spurious=0.0), max_ticks=2000)
    wins = [e for e in game.episodes if e.success]
    assert len(wins) >= 5
    for e in wins:
        assert e.length == PHYSICS.tube_spacing + 1
        assert e.dx[0] == PHYSICS.tube_spacing and e.dx[-1] == 0
        assert abs(e.dy[-1]) <= PHYSICS.window / 2 - PHYSICS.bird_radius
    # consecutive episodes share the passing state
    for a, b in zip(game.episodes, game.episodes[1:], strict=False):
        assert (a.t[-1], a.y[-1]) == (b.t[0], b.y[0])


def test_without_flaps_the_bird_falls_to_the_floor_and_the_game_ends_unsuccessfully() -> None:
    game = Game(seed=1)
    while not game.over:
        game.tick(False)
    assert game.state.y - PHYSICS.bird_radius <= 0
    assert [e.success for e in game.episodes] == [False]
    assert game.episodes[0].complete


def test_flapping_every_tick_hits_the_ceiling_or_a_tube() -> None:
    game = Game(seed=2)
    while not game.over:
        game.tick(True)
    e = game.episodes[-1]
    assert not e.success
    assert game.state.y + PHYSICS.bird_radius >= PHYSICS.height or abs(e.dy[-1]) > PHYSICS.window / 2 - 2


def test_abandoning_keeps_the_episode_in_flight_as_incomplete_and_unsuccessful() -> None:
    game = Game(seed=1)
    for _ in range(10):
        game.tick(False)
    e = game.abandon()
    assert e is not None and not e.success and not e.complete
    assert game.over and game.abandon() is None
    with pytest.raises(RuntimeError):
        game.tick(False)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32), player=st.integers(0, 1000), ticks=st.integers(1, 1500))
def test_replay_rebuilds_the_trajectory_bit_for_bit(seed: int, player: int, ticks: int) -> None:
    live = play(seed, player, max_ticks=ticks)
    again = replay(seed, live.physics, live.flap_ticks, n_ticks=live.state.t)
    assert len(again.episodes) == len(live.episodes)
    for a, b in zip(live.episodes, again.episodes, strict=True):
        assert (a.success, a.complete, a.index) == (b.success, b.complete, b.index)
        assert a.arrays() == b.arrays()


def test_replay_rejects_inputs_that_cannot_be_a_game() -> None:
    with pytest.raises(ValueError, match="distinct"):
        replay(0, PHYSICS, [3, 3])
    with pytest.raises(ValueError, match="after the end"):
        replay(0, PHYSICS, [5, 100_000], n_ticks=10)


def test_the_course_depends_on_the_seed_only() -> None:
    a, b, c = Game(7), Game(7), Game(8)
    mids = [a.course.window_middle(k) for k in range(20)]
    assert mids == [b.course.window_middle(k) for k in range(20)]
    assert mids != [c.course.window_middle(k) for k in range(20)]
    assert all(PHYSICS.window_middle_min <= m <= PHYSICS.window_middle_max for m in mids)


def test_physics_round_trips_and_refuses_unknown_parameters() -> None:
    assert Physics.from_dict(PHYSICS.to_dict()) == PHYSICS
    with pytest.raises(ValueError, match="unknown"):
        Physics.from_dict({**PHYSICS.to_dict(), "warp": 9})


def test_the_default_demonstrator_passes_most_tubes_and_a_clumsy_one_fewer() -> None:
    def rate(skill: Skill) -> float:
        eps = [e for g in range(40) for e in play(g, 100 + g, skill, max_ticks=3000).episodes]
        return sum(e.success for e in eps) / len(eps)

    good, clumsy = rate(Skill()), rate(Skill(skill=0.2, miss=0.5, spurious=0.05))
    assert good > 0.8
    assert clumsy < good - 0.2


def _reference_game(seed: int, physics: Physics, flaps: list[bool]) -> list[tuple[float, ...]]:
    """The bird's states and the counting states, tick by tick, from :func:`step` and :func:`collides` alone
    (what :meth:`Game.advance` inlines)."""
    course = Course(seed, physics)
    s = start_state(physics)
    tube = 0
    out: list[tuple[float, ...]] = []
    for flap in flaps:
        s = step(s, flap, physics)
        crashed = collides(s, tube, course, physics)
        out.append((s.t, s.x, s.y, s.v, course.right_edge(tube) - s.x, s.y - course.window_middle(tube)))
        if crashed:
            break
        if s.x >= course.right_edge(tube):
            tube += 1
    return out


@settings(max_examples=150, deadline=None)
@given(
    seed=st.integers(0, 2**63 - 1),
    flaps=st.lists(st.booleans(), min_size=1, max_size=400),
    gravity=st.floats(-0.5, -0.01),
    impulse=st.floats(0.5, 5.0),
    radius=st.floats(0.5, 6.0),
)
def test_the_inlined_tick_takes_the_reference_steps_bit_for_bit(
    seed: int, flaps: list[bool], gravity: float, impulse: float, radius: float
) -> None:
    physics = Physics(gravity=gravity, flap_velocity=impulse, bird_radius=radius)
    want = _reference_game(seed, physics, flaps)
    game = Game(seed, physics)
    got = []
    for flap in flaps:
        tube = game.tube
        game.advance(flap)
        e = game.episodes[-1] if game.tube != tube else game.current
        got.append((game.t, game.x, game.y, game.v, e.dx[-1], e.dy[-1]))
        if game.over:
            break
    assert got == want  # == on floats: the same bits (no NaN can arise here)
    assert game.state == BirdState(game.t, game.x, game.y, game.v)
