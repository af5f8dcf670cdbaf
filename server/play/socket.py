"""The play socket ``/api/play``: the checks before a socket may play (origin, token, session), the ``hello``,
and the reading task of each socket (frame size, the flood limit), which hands every message to
:func:`.messages.handle`. A socket refused gets an ``error`` frame, then the close code of ``docs/protocol.md``.
"""

from __future__ import annotations

import contextlib
import logging
import time
from urllib.parse import urlsplit

from fastapi import APIRouter, WebSocket
from starlette.websockets import WebSocketState

from demoshape import protocol
from demoshape.protocol import OverReason
from demoshape.server.play.hub import Connection, Hub
from demoshape.server.play.messages import handle

log = logging.getLogger("demoshape.play")

router = APIRouter()


@router.websocket("/api/play")
async def play_socket(ws: WebSocket) -> None:
    hub: Hub = ws.app.state.hub
    await serve_socket(hub, ws)


async def serve_socket(hub: Hub, ws: WebSocket) -> None:
    await ws.accept()
    origin = ws.headers.get("origin")
    if origin is not None and not origin_allowed(origin, ws.headers.get("host"), hub.allowed_origins):
        await _refuse(
            ws,
            protocol.CLOSE_FORBIDDEN,
            protocol.FORBIDDEN_ORIGIN,
            "pages from this origin may not play here (DEMOSHAPE_ALLOWED_ORIGINS)",
        )
        return
    token = ws.query_params.get("token")
    wanted = ws.query_params.get("session")
    if not token:
        await _refuse(
            ws, protocol.CLOSE_UNAUTHORIZED, protocol.MISSING_TOKEN, "connect with ?session=<id>&token=<token>"
        )
        return
    try:
        info = await hub.session_for(token)
    except Exception as exc:  # the database is gone and the session is not cached
        log.warning("session lookup failed: %s", type(exc).__name__)
        await _refuse(
            ws,
            protocol.CLOSE_TRY_AGAIN,
            protocol.STORAGE_UNAVAILABLE,
            "the database is unavailable; try again shortly",
        )
        return
    if info is None:
        await _refuse(ws, protocol.CLOSE_UNAUTHORIZED, protocol.INVALID_TOKEN, "the token belongs to no session")
        return
    if wanted is not None and wanted != info.id:
        await _refuse(
            ws,
            protocol.CLOSE_FORBIDDEN,
            protocol.WRONG_SESSION,
            f"the token belongs to another session than {wanted!r}",
        )
        return
    if ws.query_params.get("v") != str(protocol.VERSION):
        await _refuse(
            ws,
            protocol.CLOSE_UPGRADE_REQUIRED,
            protocol.UNSUPPORTED_VERSION,
            f"this server speaks play protocol v{protocol.VERSION}: connect with ?v={protocol.VERSION} and stamp "
            "every flap with its tick (docs/protocol.md)",
        )
        return
    settings = hub.settings
    rate = settings.max_messages_per_second
    conn = Connection(ws, info, rate)
    hub.connections.add(conn)
    hub.frames_via = conn.frames_via
    await conn.send(
        protocol.hello_frame(
            info.id,
            info.player,
            settings.tick_rate,
            hub.physics.to_dict(),
            hub.beacons,
            settings.max_message_bytes,
            rate,
        )
    )
    try:
        await _read_loop(hub, conn, rate)
    finally:
        conn.closed = True
        hub.connections.discard(conn)
        if conn.game is not None:
            hub.end_game(conn.game, OverReason.DISCONNECTED)


async def _read_loop(hub: Hub, conn: Connection, rate: float) -> None:
    ws = conn.ws
    max_bytes = hub.settings.max_message_bytes
    while True:
        msg = await ws.receive()
        if msg["type"] == "websocket.disconnect":
            return
        raw = msg.get("text")
        if raw is None:
            raw = msg.get("bytes") or b""
        if len(raw) > max_bytes:
            await _refuse(
                ws,
                protocol.CLOSE_MESSAGE_TOO_BIG,
                protocol.MESSAGE_TOO_BIG,
                f"messages are at most {max_bytes} bytes, got {len(raw)}",
            )
            return
        now = time.monotonic()
        conn.allowance = min(rate, conn.allowance + (now - conn.last) * rate)
        conn.last = now
        if conn.allowance < 1.0:
            await _refuse(ws, protocol.CLOSE_FLOOD, protocol.FLOOD, f"more than {rate:g} messages per second")
            return
        conn.allowance -= 1.0
        reply = handle(hub, conn, raw)
        if reply is not None:
            await conn.send(reply)


def origin_allowed(origin: str, host: str | None, allowed: list[str] | None) -> bool:
    """Whether a page from ``origin`` may open a play socket: one of ``allowed`` (``*``: any), or, when no list
    is configured, the same host and port as the request's ``Host``."""
    origin = origin.strip().rstrip("/").lower()
    if allowed is not None:
        return "*" in allowed or origin in allowed
    if host is None:
        return False
    return urlsplit(origin).netloc == host.strip().lower()


async def _refuse(ws: WebSocket, close_code: int, code: str, message: str) -> None:
    with contextlib.suppress(Exception):
        if ws.application_state == WebSocketState.CONNECTED:
            await ws.send_text(protocol.error_frame(code, message))
            await ws.close(close_code, reason=code)
