"""web/physics.js computes exactly what demoshape.core.flappy computes: every stored state, bit for bit.

Games are played by the Python reference (the demonstrator at several skills, "human-like" random flappers),
written through the real storage layer into a real SQLite file, read back, and replayed in Node with
physics.js from the stored physics, window middles and flap ticks alone. Every float64 field is compared as
bytes with the stored blob, every int and flag by value; the test fails on the first divergence, and a
perturbed constant (one ulp) is shown to be caught. A Hypothesis property test draws physics and flaps.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sqlalchemy import select
from sqlalchemy.orm import Session, sessionmaker

from demoshape.core.demonstrator import Demonstrator, Skill, play, view_of
from demoshape.core.flappy import TRAJECTORY_FIELDS, Game, Physics, replay
from demoshape.storage import data
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import EpisodeRecord, GameRecord
from tests.web.node_physics import NodePhysics

FLOATS = ("x", "y", "v", "dx", "dy")


@pytest.fixture(scope="module")
def node() -> Iterator[NodePhysics]:
    n = NodePhysics()
    yield n
    n.close()


def _human_like(seed: int, rate: float, max_ticks: int) -> Game:
    """Key presses at random moments with a refractory gap, the way a person mashes Space."""
    rng = np.random.default_rng(seed + 10_000)
    game = Game(seed)
    gap = 0
    while not game.over and game.state.t < max_ticks:
        gap -= 1
        flap = gap <= 0 and bool(rng.random() < rate)
        if flap:
            gap = int(rng.integers(1, 12))
        game.tick(flap)
    if not game.over:
        game.abandon()
    return game


def _games() -> list[tuple[str, Game]]:
    games: list[tuple[str, Game]] = []
    for i, skill in enumerate((0.0, 0.25, 0.5, 0.75, 0.9, 1.0)):
        for j, miss in enumerate((0.05, 0.2, 0.45)):
            for seed in range(3):
                s = 100 * i + 10 * j + seed
                games.append(("bot", play(s, s + 7, Skill(skill=skill, miss=miss), max_ticks=1500)))
    for seed in range(40):
        games.append(("human", _human_like(seed, rate=0.04 + 0.004 * seed, max_ticks=1500)))
    for seed in EDGE_SEEDS:
        games.append(("bot", _sloppy(seed)))
    return games


EDGE_SEEDS = (206, 233, 240, 243, 312)
"""Sloppy-demonstrator games (found by search) that leave the window at the very tick of reaching the right edge:
the tick where the collision test and the episode's success test both apply."""


def _sloppy(seed: int) -> Game:
    rng = np.random.default_rng(seed)
    game = Game(seed)
    player = Demonstrator(seed, Skill(skill=float(rng.random()), miss=0.3, spurious=0.05))
    while not game.over and game.state.t < 1000:
        game.tick(player.decide(view_of(game)))
    return game


def _store(sessions: sessionmaker[Session], games: list[tuple[str, Game]]) -> None:
    """As the live server writes: the game row first, then each episode with the input log up to its end."""
    for n, (source, game) in enumerate(games):
        gid = f"{n:032x}"
        with sessions.begin() as db:
            s = data.create_session(
                db, session_id=gid, player_name=f"p{n}", source=source, token_hash=f"{n:064d}", client_address=None
            )
            new = data.NewGame(gid, gid, s.player_id, source, game.seed, game.physics.to_dict())
            data.write_batch(db, [new], [])
        for i, e in enumerate(game.episodes):
            last = i == len(game.episodes) - 1
            status = ("over" if e.complete else "disconnected") if last else None
            finished = data.FinishedEpisode(
                gid, e, [t for t in game.flap_ticks if t < e.t[-1]], e.t[-1], status, "crashed" if last else None
            )
            with sessions.begin() as db:
                data.write_batch(db, [], [finished])


def _crash_kind(p: Physics, e: EpisodeRecord) -> str:
    """Where a failed complete episode ended: floor, ceiling, a tube's front face, inside it, at its right edge."""
    x = float(np.frombuffer(e.x, "<f8")[-1])
    y = float(np.frombuffer(e.y, "<f8")[-1])
    r = p.bird_radius
    if y - r <= 0.0:
        return "floor"
    if y + r >= p.height:
        return "ceiling"
    right = p.first_tube + e.index * p.tube_spacing
    if x == right:
        return "tube right edge"
    return "tube front" if x == math.ceil(right - p.tube_width - r) else "tube inside"


