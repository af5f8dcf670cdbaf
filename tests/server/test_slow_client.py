"""A client that stops reading cannot stall anybody else's game: the server drops it once its buffers are full
(``server/play/ws_protocol.py``), its game ends as ``disconnected``, and the other players' states keep coming.

Real ``demoshape serve``, real sockets. The silent client keeps its bird alive from the seed alone and floods
pings so that its buffers (the server's 64 KiB ``SO_SNDBUF``, then uvicorn's 64 KiB) fill within seconds.
"""

from __future__ import annotations

import asyncio
import base64
import itertools
import json
import os
import socket
import struct
import threading
import time
from pathlib import Path

import websockets

from demoshape.core.demonstrator import Demonstrator, view_of
from demoshape.core.flappy import Game, Physics
from demoshape.tools.wsclient import text_frame
from tests.support.live import LiveServer


def _frames(buf: bytes) -> tuple[list[bytes], bytes]:
    """The whole server frames' payloads at the start of ``buf`` (unmasked, RFC 6455), and what is left."""
    out = []
    while len(buf) >= 2:
        n, head = buf[1] & 0x7F, 2
        if n == 126:
            if len(buf) < 4:
                break
            n, head = struct.unpack("!H", buf[2:4])[0], 4
        if len(buf) < head + n:
            break
        out.append(buf[head : head + n])
        buf = buf[head + n :]
    return out, buf


class SilentClient(threading.Thread):
    """A play socket with a tiny receive buffer that starts a game and, once its ``game`` frame is in, never
    reads again. It keeps its bird alive from the seed alone (its own simulation, flaps stamped with their tick)
    and sends pings, whose pongs fill its buffers quickly."""

    def __init__(self, live: LiveServer) -> None:
        super().__init__(daemon=True)
        session = live.session("silent")
        self.sock = sock = socket.socket()
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        sock.connect(("127.0.0.1", live.port))
        key = base64.b64encode(os.urandom(16)).decode()
        path = f"/api/play?v=2&session={session['session_id']}&token={session['token']}"
        sock.sendall(
            f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{live.port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
            f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n".encode()
        )
        sock.settimeout(10)
        got = b""
        while b"\r\n\r\n" not in got:
            got += sock.recv(4096)
        head, rest = got.split(b"\r\n\r\n", 1)
        assert b" 101 " in head.split(b"\r\n", 1)[0], head
        sock.sendall(text_frame(json.dumps({"type": "start"})))
        game = None
        while game is None:
            rest += sock.recv(4096)
            frames, rest = _frames(rest)
            game = next((m for m in map(json.loads, frames) if m["type"] == "game"), None)
        self.started = time.monotonic()
        self.game_id: str = game["game_id"]
        self.game = Game(game["seed"], Physics.from_dict(game["physics"]))
        self.rate: float = game["tick_rate"]
        self.dropped = threading.Event()
        self.stop = threading.Event()

    def run(self) -> None:
        player = Demonstrator(1, physics=self.game.physics)
        ping = text_frame(json.dumps({"type": "ping", "id": 1}))
        try:
            while not self.stop.is_set():
                now = int((time.monotonic() - self.started) * self.rate) - 1  # never ahead of the server
                out = []
                while self.game.t < now and not self.game.over:
                    flap = player.decide(view_of(self.game))
                    if flap:
                        out.append(text_frame(json.dumps({"type": "flap", "t": self.game.t})))
                    self.game.advance(flap)
                self.sock.sendall(b"".join(out) + ping * 18)
                time.sleep(0.02)  # about 900 pings a second, under the test server's limit of 1000
        except OSError:  # the server dropped us (reset) or we closed
            self.dropped.set()


async def _play_along(live: LiveServer, seconds: float) -> list[float]:
    """A reading client's arrival times of state frames over ``seconds`` (it flaps now and then to stay alive)."""
    session = live.session("reader")
    times: list[float] = []
    async with websockets.connect(live.play_url(session), max_size=None) as ws:
        await ws.send(json.dumps({"type": "start"}))
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            msg = json.loads(await asyncio.wait_for(ws.recv(), 10))
            if msg["type"] == "state":
                times.append(time.monotonic())
                if msg["y"] < msg["m"] - 5 and msg["v"] < 0:
                    await ws.send(json.dumps({"type": "flap", "t": msg["t"]}))
            elif msg["type"] == "over":
                await ws.send(json.dumps({"type": "start"}))
    return times


def test_a_client_that_stops_reading_is_dropped_and_stalls_nobody(tmp_path: Path) -> None:
    live = LiveServer(tmp_path, env={"DEMOSHAPE_TICK_RATE": "30"}).start()
    try:
        silent = SilentClient(live)
        silent.start()
        times = asyncio.run(_play_along(live, 12.0))
        assert silent.dropped.wait(20), "the silent client was never dropped"
        health = live.get("/api/health")
        assert health["frames_via"] == "sender_thread"
        assert health["slow_sockets_dropped"] == 1
        gaps = [b - a for a, b in itertools.pairwise(times)]
        # A state comes every 33 ms; a stalled ticker leaves a gap as long as the stall (seconds).
        assert max(gaps) < 1.5, f"the reader's states stopped for {max(gaps):.1f} s"
        assert len(times) > 150
        deadline = time.monotonic() + 20
        while (game := live.get(f"/api/games/{silent.game_id}"))["status"] == "playing":
            assert time.monotonic() < deadline, "the silent client's game never ended"
            time.sleep(0.2)
        assert game["end_reason"] == "disconnected"
        assert game["status"] == "ended"  # not "over": its bird was alive when it was dropped
    finally:
        silent.stop.set()
        silent.sock.close()
        live.stop()
