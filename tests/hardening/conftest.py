"""Fixtures of the hardening tests: live servers on each backend, filled with a little data."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import dumps, from_game
from tests.support.live import LiveServer


def fill(server: LiveServer) -> None:
    """Two imported demonstrator games (players ann and bob), so that reads find something."""
    text = dumps(
        from_game(play(11, 12, max_ticks=1500), "game-ann", "ann", "human")
        + from_game(play(15, 16, max_ticks=1500), "game-bob", "bob", "bot")
    )
    with server.client() as c:
        r = c.post("/api/demonstrations/import", content=text, headers=server.researcher())
        assert r.status_code == 201, r.text


@pytest.fixture(scope="module", params=["sqlite", "postgresql"])
def live(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """A live server per module and backend, with two imported games."""
    database = request.getfixturevalue("postgres").new_database() if request.param == "postgresql" else None
    server = LiveServer(tmp_path_factory.mktemp(f"live-{request.param}"), database=database).start()
    try:
        fill(server)
        yield server
    finally:
        server.stop()
