"""Data functions: each takes a SQLAlchemy session and never commits; the caller owns the transaction."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from datetime import datetime
from typing import Any

import numpy as np
from sqlalchemy import Select, bindparam, delete, func, insert, select, update
from sqlalchemy.orm import Session

from demoshape.core.demos_format import Demonstration
from demoshape.core.flappy import TRAJECTORY_FIELDS, Episode, Physics
from demoshape.storage.models import EpisodeRecord, GameRecord, Player, PlaySession, utcnow

INT_FIELDS = ("t", "flap")


def pack(name: str, values: Sequence[float] | np.ndarray) -> bytes:
    """A per-tick array as little-endian bytes: int64 for ``t`` and ``flap``, float64 otherwise."""
    dtype = "<i8" if name in INT_FIELDS else "<f8"
    return np.asarray(values, dtype=dtype).tobytes()


def unpack(name: str, raw: bytes) -> np.ndarray:
    dtype = "<i8" if name in INT_FIELDS else "<f8"
    return np.frombuffer(raw, dtype=dtype).astype(np.int64 if name in INT_FIELDS else np.float64)


def episode_id(game_id: str, index: int) -> str:
    return f"{game_id}:{index}"


def split_episode_id(value: str) -> tuple[str, int] | None:
    game_id, sep, index = value.rpartition(":")
    if not sep or not game_id or not index.isdigit() or len(index) > 9:
        return None
    return game_id, int(index)


# --- players, sessions, games -------------------------------------------------------------------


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


def create_game(
    db: Session, *, game_id: str, session_id: str, player_id: int, source: str, seed: int, physics: Physics
) -> None:
    db.add(
        GameRecord(
            id=game_id,
            session_id=session_id,
            player_id=player_id,
            source=source,
            seed=seed,
            physics=physics.to_dict(),
            flap_ticks=[],
            n_ticks=0,
            status="playing",
        )
    )


def store_episode(
    db: Session,
    *,
    game_id: str,
    episode: Episode,
    flap_ticks: list[int],
    n_ticks: int,
    status: str | None = None,
    end_reason: str | None = None,
) -> None:
    """An episode that just ended, and the game's input log up to its end (``status``: the game ended too)."""
    db.add(episode_record(game_id, episode))
    values: dict[str, Any] = {"flap_ticks": flap_ticks, "n_ticks": n_ticks}
    if status is not None:
        values |= {"status": status, "end_reason": end_reason, "ended_at": utcnow()}
    db.execute(update(GameRecord).where(GameRecord.id == game_id).values(**values))


def episode_record(game_id: str, e: Episode) -> EpisodeRecord:
    return EpisodeRecord(
        game_id=game_id,
        index=e.index,
        success=e.success,
        complete=e.complete,
        length=e.length,
        start_tick=e.start_tick,
        window_middle=e.window_middle,
        **{name: pack(name, getattr(e, name)) for name in TRAJECTORY_FIELDS},
    )


@dataclass(frozen=True)
class NewGame:
    """A game that just started (its row is written before any of its episodes)."""

    game_id: str
    session_id: str
    player_id: int
    source: str
    seed: int
    physics: dict[str, Any]


@dataclass(frozen=True)
class FinishedEpisode:
    """An episode that just ended, with the game's input log up to its end (``status``: the game ended)."""

    game_id: str
    episode: Episode
    flap_ticks: list[int]
    n_ticks: int
    status: str | None = None
    end_reason: str | None = None


def write_batch(db: Session, games: Sequence[NewGame], episodes: Sequence[FinishedEpisode]) -> None:
    """What the live server wrote since the last batch, as a few executemany statements."""
    now = utcnow()
    if games:
        db.execute(
            insert(GameRecord.__table__),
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
                    "status": "playing",
                    "end_reason": None,
                    "started_at": now,
                    "ended_at": None,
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
    db.execute(insert(EpisodeRecord.__table__), rows)
    latest: dict[str, FinishedEpisode] = {}
    for f in episodes:
        latest[f.game_id] = f
    table = GameRecord.__table__
    going = [{"gid": f.game_id, "flaps": f.flap_ticks, "n": f.n_ticks} for f in latest.values() if not f.status]
    ended = [
        {"gid": f.game_id, "flaps": f.flap_ticks, "n": f.n_ticks, "st": f.status, "why": f.end_reason, "at": now}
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
            ),
            ended,
        )


