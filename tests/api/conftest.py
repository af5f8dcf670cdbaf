"""The app in this process: ``create_app(Settings(...))`` under Starlette's ``TestClient``, on a real SQLite file.

No server process, no port: the REST routes and the play socket answer through the ASGI interface, so these tests
check exact JSON in milliseconds (the live-server suites, marked ``e2e``, check the same surface over TCP).
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from starlette.exceptions import StarletteDeprecationWarning

from demoshape.server.app import create_app
from demoshape.server.settings import Settings

with warnings.catch_warnings():
    # Starlette asks for httpx2 and warns (an error under our filterwarnings) when its TestClient runs on httpx;
    # the project depends on httpx, and the client's behaviour is the same.
    warnings.simplefilter("ignore", StarletteDeprecationWarning)
    from starlette.testclient import TestClient

RESEARCHER = "researcher-token-for-the-in-process-tests"
AUTH = {"Authorization": f"Bearer {RESEARCHER}"}
TICK_RATE = 60.0
"""Slow enough that the test's player answers each state before the next tick, even on a loaded machine."""


def settings(data_dir: Path, **changes: Any) -> Settings:
    """The app's settings for a test: SQLite in ``data_dir``, a known researcher token, no job worker."""
    base: dict[str, Any] = {
        "data_dir": data_dir,
        "researcher_token": RESEARCHER,
        "embedded_worker": False,
        "tick_rate": TICK_RATE,
        "sessions_per_minute": 1000,
    }
    return Settings(**(base | changes))


def open_client(data_dir: Path, **changes: Any) -> TestClient:
    """A client whose ``with`` block runs the app's lifespan (migrations, the ticker, the writer)."""
    return TestClient(create_app(settings(data_dir, **changes)))


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    """One app per test module, with its own database."""
    with open_client(tmp_path_factory.mktemp("app")) as c:
        yield c


def new_session(client: TestClient, player: str = "tester", source: str = "human") -> dict[str, Any]:
    r = client.post("/api/sessions", json={"player": player, "source": source})
    assert r.status_code == 201, r.text
    return r.json()


def play_path(session: dict[str, Any]) -> str:
    return f"/api/play?v=2&session={session['session_id']}&token={session['token']}"


def error(code: str, message: str, **extra: Any) -> dict[str, Any]:
    """The body of every REST error (``docs/server.md``)."""
    return {"error": {"code": code, "message": message, **extra}}


def socket_error(code: str, message: str) -> dict[str, Any]:
    """An ``error`` frame of the play socket (``docs/protocol.md``)."""
    return {"type": "error", "error": {"code": code, "message": message}}