def divergences(stored: list[EpisodeRecord], answer: Any) -> list[str]:
    """Every difference between the stored episodes (the Python reference) and physics.js's replay."""
    out: list[str] = []
    got = answer["episodes"]
    if len(got) != len(stored):
        out.append(f"{len(got)} episodes, stored {len(stored)}")
    for e, j in zip(stored, got, strict=False):
        where = f"episode {e.index}"
        for name in ("index", "success", "complete"):
            if j[name] != getattr(e, name):
                out.append(f"{where}: {name} {j[name]!r} != {getattr(e, name)!r}")
        if bytes.fromhex(j["window_middle"]) != np.float64(e.window_middle).tobytes():
            out.append(f"{where}: window_middle")
        for name in ("t", "flap"):
            if j[name] != np.frombuffer(getattr(e, name), "<i8").tolist():
                out.append(f"{where}: {name}")
        for name in FLOATS:
            mine, ref = bytes.fromhex(j[name]), getattr(e, name)
            if mine != ref:
                a, b = np.frombuffer(mine, "<f8"), np.frombuffer(ref, "<f8")
                bad = next((i for i in range(min(len(a), len(b))) if a[i].tobytes() != b[i].tobytes()), None)
                out.append(f"{where}: {name} differs at state {bad} ({len(a)} vs {len(b)} states)")
    return out


def tick_divergences(game: Game, answer: Any) -> list[str]:
    """Sim.tick's fields against Game.tick's, as the server's state frame derives them."""
    ref = Game(game.seed, game.physics)
    flaps = set(game.flap_ticks)
    out: list[str] = []
    ticks = answer["ticks"]
    n = 0
    while not ref.over and ref.state.t < game.state.t:
        flap = ref.state.t in flaps
        res = ref.tick(flap)
        s = res.state
        want = np.array([s.x, s.y, s.v, ref.course.window_middle(ref.tube)], "<f8").tobytes().hex()
        ep = [res.finished.index, res.finished.success] if res.finished else None
        expect = [s.t, ref.tube, want, int(flap), ep, "crashed" if res.game_over else None]
        if n >= len(ticks) or ticks[n] != expect:
            out.append(f"tick {s.t}: {ticks[n] if n < len(ticks) else None} != {expect}")
            break
        n += 1
    if n != len(ticks):
        out.append(f"{len(ticks)} ticks, expected {n}")
    return out


def _request(g: GameRecord, episodes: list[EpisodeRecord]) -> tuple[dict[str, Any], list[float], list[int], int]:
    return dict(g.physics), [e.window_middle for e in episodes], list(g.flap_ticks), g.n_ticks


def test_every_stored_state_replays_bit_for_bit_in_physics_js(node: NodePhysics, tmp_path: Any) -> None:
    games = _games()
    engine = make_engine(f"sqlite:///{tmp_path / 'games.sqlite3'}")
    upgrade(engine)
    sessions = make_sessionmaker(engine)
    _store(sessions, games)
    states = 0
    kinds: Counter[str] = Counter()
    with sessions() as db:
        rows = db.scalars(select(GameRecord).order_by(GameRecord.id)).all()
        assert len(rows) == len(games)
        for g, (_, game) in zip(rows, games, strict=True):
            episodes = list(
                db.scalars(select(EpisodeRecord).where(EpisodeRecord.game_id == g.id).order_by(EpisodeRecord.index))
            )
            answer = node.run(*_request(g, episodes))
            assert divergences(episodes, answer) == [], g.id
            assert tick_divergences(game, answer) == [], g.id
            states += sum(e.length for e in episodes)
            last = episodes[-1]
            kinds["cut short" if not last.complete else _crash_kind(game.physics, last)] += 1
            kinds.update("passed" for e in episodes if e.success)
    engine.dispose()
    print(f"\n{states} stored states of {len(games)} games compared bit for bit; endings {dict(kinds)}")
    assert states >= 20_000
    for kind in ("floor", "ceiling", "tube front", "tube inside", "tube right edge", "cut short", "passed"):
        assert kinds[kind] > 0, (kind, kinds)


FLOAT_CONSTANTS = ("gravity", "flap_velocity", "start_y", "bird_radius", "window", "height")


