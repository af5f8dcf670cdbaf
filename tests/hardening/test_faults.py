"""Faults: the server SIGKILLed during live games (again and again), and PostgreSQL stopped under running games.

After each kill and restart: every episode a client was told is stored is in the database and equals what the
client saw, games that were live are ``interrupted``, no row is half-written (every per-tick array has the
episode's length, every episode its game), every game replays bit for bit, and the database passes its own
integrity check. With PostgreSQL stopped: the games in flight end with ``storage_unavailable`` and ``over``
``storage_error``, health says 503, new sockets are refused with 1013; once it is back, health says 200 by itself,
new games are stored, and nothing in the database is wrong.
"""

from __future__ import annotations

import asyncio
import random
import shutil
import time
from pathlib import Path
from typing import Any

import httpx
import pytest
from sqlalchemy import text

from demoshape import protocol
from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.storage import data
from demoshape.storage.db import make_engine, make_sessionmaker
from demoshape.storage.models import EpisodeRecord
from demoshape.tools.loadbots import Tally, run_load
from demoshape.tools.play_client import open_raw
from demoshape.tools.verify import verify_database
from tests.support.live import LiveServer
from tests.support.postgres import Cluster

KILLS = 3


def _consistent(database: str) -> dict[str, int]:
    """Integrity of the whole database: the backend's own check, no orphans, no half-written episode, replay."""
    engine = make_engine(database)
    try:
        with engine.connect() as conn:
            if database.startswith("sqlite"):
                assert conn.execute(text("PRAGMA integrity_check")).scalar() == "ok"
                assert conn.execute(text("PRAGMA foreign_key_check")).all() == []
            orphans = conn.execute(
                text("SELECT count(*) FROM episodes e LEFT JOIN games g ON e.game_id = g.id WHERE g.id IS NULL")
            ).scalar()
            assert orphans == 0
            orphan_games = conn.execute(
                text("SELECT count(*) FROM games g LEFT JOIN players p ON g.player_id = p.id WHERE p.id IS NULL")
            ).scalar()
            assert orphan_games == 0
        with make_sessionmaker(engine)() as db:
            episodes = 0
            for e in db.query(EpisodeRecord).yield_per(500):
                episodes += 1
                for name in TRAJECTORY_FIELDS:
                    assert len(data.unpack(name, getattr(e, name))) == e.length, (e.game_id, e.index, name)
            checks = verify_database(db)
            assert [c for c in checks if not c.ok] == []
            statuses: dict[str, int] = dict(
                db.execute(text("SELECT status, count(*) FROM games GROUP BY status")).all()
            )
    finally:
        engine.dispose()
    assert "playing" not in statuses, statuses
    return {"episodes": episodes, "games": len(checks), **statuses}


