"""Fixtures shared by the server and storage tests."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.support.postgres import Cluster, find_bin


@pytest.fixture(scope="session")
def postgres() -> Iterator[Cluster]:
    """One throwaway PostgreSQL cluster for the whole run; each test makes its own database in it."""
    if find_bin() is None:
        pytest.fail("PostgreSQL is not installed: run scripts/test, which installs Debian's postgresql")
    cluster = Cluster()
    cluster.start()
    try:
        yield cluster
    finally:
        cluster.stop()


@pytest.fixture(params=["sqlite", "postgresql"])
def database_url(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """An empty database on each backend."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'test.sqlite3'}"
    return request.getfixturevalue("postgres").new_database()


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Browser tests last: pytest-playwright's sync API keeps an event loop running in the main thread for the
    rest of the session, and the protocol tests that follow would find ``asyncio.run`` refused."""
    items.sort(key=lambda item: "playwright" in getattr(item, "fixturenames", ()))
