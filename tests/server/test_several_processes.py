"""Two real ``demoshape serve`` processes on one real PostgreSQL behind a real HAProxy (``demoshape.tools.proxy``):
games through the proxy land on both and are all stored, a token made on one opens sockets on the other, a
process killed mid-play loses nothing acknowledged (its players reconnect through the proxy to the other), and
two embedded job workers run each queued job exactly once.

A little over 350 lines: the protocol client that plays, pauses, is cut and reconnects lives here with the tests
that need it (the shared clients in demoshape.tools are being rewritten for protocol v2)."""

from __future__ import annotations

import asyncio
import json
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import pytest
from sqlalchemy import select
from websockets.exceptions import ConnectionClosed

from demoshape import protocol
from demoshape.core.demonstrator import Demonstrator, Skill, View
from demoshape.core.flappy import Physics
from demoshape.storage.db import make_engine, make_sessionmaker
from demoshape.storage.models import EpisodeRecord, GameRecord, Job
from demoshape.tools.devserver import free_port
from demoshape.tools.play_client import connect, play_url, recv, recv_type
from demoshape.tools.proxy import COMPOSE, Backend, Proxy
from tests.support.live import LiveServer
from tests.support.postgres import Cluster

ROOT = Path(__file__).resolve().parents[2]
FINISHED = ("over", "ended")
"""Game statuses of a game that ended on a live server (crashed; ended by the player)."""


@dataclass
class Stack:
    servers: dict[str, LiveServer]
    proxy: Proxy
    database: str
    token: str

    def session(self, player: str) -> dict[str, Any]:
        r = httpx.post(f"{self.proxy.url}/api/sessions", json={"player": player, "source": "bot"}, timeout=30)
        assert r.status_code == 201, r.text
        return dict(r.json())


def _stack(tmp_path: Path, postgres: Cluster, env: dict[str, str]) -> Stack:
    database = postgres.new_database()
    first = LiveServer(tmp_path / "a", database=database, env={"DEMOSHAPE_INSTANCE": "a", **env})
    second = LiveServer(tmp_path / "b", database=database, env={"DEMOSHAPE_INSTANCE": "b", **env})
    second.token = first.token  # one researcher token for the deployment
    second.env["DEMOSHAPE_RESEARCHER_TOKEN"] = first.token
    servers = {"a": first, "b": second}
    backends = [Backend(name, f"127.0.0.1:{s.port}") for name, s in servers.items()]
    proxy = Proxy(tmp_path, free_port(), free_port(), backends)
    try:
        first.start()
        second.start()
        proxy.start()
    except BaseException:
        proxy.stop()
        first.stop()
        second.stop()
        raise
    return Stack(servers, proxy, database, first.token)


@pytest.fixture
def stack(tmp_path: Path, postgres: Cluster) -> Iterator[Stack]:
    s = _stack(tmp_path, postgres, {})
    yield s
    s.proxy.stop()
    for server in s.servers.values():
        server.stop()


@dataclass
class Played:
    """What one player saw of one game."""

    game_id: str = ""
    finished: list[str] = field(default_factory=list)
    stored: list[str] = field(default_factory=list)
    reason: str | None = None
    """The ``over`` reason; None when the socket closed under the game."""


@dataclass
class Hold:
    """Every player pauses its first game at once and resumes when ``go`` is set: while all are held, each
    process's health counts exactly the games it serves."""

    players: int
    held: int = 0
    all_held: asyncio.Event = field(default_factory=asyncio.Event)
    go: asyncio.Event = field(default_factory=asyncio.Event)

    async def arrive(self) -> None:
        self.held += 1
        if self.held == self.players:
            self.all_held.set()
        await self.go.wait()


