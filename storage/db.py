"""Engines, sessions and migrations. SQLite gets WAL, a busy timeout and foreign keys on every connection.

A unit of work is one ``with maker.begin() as db:`` (the API's request dependency opens the same); the data
functions take that session and never commit.
"""

from __future__ import annotations

import contextlib
import fcntl
import sqlite3
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar, cast

from alembic import command
from alembic.config import Config
from sqlalchemy import Connection, CursorResult, Engine, Executable, create_engine, event, inspect, text
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session, sessionmaker

if TYPE_CHECKING:
    from sqlalchemy.engine.interfaces import DBAPIConnection
    from sqlalchemy.pool import ConnectionPoolEntry

MIGRATIONS = Path(__file__).parent / "migrations"
SQLITE_BUSY_TIMEOUT_MS = 10_000
"""How long a SQLite connection waits for another writer before failing (ms)."""


def make_engine(url: str) -> Engine:
    if url.startswith("sqlite"):
        engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": SQLITE_BUSY_TIMEOUT_MS / 1000})

        @event.listens_for(engine, "connect")
        def _sqlite_pragmas(dbapi_conn: DBAPIConnection, _record: ConnectionPoolEntry) -> None:
            cur = dbapi_conn.cursor()
            _wal(cur)
            cur.execute(f"PRAGMA busy_timeout={SQLITE_BUSY_TIMEOUT_MS}")
            cur.execute("PRAGMA synchronous=NORMAL")
            cur.execute("PRAGMA foreign_keys=ON")
            cur.execute(
                "PRAGMA secure_delete=ON"
            )  # a withdrawal's deleted rows are overwritten, not left in free pages
            cur.close()

        return engine
    return create_engine(url, pool_pre_ping=True, pool_size=10, max_overflow=20)


def _wal(cur: Any) -> None:
    """``PRAGMA journal_mode=WAL``, retried while another connection holds the file: on a new file, processes
    connecting at the same moment (servers started together) race for it, and SQLite answers that pragma with
    ``database is locked`` at once instead of waiting out the busy timeout. WAL stays set in the file after."""
    deadline = time.monotonic() + SQLITE_BUSY_TIMEOUT_MS / 1000
    while True:
        try:
            cur.execute("PRAGMA journal_mode=WAL")
            return
        except sqlite3.OperationalError as e:
            if "locked" not in str(e) or time.monotonic() > deadline:
                raise
            time.sleep(0.01)


def make_sessionmaker(engine: Engine) -> sessionmaker[Session]:
    return sessionmaker(engine, expire_on_commit=False)


def rows_changed(db: Session, statement: Executable) -> int:
    """Run an UPDATE or DELETE; how many rows it matched.

    ``Session.execute`` hands back a ``CursorResult`` for such statements but is typed as returning a plain
    ``Result``, which has no ``rowcount``: the cast says what the call returns.
    """
    return cast("CursorResult[Any]", db.execute(statement)).rowcount


M = TypeVar("M")


def key_length(model: type[object]) -> int | None:
    """How many characters the primary key of ``model`` holds (None: not a bounded text key)."""
    return getattr(inspect(model).primary_key[0].type, "length", None)


def get_row(db: Session, model: type[M], key: str) -> M | None:
    """The row with this primary key; None, without a query, for a key longer than its column holds."""
    length = key_length(model)
    if length is not None and len(key) > length:
        return None
    return db.get(model, key)


def ping(db: Session) -> None:
    """Raises unless the database answers."""
    db.execute(text("SELECT 1"))


def alembic_config(engine: Engine | None = None) -> Config:
    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS))
    if engine is not None:
        cfg.set_main_option("sqlalchemy.url", engine.url.render_as_string(hide_password=False).replace("%", "%%"))
    return cfg


def upgrade(engine: Engine, revision: str = "head") -> None:
    """Applies the migrations up to ``revision`` (on start, and in the tests), one process at a time: several
    servers starting at once on an empty database would otherwise all create the tables (:func:`migration_lock`)."""
    cfg = alembic_config(engine)
    with migration_lock(engine) as conn:
        cfg.attributes["connection"] = conn
        command.upgrade(cfg, revision)


def downgrade(engine: Engine, revision: str) -> None:
    cfg = alembic_config(engine)
    with migration_lock(engine) as conn:
        cfg.attributes["connection"] = conn
        command.downgrade(cfg, revision)


MIGRATION_LOCK_KEY = 0x64656D6F_73686170
"""PostgreSQL advisory lock key of the migrations ("demoshap" in ASCII): one constant for every process."""


@contextmanager
def migration_lock(engine: Engine) -> Iterator[Connection]:
    """A transaction that holds the database's migration lock: the migrations run in it (env.py uses this
    connection), so a second process waits, then finds the schema at head and does nothing.

    PostgreSQL: a transaction-level advisory lock, released by the commit that also makes the new schema visible
    (PostgreSQL's DDL is transactional). SQLite: an exclusive ``flock`` on ``<database file>.migrate-lock`` beside
    the file (Python's sqlite3 opens no transaction before DDL, so no SQLite lock would span the upgrade); an in-memory
    database is one process's own.
    """
    database = engine.url.database
    lock_path = (
        Path(database + ".migrate-lock")
        if engine.dialect.name == "sqlite" and database not in (None, "", ":memory:")
        else None
    )
    with contextlib.ExitStack() as stack:
        if lock_path is not None:
            f = stack.enter_context(open(lock_path, "a+b"))
            fcntl.flock(f.fileno(), fcntl.LOCK_EX)  # released when the file closes (or the process dies)
        with engine.begin() as conn:
            if engine.dialect.name == "postgresql":
                conn.execute(text("SELECT pg_advisory_xact_lock(:key)"), {"key": MIGRATION_LOCK_KEY})
            yield conn


class DatabaseUnreachable(RuntimeError):
    """The database named by a URL does not answer; the message is one line naming its host (never the password)."""


def check_reachable(engine: Engine) -> None:
    """Connects once and raises :class:`DatabaseUnreachable` if that fails, so a server started with a wrong URL
    exits with one clear line instead of a traceback from deep inside its startup."""
    try:
        with engine.connect() as conn:
            conn.execute(text("SELECT 1"))
    except OperationalError as e:
        url = engine.url
        where = f"{url.host}:{url.port or 'default port'}/{url.database}" if url.host else str(url.database)
        reason = str(e.orig or e).strip().splitlines()[0]
        raise DatabaseUnreachable(f"cannot reach the {url.get_backend_name()} database at {where}: {reason}") from None
