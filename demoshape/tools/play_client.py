"""The one client of the play protocol: the session, the socket, and every frame read through
:func:`demoshape.protocol.parse`. The reference bot (:mod:`.bot`), the load bots (:mod:`.loadbots`) and the
tests play through it.

Two transports, one protocol. ``websockets`` (:func:`connect`, :func:`recv`, :func:`recv_type`,
:func:`open_game`): awaiting one message at a time, for the reference bot and the tests. The raw socket of
:mod:`.wsclient` (:func:`open_raw`): a callback per message and pre-built frames (:data:`START_FRAME`...; a
stamped flap is built per tick, :func:`flap_frame`), a few microseconds per state, so that one process carries
hundreds of load bots.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any
from urllib.parse import urlsplit, urlunsplit

import httpx
from websockets.asyncio.client import ClientConnection
from websockets.asyncio.client import connect as ws_connect

from demoshape import protocol
from demoshape.tools.wsclient import RawSocket, frame, open_socket

Message = dict[str, Any]


def ws_url(server: str) -> str:
    """The play socket's address of a server (``http://host:port`` -> ``ws://host:port/api/play``)."""
    parts = urlsplit(server)
    scheme = {"http": "ws", "https": "wss"}.get(parts.scheme, parts.scheme)
    return urlunsplit((scheme, parts.netloc, "/api/play", "", ""))


def play_url(server: str, session: dict[str, Any]) -> str:
    """The play socket's address for a session (the answer of ``POST /api/sessions``), at this protocol's
    version."""
    return f"{ws_url(server)}?v={protocol.VERSION}&session={session['session_id']}&token={session['token']}"


async def create_session(server: str, player: str, source: str = "bot") -> dict[str, Any]:
    async with httpx.AsyncClient(base_url=server, timeout=60) as client:
        r = await client.post("/api/sessions", json={"player": player, "source": source})
        r.raise_for_status()
        return r.json()


# --- websockets: one message at a time ------------------------------------------------------------------


async def connect(url: str, open_timeout: float = 60.0) -> ClientConnection:
    """A play socket (no compression, no keep-alive pings: the protocol has its own ``ping``)."""
    return await ws_connect(url, compression=None, max_size=2**20, ping_interval=None, open_timeout=open_timeout)


async def recv(ws: ClientConnection, timeout: float | None = None) -> Message:
    """The next message (raises TimeoutError after ``timeout`` seconds)."""
    raw = await ws.recv() if timeout is None else await asyncio.wait_for(ws.recv(), timeout)
    return protocol.parse(raw)


async def recv_type(ws: ClientConnection, kind: str, timeout: float = 10.0) -> Message:
    """The next message of type ``kind``, skipping the others (states, acknowledgements...)."""
    loop = asyncio.get_running_loop()
    end = loop.time() + timeout
    while True:
        msg = await recv(ws, max(0.01, end - loop.time()))
        if msg["type"] == kind:
            return msg


async def open_game(url: str) -> tuple[ClientConnection, Message]:
    """A socket with a game started on it: the socket and the ``game`` message."""
    ws = await connect(url)
    hello = await recv(ws, 10.0)
    assert hello["type"] == "hello", hello
    await ws.send(protocol.START)
    return ws, await recv_type(ws, "game")


# --- the raw socket: a callback per message ---------------------------------------------------------------

START_FRAME = frame(protocol.START.encode())
END_FRAME = frame(protocol.END.encode())
"""Client frames that never change, built (and masked) once."""


def flap_frame(t: int) -> bytes:
    """A flap stamped with the tick ``t`` of the state the bot reacted to (a masked frame)."""
    return frame(protocol.flap(t).encode())


async def open_raw(url: str, on_frame: Callable[[bytes], None], timeout: float = 60.0) -> RawSocket:
    """A raw play socket; ``on_frame`` gets every server frame (read it with :func:`protocol.is_state` and
    :func:`protocol.parse`)."""
    return await open_socket(url, on_frame, timeout=timeout)