@dataclass
class Player:
    """Game after game on one socket until ``stop`` (the demonstrator, at 300 ticks/s on a loaded machine, often
    crashes: a crash just starts the next game); then the game in play is ended and its acknowledgements awaited."""

    url: str
    seed: int
    games: list[Played] = field(default_factory=list)
    closed: bool = False
    """The socket closed under a game (its process died)."""

    def acknowledged(self) -> set[str]:
        return {e for g in self.games for e in g.stored}

    async def play(self, stop: asyncio.Event, hold: Hold | None = None, retry_for: float = 0.0) -> None:
        give_up = time.monotonic() + retry_for
        while True:
            try:
                ws = await connect(self.url, open_timeout=10)
                hello = await recv(ws, 10)
                break
            except (OSError, ConnectionClosed, TimeoutError):
                if time.monotonic() > give_up:
                    raise
                await asyncio.sleep(0.2)
        physics = Physics.from_dict(hello["physics"])
        try:
            while True:
                await ws.send(protocol.START)
                g = Played(game_id=(await recv_type(ws, "game"))["game_id"])
                self.games.append(g)
                player = Demonstrator(self.seed * 1000 + len(self.games), Skill(1.0, 0.0), physics)
                await self._one(ws, g, player, stop, hold)
                hold = None
                if stop.is_set():
                    return
        except ConnectionClosed:
            self.closed = True  # the game in play keeps reason None
        finally:
            await ws.close()

    async def _one(self, ws: Any, g: Played, player: Demonstrator, stop: asyncio.Event, hold: Hold | None) -> None:
        waiting = False  # for `paused` or `over`: states ticked before the server read our message
        while True:
            msg = await recv(ws, 30)
            kind = msg["type"]
            if kind == "state":
                if msg.get("ep") is not None:
                    g.finished.append(protocol.episode_id(g.game_id, msg["ep"][0]))
                if "over" in msg or waiting:
                    continue
                if hold is not None:  # paused at once, the held game cannot crash
                    await ws.send(protocol.PAUSE)
                    waiting = True
                elif stop.is_set():
                    await ws.send(protocol.END)
                    waiting = True
                elif player.decide(View(y=msg["y"], v=msg["v"], window_middle=msg["m"], tube=msg["k"])):
                    await ws.send(protocol.FLAP)
            elif kind == "stored":
                g.stored.append(msg["episode_id"])
            elif kind == "paused" and hold is not None:
                await hold.arrive()
                await ws.send(protocol.RESUME)
                hold, waiting = None, False
            elif kind == "over":
                g.reason = msg["reason"]
                cut = protocol.episode_id(g.game_id, msg["episodes"] - 1)
                if msg["episodes"] and cut not in g.finished:
                    g.finished.append(cut)
                while set(g.finished) - set(g.stored):
                    msg = await recv(ws, 10)
                    if msg["type"] == "stored":
                        g.stored.append(msg["episode_id"])
                return


def _stored_ids(database: str) -> tuple[set[str], dict[str, str]]:
    """Episode ids in the database, and each game's status."""
    engine = make_engine(database)
    try:
        with make_sessionmaker(engine)() as db:
            episodes = {
                protocol.episode_id(g, i) for g, i in db.execute(select(EpisodeRecord.game_id, EpisodeRecord.index))
            }
            games = {g: st for g, st in db.execute(select(GameRecord.id, GameRecord.status))}
    finally:
        engine.dispose()
    return episodes, games


def _live_games(server: LiveServer) -> int:
    return int(server.get("/api/health")["live_games"])


