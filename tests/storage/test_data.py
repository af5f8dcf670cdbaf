"""Data functions on both backends: what the live server writes reads back bit for bit."""

from __future__ import annotations

import numpy as np
from sqlalchemy.orm import Session, sessionmaker

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import from_game
from demoshape.core.flappy import TRAJECTORY_FIELDS, Physics
from demoshape.storage import data
from demoshape.storage.db import get_row, key_length
from demoshape.storage.models import EndReason, GameRecord, GameStatus
from demoshape.tools.verify import verify_database


def _record_game(sessions: sessionmaker[Session], game_id: str, seed: int, source: str = "bot") -> int:
    """Writes a whole demonstrator game the way the live server does; returns the episode count."""
    game = play(seed, seed + 1, max_ticks=3000)
    with sessions.begin() as db:
        s = data.create_session(
            db,
            session_id=game_id[:32],
            player_name=f"p{seed}",
            source=source,
            token_hash=f"{seed:064d}",
            client_address="127.0.0.1",
        )
        player_id = s.player_id
    with sessions.begin() as db:
        data.write_batch(
            db, [data.NewGame(game_id, game_id[:32], player_id, source, game.seed, game.physics.to_dict())], []
        )
    flaps: list[int] = []
    for i, e in enumerate(game.episodes):
        last = i == len(game.episodes) - 1
        flaps = [t for t in game.flap_ticks if t < e.t[-1]]
        with sessions.begin() as db:
            data.write_batch(
                db,
                [],
                [
                    data.FinishedEpisode(
                        game_id,
                        e,
                        flaps,
                        e.t[-1],
                        status="over" if last else None,
                        end_reason="crashed" if last else None,
                    )
                ],
            )
    return len(game.episodes)


def test_episodes_read_back_bit_for_bit_and_replay(sessions: sessionmaker[Session]) -> None:
    n = _record_game(sessions, "g" * 32, seed=7)
    game = play(7, 8, max_ticks=3000)
    with sessions() as db:
        demos = list(data.iter_demonstrations(db, data.DemoFilter()))
        assert len(demos) == n == len(game.episodes)
        expected = from_game(game, "g" * 32, "p7", "bot")
        for got, want in zip(demos, expected, strict=True):
            assert got.episode_id == want.episode_id and got.success == want.success
            for name in TRAJECTORY_FIELDS:
                assert got.arrays[name].dtype == want.arrays[name].dtype
                assert np.array_equal(got.arrays[name], want.arrays[name])
        checks = verify_database(db)
    assert [c.ok for c in checks] == [True]


def test_filters_pagination_stats_delete(sessions: sessionmaker[Session]) -> None:
    n1 = _record_game(sessions, "a" * 32, seed=1)
    n2 = _record_game(sessions, "b" * 32, seed=2, source="human")
    with sessions() as db:
        assert data.count_demonstrations(db, data.DemoFilter()) == n1 + n2
        assert data.count_demonstrations(db, data.DemoFilter(player="p1")) == n1
        assert data.count_demonstrations(db, data.DemoFilter(source="human")) == n2
        ok = data.count_demonstrations(db, data.DemoFilter(success=True))
        assert ok == n1 + n2 - 2  # each game ends with one failed episode
        assert data.count_demonstrations(db, data.DemoFilter(min_length=81)) == ok
        page = data.list_demonstrations(db, data.DemoFilter(), limit=2, offset=1)
        assert len(page) == 2
        st = data.stats(db)
        assert st["games"] == 2 and st["episodes"] == n1 + n2 and st["successful_episodes"] == ok
    with sessions.begin() as db:
        assert data.delete_demonstration(db, "a" * 32, 0)
        assert not data.delete_demonstration(db, "a" * 32, 0)
    with sessions() as db:
        assert data.count_demonstrations(db, data.DemoFilter()) == n1 + n2 - 1


def test_import_and_interrupted_games(sessions: sessionmaker[Session]) -> None:
    game = play(3, 4, max_ticks=3000)
    demos = from_game(game, "imported-1", "someone", "human")
    with sessions.begin() as db:
        assert data.import_demonstrations(db, demos) == len(demos)
    with sessions() as db:
        back = list(data.iter_demonstrations(db, data.DemoFilter(game_id="imported-1")))
        assert [d.episode_id for d in back] == [d.episode_id for d in demos]
        assert all(c.ok for c in verify_database(db))
    with sessions.begin() as db:
        s = data.create_session(
            db, session_id="s" * 32, player_name="x", source="human", token_hash="h" * 64, client_address=None
        )
        data.write_batch(db, [data.NewGame("live-1", s.id, s.player_id, "human", 5, Physics().to_dict())], [])
    with sessions.begin() as db:
        assert data.mark_interrupted(db) == 1
    with sessions() as db:
        g = data.get_game(db, "live-1")
        assert g is not None and g.status == "interrupted"
        assert all(c.ok for c in verify_database(db))


def test_dashboard_counts_per_player_reads_and_lookups(sessions: sessionmaker[Session]) -> None:
    n1 = _record_game(sessions, "a" * 32, seed=1)
    n2 = _record_game(sessions, "b" * 32, seed=2, source="human")
    with sessions.begin() as db:
        assert data.player_counts(db) == [
            {"player": "p1", "source": "bot", "episodes": n1, "successful": n1 - 1},
            {"player": "p2", "source": "human", "episodes": n2, "successful": n2 - 1},
        ]
        outcomes = data.episode_outcomes(db, "human")
        assert len(outcomes) == n2 and sum(ok for _, ok in outcomes) == n2 - 1
        assert len(data.episode_outcomes(db)) == n1 + n2
        assert [g.id for g in data.games_of_player(db, "p1")] == ["a" * 32]
        stored = data.episodes_of_player(db, "p2")
        assert sorted(stored) == sorted(data.episode_id("b" * 32, i) for i in range(n2))
        assert data.games_of_player(db, "nobody") == [] and data.episodes_of_player(db, "nobody") == {}
        assert get_row(db, GameRecord, "a" * 32) is not None
        assert get_row(db, GameRecord, "a" * 65) is None and key_length(GameRecord) == 64
    with sessions.begin() as db:
        s = data.create_session(
            db, session_id="s" * 32, player_name="x", source="human", token_hash="h" * 64, client_address=None
        )
        data.write_batch(db, [data.NewGame("live-1", s.id, s.player_id, "human", 5, Physics().to_dict())], [])
    with sessions.begin() as db:
        data.mark_failed(db, {"live-1", "a" * 32})  # only a game still playing is marked
    with sessions.begin() as db:
        live, ended = get_row(db, GameRecord, "live-1"), get_row(db, GameRecord, "a" * 32)
        assert live is not None and (live.status, live.end_reason) == (GameStatus.INTERRUPTED, EndReason.STORAGE_ERROR)
        assert ended is not None and (ended.status, ended.end_reason) == ("over", "crashed")
