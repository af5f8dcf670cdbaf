"""Which ``serve`` processes are alive, and the games of dead ones, when several processes share one database.

Each process upserts its row of ``server_instances`` at start-up and refreshes ``last_seen`` every few seconds
(``demoshape.server.instances``); every game it plays carries its name (``games.server_instance``). A ``playing``
game whose process is dead cannot go on: its episode in flight is lost, its stored episodes are intact, and its row
is marked ``interrupted`` (``server_stopped``). A process is dead when it is

- this process's own earlier run (the same instance name): marked at start-up, before it plays any game;
- an instance whose ``last_seen`` is older than the stale threshold, or that has no row at all;

and a game stored without an instance (before migration 0007) is marked only when no other instance is alive.

Times come from the database's clock on PostgreSQL, so processes on several machines compare one clock; from this
machine's on SQLite (one file: one machine).
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass
from datetime import datetime, timedelta

from sqlalchemy import delete, func, select, update
from sqlalchemy.orm import Session

from demoshape.storage.db import rows_changed
from demoshape.storage.models import EndReason, GameRecord, GameStatus, ServerInstance, utcnow


def database_now(db: Session) -> datetime:
    """The time every process compares ``last_seen`` with: the server's clock on PostgreSQL."""
    if db.get_bind().dialect.name == "postgresql":
        now: datetime | None = db.scalar(select(func.now()))
        assert now is not None
        return now
    return utcnow()


@dataclass(frozen=True)
class Registered:
    """What :func:`register` found of the same name."""

    previous_alive: bool
    """A row of this name was fresh and named another host or pid: a process of the same name may still run (a
    misconfiguration, or a restart within the stale threshold; either way its games are marked)."""


def register(db: Session, name: str, host: str, pid: int, now: datetime, stale_seconds: float) -> Registered:
    """Upserts this process's row at its start (``started_at`` = ``last_seen`` = now)."""
    row = db.get(ServerInstance, name)
    if row is None:
        db.add(ServerInstance(name=name, host=host, pid=pid, started_at=now, last_seen=now))
        db.flush()
        return Registered(previous_alive=False)
    alive = _as_utc(row.last_seen) >= _as_utc(now) - timedelta(seconds=stale_seconds) and (row.host, row.pid) != (
        host,
        pid,
    )
    row.host, row.pid, row.started_at, row.last_seen = host, pid, now, now
    db.flush()
    return Registered(previous_alive=alive)


def beat(db: Session, name: str, host: str, pid: int, now: datetime) -> None:
    """Refreshes ``last_seen``; puts the row back if a peer deleted it (it took this process for dead)."""
    changed = rows_changed(db, update(ServerInstance).where(ServerInstance.name == name).values(last_seen=now))
    if not changed:
        db.add(ServerInstance(name=name, host=host, pid=pid, started_at=now, last_seen=now))
        db.flush()


def alive_instances(db: Session, now: datetime, stale_seconds: float) -> set[str]:
    cutoff = now - timedelta(seconds=stale_seconds)
    return set(db.scalars(select(ServerInstance.name).where(ServerInstance.last_seen >= cutoff)))


def mark_games_of(db: Session, names: Collection[str], now: datetime) -> int:
    """The ``playing`` games of these instances: ``interrupted`` (``server_stopped``). How many."""
    if not names:
        return 0
    return rows_changed(
        db,
        update(GameRecord)
        .where(GameRecord.status == GameStatus.PLAYING, GameRecord.server_instance.in_(sorted(names)))
        .values(status=GameStatus.INTERRUPTED, end_reason=EndReason.SERVER_STOPPED, ended_at=now),
    )


@dataclass(frozen=True)
class Swept:
    """Games marked ``interrupted`` at a process's start, by whose they were."""

    own: int = 0
    """Left playing by this instance's previous run."""
    dead: int = 0
    """Of other instances with a stale or no liveness row."""
    legacy: int = 0
    """Without an instance (stored before migration 0007); marked only when no other instance is alive."""

    @property
    def total(self) -> int:
        return self.own + self.dead + self.legacy


def sweep_at_start(db: Session, me: str, now: datetime, stale_seconds: float) -> Swept:
    """Every ``playing`` game no live process plays, as this process starts (before it plays one)."""
    own = mark_games_of(db, [me], now)
    others = alive_instances(db, now, stale_seconds) - {me}
    playing = GameRecord.status == GameStatus.PLAYING
    values = {"status": GameStatus.INTERRUPTED, "end_reason": EndReason.SERVER_STOPPED, "ended_at": now}
    dead = rows_changed(
        db,
        update(GameRecord)
        .where(playing, GameRecord.server_instance.is_not(None), GameRecord.server_instance.not_in([me, *others]))
        .values(**values),
    )
    legacy = 0
    if not others:
        legacy = rows_changed(
            db, update(GameRecord).where(playing, GameRecord.server_instance.is_(None)).values(**values)
        )
    return Swept(own=own, dead=dead, legacy=legacy)


def sweep_dead(db: Session, me: str, now: datetime, stale_seconds: float) -> dict[str, int]:
    """The periodic sweep of a running process: the games of instances whose row went stale, whose rows are then
    deleted (an instance that was only slow puts its row back with its next beat). Instance -> games marked."""
    cutoff = now - timedelta(seconds=stale_seconds)
    stale = ServerInstance.last_seen < cutoff
    names = list(db.scalars(select(ServerInstance.name).where(stale, ServerInstance.name != me)))
    if not names:
        return {}
    marked = {name: mark_games_of(db, [name], now) for name in names}
    # The same cutoff: a row that is stale now was stale when its games were read, so none is deleted unmarked.
    db.execute(delete(ServerInstance).where(stale, ServerInstance.name.in_(names)))
    return marked


def forget(db: Session, name: str, now: datetime) -> int:
    """A process stopping: whatever of its games still says ``playing`` is marked, and its row goes (so no peer
    counts it alive for the stale threshold). How many games were marked."""
    marked = mark_games_of(db, [name], now)
    db.execute(delete(ServerInstance).where(ServerInstance.name == name))
    return marked


def _as_utc(t: datetime) -> datetime:
    """SQLite hands back naive datetimes (stored in UTC): comparable with the aware ones of ``utcnow``."""
    return t if t.tzinfo is not None else t.replace(tzinfo=utcnow().tzinfo)