def mark_interrupted(db: Session) -> int:
    """Games left ``playing`` by a server that died: their episode in flight is lost, the rest is intact."""
    result = db.execute(
        update(GameRecord)
        .where(GameRecord.status == "playing")
        .values(status="interrupted", end_reason="server_stopped", ended_at=utcnow())
    )
    return int(result.rowcount or 0)  # type: ignore[attr-defined]


def get_game(db: Session, game_id: str) -> GameRecord | None:
    return db.get(GameRecord, game_id)


def iter_games(db: Session, batch: int = 200) -> Iterator[GameRecord]:
    yield from db.scalars(
        select(GameRecord).order_by(GameRecord.started_at, GameRecord.id).execution_options(yield_per=batch)
    )


# --- demonstrations -----------------------------------------------------------------------------


@dataclass(frozen=True)
class DemoFilter:
    player: str | None = None
    success: bool | None = None
    source: str | None = None
    since: datetime | None = None
    until: datetime | None = None
    min_length: int | None = None
    game_id: str | None = None


def _filtered(stmt: Select[Any], f: DemoFilter) -> Select[Any]:
    stmt = stmt.join(GameRecord, EpisodeRecord.game_id == GameRecord.id).join(Player, GameRecord.player_id == Player.id)
    if f.player is not None:
        stmt = stmt.where(Player.name == f.player)
    if f.success is not None:
        stmt = stmt.where(EpisodeRecord.success == f.success)
    if f.source is not None:
        stmt = stmt.where(GameRecord.source == f.source)
    if f.since is not None:
        stmt = stmt.where(EpisodeRecord.created_at >= f.since)
    if f.until is not None:
        stmt = stmt.where(EpisodeRecord.created_at < f.until)
    if f.min_length is not None:
        stmt = stmt.where(EpisodeRecord.length >= f.min_length)
    if f.game_id is not None:
        stmt = stmt.where(EpisodeRecord.game_id == f.game_id)
    return stmt


def count_demonstrations(db: Session, f: DemoFilter) -> int:
    return int(db.scalar(_filtered(select(func.count(EpisodeRecord.id)), f)) or 0)


def list_demonstrations(
    db: Session, f: DemoFilter, *, limit: int | None, offset: int = 0
) -> list[tuple[EpisodeRecord, GameRecord, str]]:
    stmt = (
        _filtered(select(EpisodeRecord, GameRecord, Player.name), f)
        .order_by(EpisodeRecord.created_at, EpisodeRecord.id)
        .offset(offset)
    )
    if limit is not None:
        stmt = stmt.limit(limit)
    return [(e, g, name) for e, g, name in db.execute(stmt)]


def iter_demonstrations(db: Session, f: DemoFilter, batch: int = 500) -> Iterator[Demonstration]:
    stmt = (
        _filtered(select(EpisodeRecord, GameRecord, Player.name), f)
        .order_by(EpisodeRecord.created_at, EpisodeRecord.id)
        .execution_options(yield_per=batch)
    )
    for e, g, name in db.execute(stmt):
        yield to_demonstration(e, g, name)


def get_demonstration(db: Session, game_id: str, index: int) -> tuple[EpisodeRecord, GameRecord, str] | None:
    row = db.execute(
        select(EpisodeRecord, GameRecord, Player.name)
        .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
        .join(Player, GameRecord.player_id == Player.id)
        .where(EpisodeRecord.game_id == game_id, EpisodeRecord.index == index)
    ).first()
    return None if row is None else (row[0], row[1], row[2])


def delete_demonstration(db: Session, game_id: str, index: int) -> bool:
    result = db.execute(delete(EpisodeRecord).where(EpisodeRecord.game_id == game_id, EpisodeRecord.index == index))
    return bool(result.rowcount)  # type: ignore[attr-defined]


def arrays_of(e: EpisodeRecord) -> dict[str, np.ndarray]:
    return {name: unpack(name, getattr(e, name)) for name in TRAJECTORY_FIELDS}


def to_demonstration(e: EpisodeRecord, g: GameRecord, player: str) -> Demonstration:
    return Demonstration(
        episode_id=episode_id(g.id, e.index),
        game_id=g.id,
        player=player,
        source=g.source,
        success=e.success,
        physics=Physics.from_dict(g.physics),
        seed=g.seed,
        arrays=arrays_of(e),
        episode_index=e.index,
        complete=e.complete,
    )