@settings(max_examples=40, deadline=None)
@given(
    name=st.sampled_from(FLOAT_CONSTANTS),
    ulps=st.integers(-1000, 1000).filter(bool),
    seed=st.integers(0, 999),
    human=st.booleans(),
)
def test_a_constant_off_by_some_ulps_is_caught_exactly_when_it_changes_a_state(
    node: NodePhysics, name: str, ulps: int, seed: int, human: bool
) -> None:
    """The comparison is sharp and has no false alarms: physics.js given a constant a few ulps off is flagged if
    and only if the Python reference with that same constant computes different states."""
    game = _human_like(seed, 0.08, max_ticks=600) if human else play(seed, seed + 1, max_ticks=600)
    physics = game.physics.to_dict()
    for _ in range(abs(ulps)):
        physics[name] = math.nextafter(physics[name], math.inf if ulps > 0 else -math.inf)
    middles = [game.course.window_middle(k) for k in range(len(game.episodes) + 3)]
    answer = node.run(physics, middles, game.flap_ticks, game.state.t)
    off = Game(game.seed, Physics.from_dict(physics))
    flaps = set(game.flap_ticks)
    while not off.over and off.state.t < game.state.t:
        off.tick(off.state.t in flaps)
    if not off.over:
        off.abandon()
    changed = _blobs(off) != _blobs(game)
    assert (divergences(_records(game), answer) != []) == changed
    assert divergences(_records(off), answer) == []


def _blobs(game: Game) -> list[tuple[Any, ...]]:
    return [
        (e.index, e.success, e.complete, *(data.pack(n, getattr(e, n)) for n in TRAJECTORY_FIELDS))
        for e in game.episodes
    ]


def _records(game: Game) -> list[EpisodeRecord]:
    """The game's episodes encoded as the storage layer encodes them (for the tests without a database)."""
    out = []
    for e in game.episodes:
        row = EpisodeRecord(
            index=e.index, success=e.success, complete=e.complete, length=e.length, window_middle=e.window_middle
        )
        for name in TRAJECTORY_FIELDS:
            setattr(row, name, data.pack(name, getattr(e, name)))
        out.append(row)
    return out


@st.composite
def physics_and_flaps(draw: st.DrawFn) -> tuple[Physics, int, list[int], int]:
    height = draw(st.floats(20.0, 1000.0))
    radius = draw(st.floats(0.01, height / 8))
    spacing = draw(st.integers(5, 300))
    width = draw(st.integers(1, spacing))
    window = draw(st.floats(2 * radius + 0.01, height))
    low = draw(st.floats(0.0, height))
    physics = Physics(
        gravity=-draw(st.floats(1e-4, 2.0)),
        flap_velocity=draw(st.floats(1e-3, 20.0)),
        height=height,
        start_y=draw(st.floats(radius, height - radius)),
        bird_radius=radius,
        tube_spacing=spacing,
        tube_width=width,
        first_tube=draw(st.integers(width, 400)),
        window=window,
        window_middle_min=low,
        window_middle_max=draw(st.floats(low, height)),
    )
    n = draw(st.integers(1, 3000))
    flaps = sorted(draw(st.sets(st.integers(0, n - 1), max_size=400)))
    return physics, draw(st.integers(0, 2**63 - 1)), flaps, n


@settings(max_examples=150, deadline=None)
@given(case=physics_and_flaps())
def test_random_physics_and_flaps_replay_bit_for_bit(
    node: NodePhysics, case: tuple[Physics, int, list[int], int]
) -> None:
    physics, seed, flaps, n = case
    game = Game(seed, physics)
    while not game.over and game.state.t < n:
        flap = game.state.t in flaps
        game.tick(flap)
    if not game.over:
        game.abandon()
    again = replay(seed, physics, game.flap_ticks, game.state.t)
    assert [e.y for e in again.episodes] == [e.y for e in game.episodes]
    middles = [game.course.window_middle(k) for k in range(len(game.episodes))]
    answer = node.run(physics.to_dict(), middles, game.flap_ticks, game.state.t)
    assert divergences(_records(game), answer) == []
    assert tick_divergences(game, answer) == []


def test_an_unknown_tube_is_an_error_not_a_guess(node: NodePhysics) -> None:
    game = play(3, 4, max_ticks=400)
    assert len(game.episodes) > 2
    with pytest.raises(AssertionError, match="tube 1 is not known"):
        node.run(game.physics.to_dict(), [game.episodes[0].window_middle], game.flap_ticks, game.state.t)