def _verify(database: str) -> None:
    exe = Path(sys.executable).with_name("demoshape")
    out = subprocess.run([str(exe), "verify", "--database", database, "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert json.loads(out.stdout.strip().splitlines()[-1])["failed"] == []


def test_the_compose_proxy_config_is_the_tools_render() -> None:
    assert (ROOT / "deploy" / "haproxy.cfg").read_text() == COMPOSE


def test_games_through_the_proxy_land_on_both_processes_and_a_token_opens_sockets_on_either(stack: Stack) -> None:
    a, b = stack.servers["a"], stack.servers["b"]
    seen = {httpx.get(f"{stack.proxy.url}/api/health", timeout=10).json()["instance"] for _ in range(6)}
    assert seen == {"a", "b"}
    health = a.get("/api/health")
    assert (health["instance"], health["pid"]) == ("a", a.proc.pid if a.proc else None)

    async def cross() -> Player:  # a session made on one process opens a socket on the other
        p = Player(b.play_url(a.session("crossing")), seed=1)
        stop = asyncio.Event()
        task = asyncio.create_task(p.play(stop))
        while not p.acknowledged():
            await asyncio.sleep(0.05)
        stop.set()
        await task
        return p

    crossing = asyncio.run(cross())
    assert crossing.acknowledged() and not crossing.closed

    players = [Player(play_url(stack.proxy.url, stack.session(f"p{i}")), seed=i) for i in range(6)]
    live: list[int] = []

    async def run() -> None:
        hold, stop = Hold(len(players)), asyncio.Event()
        tasks = [asyncio.create_task(p.play(stop, hold)) for p in players]
        await asyncio.wait_for(hold.all_held.wait(), 60)
        live.extend([await asyncio.to_thread(_live_games, a), await asyncio.to_thread(_live_games, b)])
        hold.go.set()
        while not all(p.acknowledged() for p in players):
            await asyncio.sleep(0.05)
        stop.set()
        await asyncio.gather(*tasks)

    asyncio.run(run())
    assert live[0] >= 1 and live[1] >= 1 and sum(live) == len(players), live  # both processes served games
    stored, statuses = _stored_ids(stack.database)
    for p in players:
        assert not p.closed
        for g in p.games:
            assert g.reason in ("crashed", "ended") and set(g.finished) == set(g.stored) <= stored
            assert statuses[g.game_id] in FINISHED
    _verify(stack.database)


def test_a_process_killed_mid_play_loses_nothing_acknowledged_and_its_players_go_on(stack: Stack) -> None:
    a, b = stack.servers["a"], stack.servers["b"]
    players = [Player(play_url(stack.proxy.url, stack.session(f"k{i}")), seed=i) for i in range(6)]
    again: dict[int, Player] = {}
    live: dict[str, int] = {}

    async def player(i: int, hold: Hold, stop: asyncio.Event, later: asyncio.Event) -> None:
        await players[i].play(stop, hold)
        if players[i].closed:  # cut by the kill: the same session, a new socket through the proxy
            again[i] = Player(players[i].url, seed=100 + i)
            await again[i].play(later, retry_for=30)

    async def run() -> None:
        hold, stop, later = Hold(len(players)), asyncio.Event(), asyncio.Event()
        tasks = [asyncio.create_task(player(i, hold, stop, later)) for i in range(len(players))]
        await asyncio.wait_for(hold.all_held.wait(), 60)
        live.update(a=await asyncio.to_thread(_live_games, a), b=await asyncio.to_thread(_live_games, b))
        hold.go.set()
        while not all(p.acknowledged() for p in players):
            await asyncio.sleep(0.05)
        a.kill()  # SIGKILL, mid-play: every player is in a game
        while len(again) < live["a"] or not all(p.acknowledged() for p in again.values()):
            await asyncio.sleep(0.05)
        stop.set()
        later.set()
        await asyncio.gather(*tasks)

    asyncio.run(run())
    assert live["a"] >= 1 and live["b"] >= 1 and live["a"] + live["b"] == len(players), live
    assert len(again) == live["a"] and all(players[i].closed for i in again)  # exactly a's players got a close
    deadline = time.monotonic() + 15
    while not stack.proxy.status()["a"].startswith("DOWN"):
        assert time.monotonic() < deadline, stack.proxy.status()
        time.sleep(0.2)
    assert stack.proxy.status()["b"] == "UP"

    stored, statuses = _stored_ids(stack.database)
    cut_games = []
    for i, p in enumerate(players):
        assert p.acknowledged() <= stored  # nothing acknowledged is lost
        done = p.games
        last = p.games[-1]
        if p.closed and (last.reason is None or set(last.finished) - set(last.stored)):
            done = p.games[:-1]
            # the documented rule: the killed process's game in play keeps its committed episodes (only the one in
            # flight is lost) and stays `playing` until a process starts on the database and marks it interrupted
            assert {e for e in stored if e.startswith(last.game_id + ":")} <= set(last.finished)
            if statuses[last.game_id] == "playing":
                cut_games.append(last.game_id)
            else:  # the kill came between its `over` and the acknowledgements
                assert last.reason is not None and statuses[last.game_id] in FINISHED
        for g in done:
            assert set(g.finished) == set(g.stored) and statuses[g.game_id] in FINISHED
        if p.closed:
            new = again[i]
            assert not new.closed and new.acknowledged() <= stored
            assert all(statuses[g.game_id] in FINISHED and set(g.finished) == set(g.stored) for g in new.games)
    assert cut_games  # (sockets cut between games are possible, but not all of them)

    a.start()  # the killed instance comes back: its games left playing are marked interrupted
    _, statuses = _stored_ids(stack.database)
    assert {statuses[g] for g in cut_games} == {"interrupted"}
    deadline = time.monotonic() + 15
    while stack.proxy.status()["a"] != "UP":
        assert time.monotonic() < deadline, stack.proxy.status()
        time.sleep(0.2)
    _verify(stack.database)


def test_two_embedded_workers_run_each_queued_job_exactly_once(tmp_path: Path, postgres: Cluster) -> None:
    s = _stack(tmp_path, postgres, {"DEMOSHAPE_EMBEDDED_WORKER": "true", "DEMOSHAPE_JOB_HEARTBEAT_SECONDS": "0.3"})
    try:
        jobs = []
        with httpx.Client(base_url=s.proxy.url, timeout=30, headers={"Authorization": f"Bearer {s.token}"}) as c:
            for seed in range(6):
                body = {"maze": "cliff-walk", "conditions": ["none"], "runs": 2, "episodes": 40, "seed": seed}
                r = c.post("/api/runs", json=body)
                assert r.status_code == 202, r.text
                jobs.append(r.json()["id"])
            deadline = time.monotonic() + 600  # each worker compiles the learning kernel first: slow when loaded
            while True:
                states = [c.get(f"/api/jobs/{j}").json() for j in jobs]
                if all(j["status"] in ("succeeded", "failed", "cancelled") for j in states):
                    break
                assert time.monotonic() < deadline, [j["status"] for j in states]
                time.sleep(0.3)
        assert [(j["status"], j["attempts"]) for j in states] == [("succeeded", 1)] * len(jobs)
        engine = make_engine(s.database)
        try:
            with make_sessionmaker(engine)() as db:
                workers = {w for (w,) in db.execute(select(Job.worker).where(Job.id.in_(jobs)))}
        finally:
            engine.dispose()
        assert len(workers) == 2, workers  # both processes' workers took jobs, and none ran one twice
    finally:
        s.proxy.stop()
        for server in s.servers.values():
            server.stop()
