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


E2E = ("tests/server/", "tests/jobs/", "tests/hardening/", "tests/browser/", "tests/dashboard/")
"""Folders whose tests start real processes (``demoshape serve``, Dask, Chromium, pip): every test in them is
``e2e``. The fast loop, ``scripts/test -m "not e2e"``, runs the rest: the domain, storage, the layers and the app
in this process (``tests/api``)."""
E2E_FILES = ("tests/core/test_long_run.py",)
"""Slow tests outside those folders (the long learning runs: about a minute)."""


FAST_LOOP = "not e2e"


def pytest_ignore_collect(collection_path: Path, config: pytest.Config) -> bool | None:
    """With exactly ``-m "not e2e"`` the e2e folders are not even imported: their modules and fixtures pull in
    schemathesis, Hypothesis strategies, Playwright and the live-server helpers, about a third of the fast loop's
    time. Any other ``-m`` collects them and deselects by mark as usual."""
    if " ".join(config.option.markexpr.split()) != FAST_LOOP:
        return None
    try:
        where = collection_path.relative_to(config.rootpath).as_posix() + "/"
    except ValueError:
        return None
    return True if where.startswith(E2E) else None


@pytest.hookimpl(tryfirst=True)  # before ``-m`` deselects: the marks must be on the items by then
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Marks the e2e tests by where they live, then puts the browser tests last: pytest-playwright's sync API
    keeps an event loop running in the main thread for the rest of the session, and the protocol tests that follow
    would find ``asyncio.run`` refused."""
    root = config.rootpath
    for item in items:
        where = item.path.relative_to(root).as_posix()
        if where.startswith(E2E) or where in E2E_FILES:
            item.add_marker(pytest.mark.e2e)
    items.sort(key=lambda item: "playwright" in getattr(item, "fixturenames", ()))
