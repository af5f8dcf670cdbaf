"""Games written the way the live server writes them, into a real database through the storage layer."""

from __future__ import annotations

import hashlib

from sqlalchemy.orm import Session, sessionmaker

from demoshape.core.flappy import Game
from demoshape.storage import data
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade


def sqlite_sessions(path: str) -> sessionmaker[Session]:
    """A migrated SQLite file at ``path`` and its sessions."""
    engine = make_engine(f"sqlite:///{path}")
    upgrade(engine)
    return make_sessionmaker(engine)


def record_game(
    sessions: sessionmaker[Session], game_id: str, game: Game, player: str = "ann", source: str = "human"
) -> None:
    """One finished game, its row first and then every episode, as the writer thread's batches do."""
    with sessions.begin() as db:
        s = data.create_session(
            db,
            session_id=game_id[:32],
            player_name=player,
            source=source,
            token_hash=hashlib.sha256(game_id.encode()).hexdigest(),
            client_address="127.0.0.1",
        )
        player_id = s.player_id
        data.write_batch(db, [data.NewGame(game_id, s.id, player_id, source, game.seed, game.physics.to_dict())], [])
    crashed = game.episodes[-1].complete
    episodes = []
    for i, e in enumerate(game.episodes):
        last = i == len(game.episodes) - 1
        episodes.append(
            data.FinishedEpisode(
                game_id,
                e,
                [t for t in game.flap_ticks if t < e.t[-1]],
                e.t[-1],
                status=("over" if crashed else "ended") if last else None,
                end_reason=("crashed" if crashed else "tick_limit") if last else None,
            )
        )
    with sessions.begin() as db:
        data.write_batch(db, [], episodes)
