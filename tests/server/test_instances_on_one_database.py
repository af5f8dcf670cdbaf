"""Two real ``demoshape serve`` processes on one real PostgreSQL: restarting one leaves the other's live games
alone (they stay ``playing`` and go on storing episodes), and once a process is killed (SIGKILL) and stays dead
past the stale threshold, the survivor marks its games ``interrupted`` (``docs/operations.md``, "Several
processes"). The threshold is shortened to 3 s so the test waits seconds, not the default half minute."""

from __future__ import annotations

import asyncio
import time
from pathlib import Path
from typing import Any

from sqlalchemy import select
from websockets.asyncio.client import ClientConnection

from demoshape import protocol
from demoshape.core.demonstrator import Demonstrator, Skill, View
from demoshape.core.flappy import Physics
from demoshape.storage.db import make_engine, make_sessionmaker
from demoshape.storage.models import EpisodeRecord, GameRecord
from demoshape.tools.play_client import connect, recv, recv_type
from tests.support.live import LiveServer
from tests.support.postgres import Cluster

STALE = 3.0
LIVENESS = {"DEMOSHAPE_INSTANCE_HEARTBEAT_SECONDS": "0.5", "DEMOSHAPE_INSTANCE_STALE_SECONDS": str(STALE)}


class Player:
    """One socket, one game at a time: started and paused at once (a paused game never crashes, so it is still
    live whenever the test looks), then resumed until an episode of it is acknowledged, and paused again."""

    def __init__(self, url: str, seed: int) -> None:
        self.url = url
        self.seed = seed
        self.ws: ClientConnection | None = None
        self.physics = Physics()
        self.game_id = ""
        self.live = False
        self.stored: list[str] = []

    async def open(self) -> None:
        self.ws = await connect(self.url, open_timeout=30)
        self.physics = Physics.from_dict((await recv(self.ws, 30))["physics"])

    async def start_paused(self) -> str:
        assert self.ws is not None
        await self.ws.send(protocol.START)
        self.game_id = (await recv_type(self.ws, "game", 30))["game_id"]
        self.live = True
        await self.ws.send(protocol.PAUSE)
        await self._until("paused")
        return self.game_id

    async def play_until_stored(self) -> None:
        """Resumes; plays until one more episode is acknowledged; pauses again (unless the bird crashed)."""
        assert self.ws is not None
        player = Demonstrator(self.seed, Skill(1.0, 0.0), self.physics)
        before = len(self.stored)
        await self.ws.send(protocol.RESUME)
        while len(self.stored) == before:
            msg = await self._next()
            playing = msg["type"] == "state" and self.live and "over" not in msg
            if playing and player.decide(View(y=msg["y"], v=msg["v"], window_middle=msg["m"], tube=msg["k"])):
                await self.ws.send(protocol.FLAP)
        if self.live:
            await self.ws.send(protocol.PAUSE)
            await self._until("paused")

    async def _until(self, kind: str) -> None:
        while (await self._next())["type"] != kind and self.live:
            pass

    async def _next(self) -> dict[str, Any]:
        assert self.ws is not None
        msg = await recv(self.ws, 30)
        if msg["type"] == "stored":
            self.stored.append(msg["episode_id"])
        elif msg["type"] == "over":
            self.live = False
        return msg


def _read(database: str) -> tuple[dict[str, tuple[str, str | None, str | None]], set[str]]:
    """Each game's (status, end reason, instance), and the stored episode ids."""
    engine = make_engine(database)
    try:
        with make_sessionmaker(engine)() as db:
            games = {
                g: (st, why, inst)
                for g, st, why, inst in db.execute(
                    select(GameRecord.id, GameRecord.status, GameRecord.end_reason, GameRecord.server_instance)
                )
            }
            episodes = {
                protocol.episode_id(g, i) for g, i in db.execute(select(EpisodeRecord.game_id, EpisodeRecord.index))
            }
    finally:
        engine.dispose()
    return games, episodes


def test_a_restart_leaves_a_peers_games_playing_and_a_dead_peers_games_are_marked(
    tmp_path: Path, postgres: Cluster
) -> None:
    database = postgres.new_database()
    a = LiveServer(tmp_path / "a", database=database, env={"DEMOSHAPE_INSTANCE": "a", **LIVENESS})
    b = LiveServer(tmp_path / "b", database=database, env={"DEMOSHAPE_INSTANCE": "b", **LIVENESS})
    a.start()
    b.start()
    try:
        asyncio.run(_scenario(a, b, database))
    finally:
        a.stop()
        b.stop()


async def _scenario(a: LiveServer, b: LiveServer, database: str) -> None:
    players = [Player(a.play_url(a.session(f"a{i}", "bot")), seed=i) for i in range(3)]
    for p in players:
        await p.open()
    on_a = [await p.start_paused() for p in players]

    await asyncio.to_thread(b.stop)  # SIGTERM: B ends its own games and stops
    await asyncio.to_thread(b.start)  # B's start-up marks the games no live process plays: none of A's
    await asyncio.sleep(2 * STALE + 1)  # and so does B's periodic sweep, once it runs
    games, _ = _read(database)
    assert [games[g] for g in on_a] == [("playing", None, "a")] * len(on_a)

    for p in players:  # A's games go on, and their episodes are stored
        await p.play_until_stored()
    games, episodes = _read(database)
    for p in players:
        assert p.stored and set(p.stored) <= episodes
        if p.live:
            assert games[p.game_id][0] == "playing"
        else:  # the bird crashed: a new game, paused, for the kill below
            await p.start_paused()

    on_b = Player(b.play_url(b.session("b0", "bot")), seed=9)
    await on_b.open()
    await on_b.start_paused()
    live_on_a = [p.game_id for p in players]
    games, _ = _read(database)
    assert {games[g][0] for g in [*live_on_a, on_b.game_id]} == {"playing"}

    await asyncio.to_thread(a.kill)  # SIGKILL: no shutdown, its games stay `playing`...
    deadline = time.monotonic() + STALE + 60
    while True:  # ... until B finds A stale
        games, _ = _read(database)
        if all(games[g][0] != "playing" for g in live_on_a):
            break
        assert time.monotonic() < deadline, [games[g] for g in live_on_a]
        await asyncio.sleep(0.2)
    assert [games[g] for g in live_on_a] == [("interrupted", "server_stopped", "a")] * len(live_on_a)
    assert games[on_b.game_id] == ("playing", None, "b")  # B never marks its own
    await on_b.play_until_stored()  # and plays on
    assert on_b.ws is not None
    await on_b.ws.close()