def existing_game_ids(db: Session, ids: Iterable[str]) -> list[str]:
    ids = list(ids)
    found: list[str] = []
    for i in range(0, len(ids), 500):
        found += db.scalars(select(GameRecord.id).where(GameRecord.id.in_(ids[i : i + 500]))).all()
    return found


def import_demonstrations(db: Session, demos: Sequence[Demonstration]) -> int:
    """Stores validated demonstrations as imported games (one per ``game_id``, one player per name)."""
    players: dict[str, int] = {}
    games: dict[str, GameRecord] = {}
    for d in demos:
        if d.player not in players:
            p = Player(name=d.player)
            db.add(p)
            db.flush()
            players[d.player] = p.id
        g = games.get(d.game_id)
        if g is None:
            g = GameRecord(
                id=d.game_id,
                session_id=None,
                player_id=players[d.player],
                source=d.source,
                seed=d.seed,
                physics=d.physics.to_dict(),
                flap_ticks=[],
                n_ticks=0,
                status="imported",
                end_reason="imported",
                ended_at=utcnow(),
            )
            games[d.game_id] = g
            db.add(g)
        t = d.arrays["t"]
        flaps = sorted(set(g.flap_ticks) | {int(x) for x in t[d.arrays["flap"] == 1]})
        g.flap_ticks = flaps
        g.n_ticks = max(g.n_ticks, int(t[-1]))
        db.add(
            EpisodeRecord(
                game_id=d.game_id,
                index=d.episode_index,
                success=d.success,
                complete=d.complete,
                length=d.length,
                start_tick=int(t[0]),
                window_middle=float(d.arrays["y"][0] - d.arrays["dy"][0]),
                **{name: pack(name, d.arrays[name]) for name in TRAJECTORY_FIELDS},
            )
        )
    db.flush()
    return len(demos)


# --- stats --------------------------------------------------------------------------------------


def stats(db: Session) -> dict[str, Any]:
    episodes = int(db.scalar(select(func.count(EpisodeRecord.id))) or 0)
    successes = int(db.scalar(select(func.count(EpisodeRecord.id)).where(EpisodeRecord.success)) or 0)
    by_source: dict[str, dict[str, int]] = {}
    rows = db.execute(
        select(
            GameRecord.source,
            func.count(EpisodeRecord.id),
            func.count(EpisodeRecord.id).filter(EpisodeRecord.success),
        )
        .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
        .group_by(GameRecord.source)
    )
    for source, n, ok in rows:
        by_source[source] = {"episodes": int(n), "successful_episodes": int(ok)}
    return {
        "players": int(db.scalar(select(func.count(Player.id))) or 0),
        "sessions": int(db.scalar(select(func.count(PlaySession.id))) or 0),
        "games": int(db.scalar(select(func.count(GameRecord.id))) or 0),
        "episodes": episodes,
        "successful_episodes": successes,
        "success_rate": successes / episodes if episodes else None,
        "by_source": by_source,
    }


def episode_ids_matching(db: Session, f: DemoFilter) -> list[str]:
    """Ids of the demonstrations a filter selects, in the export's order (oldest first)."""
    stmt = _filtered(select(EpisodeRecord.game_id, EpisodeRecord.index), f).order_by(
        EpisodeRecord.created_at, EpisodeRecord.id
    )
    return [episode_id(g, i) for g, i in db.execute(stmt)]


def demonstrations_by_ids(db: Session, ids: Sequence[str]) -> list[Demonstration]:
    """The demonstrations with these ids, in the order given; ids no longer stored are left out."""
    wanted = [p for p in (split_episode_id(i) for i in ids) if p is not None]
    found: dict[tuple[str, int], Demonstration] = {}
    for start in range(0, len(wanted), 500):
        chunk = wanted[start : start + 500]
        games = {g for g, _ in chunk}
        stmt = _filtered(select(EpisodeRecord, GameRecord, Player.name), DemoFilter()).where(GameRecord.id.in_(games))
        keys = set(chunk)
        for e, g, name in db.execute(stmt):
            if (g.id, e.index) in keys:
                found[(g.id, e.index)] = to_demonstration(e, g, name)
    return [found[k] for k in wanted if k in found]