async def _play_then_kill(live: LiveServer, bots: int, seconds: float, kill_after: float) -> Tally:
    load = asyncio.ensure_future(run_load(live.url, bots, seconds, 0.0, 0.0, ramp=0.5))
    await asyncio.sleep(kill_after)
    await asyncio.to_thread(live.kill)
    result = await load
    return result["good"]


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_repeated_sigkill_loses_no_acknowledged_episode(
    tmp_path: Path, backend: str, request: pytest.FixtureRequest
) -> None:
    database = (
        request.getfixturevalue("postgres").new_database()
        if backend == "postgresql"
        else f"sqlite:///{tmp_path / 'demoshape.sqlite3'}"
    )
    live = LiveServer(tmp_path, database=database, env={"DEMOSHAPE_TICK_RATE": "120"})
    rng = random.Random(6)
    acked: set[str] = set()
    for _ in range(KILLS):
        live.start()
        tally = asyncio.run(_play_then_kill(live, 16, 30.0, rng.uniform(2.0, 4.0)))
        assert tally.acked, "no episode was acknowledged before the kill"
        acked |= tally.acked
    live.start()
    try:
        with live.client() as c:
            for eid in sorted(acked)[:: max(1, len(acked) // 40)]:  # a sample over HTTP; all of them below
                assert c.get(f"/api/demonstrations/{eid}", headers=live.researcher()).json()["episode_id"] == eid
    finally:
        live.stop()
    engine = make_engine(database)
    with make_sessionmaker(engine)() as db:
        stored = {data.episode_id(g, i) for g, i in db.query(EpisodeRecord.game_id, EpisodeRecord.index)}
    engine.dispose()
    assert acked <= stored, f"{len(acked - stored)} acknowledged episodes were lost"
    summary = _consistent(database)
    assert summary.get("interrupted", 0) >= 16  # the games live at each kill
    print(f"{backend}: {KILLS} kills, {len(acked)} acknowledged episodes, database {summary}")


class StoppableCluster(Cluster):
    """The throwaway cluster, stopped and started again in place (same data, same port)."""

    def pause(self) -> None:
        self._run(str(self.bindir / "pg_ctl"), "-D", str(self.data), "-m", "fast", "-w", "stop")

    def resume(self) -> None:
        opts = (
            f"-c listen_addresses=127.0.0.1 -p {self.port} -c unix_socket_directories='' -c fsync=off "
            "-c max_connections=200"
        )
        self._run(
            str(self.bindir / "pg_ctl"), "-D", str(self.data), "-w", "-l", str(self.root / "log"), "-o", opts, "start"
        )

    def remove(self) -> None:
        try:
            self.stop()
        finally:
            shutil.rmtree(self.root, ignore_errors=True)


class Player:
    """A client that plays a game and remembers every message."""

    def __init__(self) -> None:
        self.messages: list[dict[str, Any]] = []
        self.sock: Any = None

    def on_text(self, raw: bytes) -> None:
        msg = protocol.parse(raw)
        self.messages.append(msg)
        if msg["type"] == "state" and "over" not in msg and msg["y"] < msg["m"] - 4 and msg["v"] < 0:
            self.sock.send_text(protocol.FLAP)

    def of(self, kind: str) -> list[dict[str, Any]]:
        return [m for m in self.messages if m["type"] == kind]


async def _start_players(url: str, n: int) -> list[Player]:
    players = []
    for _ in range(n):
        p = Player()
        p.sock = await open_raw(url, p.on_text)
        p.sock.send_text(protocol.START)
        players.append(p)
    return players


def test_postgresql_outage_ends_games_clearly_and_service_returns(tmp_path: Path) -> None:
    cluster = StoppableCluster()
    cluster.start()
    try:
        database = cluster.new_database()
        live = LiveServer(tmp_path, database=database, env={"DEMOSHAPE_TICK_RATE": "120"}).start()
        try:
            _outage(live, cluster)
        finally:
            live.stop()
        summary = _consistent(database)
        print(f"after the outage: {summary}")
    finally:
        cluster.remove()


def _outage(live: LiveServer, cluster: StoppableCluster) -> None:
    session = live.session("steady")
    url = live.play_url(session)
    health = lambda: httpx.get(f"{live.url}/api/health", timeout=10).status_code  # noqa: E731

    async def main() -> None:
        players = await _start_players(url, 8)
        await asyncio.sleep(1.5)
        assert all(p.of("stored") for p in players), "every game stored episodes before the outage"
        await asyncio.to_thread(cluster.pause)
        t0 = time.monotonic()
        codes = []
        while time.monotonic() - t0 < 15 and not all(p.of("over") for p in players):
            codes.append(await asyncio.to_thread(health))
            await asyncio.sleep(0.2)
        assert 503 in codes
        for p in players:
            over = p.of("over")
            assert over, "a game in flight did not end during the outage"
            if over[0]["reason"] == "storage_error":
                errors = [m["error"]["code"] for m in p.of("error")]
                assert "storage_unavailable" in errors
        assert any(p.of("over")[0]["reason"] == "storage_error" for p in players)
        r = await asyncio.to_thread(httpx.post, f"{live.url}/api/sessions", json={"player": "x"}, timeout=10)
        assert r.status_code == 503 and r.json()["error"]["code"] == "database_unavailable"
        # a socket of a session the server has not seen yet needs the database: refused with 1013
        fresh = await open_raw(f"{live.ws_url}?session=s&token=not-cached", lambda _: None)
        assert await asyncio.wait_for(fresh.closed, 10) == 1013
        fresh.abort()
        for p in players:
            p.sock.abort()

        await asyncio.to_thread(cluster.resume)
        t1 = time.monotonic()
        while await asyncio.to_thread(health) != 200:
            assert time.monotonic() - t1 < 20, "health did not come back by itself"
            await asyncio.sleep(0.2)
        again = await _start_players(url, 2)
        await asyncio.sleep(2.0)
        for p in again:
            assert p.of("game") and p.of("stored"), "a new game after the outage was not stored"
            p.sock.send_text('{"type":"end"}')
        await asyncio.sleep(0.5)
        for p in again:
            p.sock.abort()

    asyncio.run(main())
