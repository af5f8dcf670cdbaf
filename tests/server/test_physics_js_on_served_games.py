"""Games played through a real ``demoshape serve`` by the bot (the real protocol, the live ticker, the writer)
replay bit for bit in ``web/physics.js``: the states the server stored, read from its SQLite file."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator

import pytest
from sqlalchemy import select

from demoshape.storage.db import make_engine, make_sessionmaker
from demoshape.storage.models import EpisodeRecord, GameRecord
from tests.support.live import LiveServer
from tests.web.node_physics import NodePhysics
from tests.web.test_physics_bitexact import divergences


@pytest.fixture(scope="module")
def node() -> Iterator[NodePhysics]:
    n = NodePhysics()
    yield n
    n.close()


def test_games_stored_by_a_live_server_replay_bit_for_bit(
    node: NodePhysics, tmp_path_factory: pytest.TempPathFactory
) -> None:
    server = LiveServer(tmp_path_factory.mktemp("served")).start()
    try:
        for skill in ("0.3", "0.9"):
            done = subprocess.run(
                [sys.executable, "-m", "demoshape.cli", "bot", "--server", server.url, "--games", "6",
                 "--concurrency", "6", "--skill", skill, "--seed", skill[-1], "--max-ticks", "2000", "--json"],
                capture_output=True, text=True, timeout=300, check=False,
            )  # fmt: skip
            assert done.returncode == 0, done.stderr
    finally:
        server.stop()
    engine = make_engine(server.database)
    states = 0
    with make_sessionmaker(engine)() as db:
        games = db.scalars(select(GameRecord).order_by(GameRecord.id)).all()
        assert len(games) == 12
        for g in games:
            episodes = list(
                db.scalars(select(EpisodeRecord).where(EpisodeRecord.game_id == g.id).order_by(EpisodeRecord.index))
            )
            answer = node.run(dict(g.physics), [e.window_middle for e in episodes], list(g.flap_ticks), g.n_ticks)
            assert divergences(episodes, answer) == [], g.id
            states += sum(e.length for e in episodes)
    engine.dispose()
    print(f"\n{states} states of {len(games)} served games compared bit for bit")
    assert states > 2000
