"""Players, sessions and games as the live server writes them (the writer's batches), and reads of games."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, cast

from sqlalchemy import Table, bindparam, insert, select, update
from sqlalchemy.orm import Session

from demoshape.core.flappy import TRAJECTORY_FIELDS, Episode
from demoshape.storage.data.codec import episode_id, pack
from demoshape.storage.db import rows_changed
from demoshape.storage.models import Base, EndReason, EpisodeRecord, GameRecord, GameStatus, Player, PlaySession, utcnow


def _table(model: type[Base]) -> Table:
    """The model's Table for Core statements: ``__table__`` is typed as a FromClause, which insert() refuses."""
    return cast(Table, model.__table__)


def create_session(
    db: Session,
    *,
    session_id: str,
    player_name: str,
    source: str,
    token_hash: str,
    client_address: str | None,
) -> PlaySession:
    player = Player(name=player_name)
    db.add(player)
    db.flush()
    row = PlaySession(
        id=session_id,
        player_id=player.id,
        token_hash=token_hash,
        source=source,
        client_address=client_address,
    )
    db.add(row)
    db.flush()
    return row


def session_by_token_hash(db: Session, token_hash: str) -> PlaySession | None:
    return db.scalars(select(PlaySession).where(PlaySession.token_hash == token_hash)).first()


@dataclass(frozen=True)
class NewGame:
    """A game that just started (its row is written before any of its episodes)."""

    game_id: str
    session_id: str
    player_id: int
    source: str
    seed: int
    physics: dict[str, Any]
    server_instance: str | None = None
    """The instance name of the process that plays it (``games.server_instance``)."""


@dataclass(frozen=True)
class FinishedEpisode:
    """An episode that just ended, with the game's input log up to its end (``status``: the game ended)."""

    game_id: str
    episode: Episode
    flap_ticks: list[int]
    n_ticks: int
    status: str | None = None
    end_reason: str | None = None
    meta: dict[str, Any] | None = None
    """How the game was played (``games.meta``), written with the game's end (``status``)."""


def write_batch(db: Session, games: Sequence[NewGame], episodes: Sequence[FinishedEpisode]) -> None:
    """What the live server wrote since the last batch, as a few executemany statements."""
    now = utcnow()
    if games:
        db.execute(
            insert(_table(GameRecord)),
            [
                {
                    "id": g.game_id,
                    "session_id": g.session_id,
                    "player_id": g.player_id,
                    "source": g.source,
                    "seed": g.seed,
                    "physics": g.physics,
                    "flap_ticks": [],
                    "n_ticks": 0,
                    "status": GameStatus.PLAYING,
                    "end_reason": None,
                    "started_at": now,
                    "ended_at": None,
                    "server_instance": g.server_instance,
                }
                for g in games
            ],
        )
    if not episodes:
        return
    rows = []
    for f in episodes:
        e = f.episode
        row: dict[str, Any] = {
            "game_id": f.game_id,
            "index": e.index,
            "success": e.success,
            "complete": e.complete,
            "length": e.length,
            "start_tick": e.start_tick,
            "window_middle": e.window_middle,
            "created_at": now,
        }
        for name in TRAJECTORY_FIELDS:
            row[name] = pack(name, getattr(e, name))
        rows.append(row)
    db.execute(insert(_table(EpisodeRecord)), rows)
    latest: dict[str, FinishedEpisode] = {}
    for f in episodes:
        latest[f.game_id] = f
    table = _table(GameRecord)
    going = [{"gid": f.game_id, "flaps": f.flap_ticks, "n": f.n_ticks} for f in latest.values() if not f.status]
    ended = [
        {
            "gid": f.game_id,
            "flaps": f.flap_ticks,
            "n": f.n_ticks,
            "st": f.status,
            "why": f.end_reason,
            "at": now,
            "meta": f.meta,
        }
        for f in latest.values()
        if f.status
    ]
    if going:
        db.execute(
            update(table)
            .where(table.c.id == bindparam("gid"))
            .values(flap_ticks=bindparam("flaps"), n_ticks=bindparam("n")),
            going,
        )
    if ended:
        db.execute(
            update(table)
            .where(table.c.id == bindparam("gid"))
            .values(
                flap_ticks=bindparam("flaps"),
                n_ticks=bindparam("n"),
                status=bindparam("st"),
                end_reason=bindparam("why"),
                ended_at=bindparam("at"),
                meta=bindparam("meta"),
            ),
            ended,
        )


def mark_interrupted(db: Session) -> int:
    """Every game still ``playing``, as left by a server that died: their episode in flight is lost, the rest is
    intact. Only for a database no server runs on: a server marks only dead instances' games (``storage.instances``)."""
    return rows_changed(
        db,
        update(GameRecord)
        .where(GameRecord.status == GameStatus.PLAYING)
        .values(status=GameStatus.INTERRUPTED, end_reason=EndReason.SERVER_STOPPED, ended_at=utcnow()),
    )


def mark_failed(db: Session, game_ids: Iterable[str]) -> None:
    """Games whose writes the database lost (the writer gave up a batch): ``interrupted`` by ``storage_error``."""
    db.execute(
        update(GameRecord)
        .where(GameRecord.id.in_(sorted(game_ids)), GameRecord.status == GameStatus.PLAYING)
        .values(status=GameStatus.INTERRUPTED, end_reason=EndReason.STORAGE_ERROR, ended_at=utcnow())
    )


def get_game(db: Session, game_id: str) -> GameRecord | None:
    return db.get(GameRecord, game_id)


def iter_games(db: Session, batch: int = 200) -> Iterator[GameRecord]:
    yield from db.scalars(
        select(GameRecord).order_by(GameRecord.started_at, GameRecord.id).execution_options(yield_per=batch)
    )


def games_of_player(db: Session, player: str) -> list[GameRecord]:
    """Every game of the players with this name (a soak run's games: its bots share one name)."""
    return list(
        db.scalars(select(GameRecord).join(Player, GameRecord.player_id == Player.id).where(Player.name == player))
    )


def episodes_of_player(db: Session, player: str) -> dict[str, bool]:
    """Episode id -> complete, for every stored episode of the players with this name."""
    rows = db.execute(
        select(EpisodeRecord.game_id, EpisodeRecord.index, EpisodeRecord.complete)
        .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
        .join(Player, GameRecord.player_id == Player.id)
        .where(Player.name == player)
    )
    return {episode_id(g, i): complete for g, i, complete in rows}
