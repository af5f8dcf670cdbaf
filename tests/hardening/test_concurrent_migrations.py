"""Three processes migrating one empty database at the same moment (several servers started together): all come
up and the schema is at head, on a real PostgreSQL and a real SQLite file. Without ``storage.db.migration_lock``
the losers fail with a duplicate table or version row; and on a new SQLite file, without ``storage.db._wal``'s
retries, with ``database is locked`` as the first connections race to set WAL mode.

Each process loads the migration scripts first, says so and waits for a go on its stdin, so the three connect and
upgrade within a millisecond of each other; several rounds make the races all but certain."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from alembic.script import ScriptDirectory

from demoshape.storage.db import alembic_config, make_engine
from demoshape.storage.models import Base
from tests.support.postgres import Cluster

PROCESSES = 3
ROUNDS = 4
MIGRATE = """
import sys
from alembic.script import ScriptDirectory
from demoshape.storage.db import alembic_config, make_engine, upgrade
engine = make_engine(sys.argv[1])
list(ScriptDirectory.from_config(alembic_config(engine)).walk_revisions())
print("ready", flush=True)
sys.stdin.readline()
with engine.connect():  # outside the migration lock, as a worker or tool may: on a new SQLite file, all three
    pass  # race to set WAL mode
upgrade(engine)
"""
HEAD = ScriptDirectory.from_config(alembic_config()).get_current_head()


def _migrate_at_once(url: str) -> None:
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", MIGRATE, url],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(PROCESSES)
    ]
    for p in procs:
        assert p.stdout is not None and p.stdout.readline() == "ready\n", p.communicate(timeout=60)
    for p in procs:  # go: the three upgrades start within a millisecond
        assert p.stdin is not None
        p.stdin.write("go\n")
        p.stdin.flush()
    errors = [p.communicate(timeout=300)[1] for p in procs]
    failures = [next((line for line in reversed(e.splitlines()) if "Error" in line), e[-300:]) for e in errors if e]
    assert [p.returncode for p in procs] == [0] * PROCESSES, failures
    engine = make_engine(url)
    try:
        with engine.connect() as conn:
            assert MigrationContext.configure(conn).get_current_revision() == HEAD
            assert compare_metadata(MigrationContext.configure(conn, opts={"compare_type": True}), Base.metadata) == []
    finally:
        engine.dispose()


@pytest.mark.parametrize("round_", range(ROUNDS))
def test_three_processes_migrate_an_empty_postgresql_at_once(postgres: Cluster, round_: int) -> None:
    _migrate_at_once(postgres.new_database())


@pytest.mark.parametrize("round_", range(ROUNDS))
def test_three_processes_migrate_an_empty_sqlite_file_at_once(tmp_path: Path, round_: int) -> None:
    _migrate_at_once(f"sqlite:///{tmp_path / 'fresh.sqlite3'}")
