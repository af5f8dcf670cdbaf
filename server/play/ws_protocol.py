"""The WebSocket protocol ``demoshape serve`` gives uvicorn: uvicorn's own sans-I/O protocol, which also offers
the app a direct way to write text frames, and which drops a client that stops reading.

Why: the ticker sends one frame per game per tick (30,000 a second at 1,000 games). Through ASGI, each goes
through Starlette's send wrappers, uvicorn's flow-control wait and websockets' frame builder, and the write itself
is all that has to happen. So the protocol puts itself in the scope's ``extensions`` (ASGI's place for what a server
adds) under :data:`DIRECT_FRAMES`; :class:`~demoshape.server.play.hub.Connection` then writes each frame as one
pre-framed ``transport.write``. Under another ASGI server the extension is missing and the frames go through ASGI.

Why drop slow clients: a write through ASGI *waits* while the transport's buffer is over its high-water mark,
and the ticker sends every game's frame in turn, so one client that stops reading would, once its buffers are
full, stop the game of every other player. (Linux grows a socket's send buffer to megabytes, which used to hide
this behind uvicorn's keepalive timeout; :data:`SEND_BUFFER` now keeps it small.) Here the first time the
buffer passes the mark, the connection is aborted: its reading task sees the disconnect and its game ends as
``disconnected``, as for any lost connection.

A direct frame is valid beside what uvicorn writes itself (the handshake, pongs, the close): each write is a whole
frame and the transport keeps their order; server frames are never masked, and a text message sent without
compression is valid even when permessage-deflate was negotiated (RFC 7692, section 6: RSV1 clear).
"""

from __future__ import annotations

import contextlib
import logging
import socket
import struct
from typing import Any

from uvicorn.protocols.websockets.websockets_sansio_impl import WebSocketsSansIOProtocol

from demoshape.server.play.sender import ChannelTransport

log = logging.getLogger("demoshape.play")

DIRECT_FRAMES = "demoshape.direct_frames"
"""The scope extension's key; its value has ``write_text(payload: bytes) -> bool``."""

SEND_BUFFER = 64 * 1024
"""The kernel's send buffer of a play socket (``SO_SNDBUF``; Linux doubles it). Linux would grow it to megabytes
for a client that does not read; a game needs ~5 KB/s, so this holds several seconds of frames for a client on
the slowest link, and a client that stopped reading fills it (and then uvicorn's 64 KiB) in about 15 s."""

_TEXT_FIN = 0x81
"""FIN + opcode 1 (text): a whole text message in one frame."""


def text_frame(payload: bytes) -> bytes:
    """One unmasked, unfragmented WebSocket text frame (RFC 6455, section 5.2) holding ``payload``."""
    n = len(payload)
    if n < 126:
        return bytes((_TEXT_FIN, n)) + payload
    if n < 65536:
        return struct.pack("!BBH", _TEXT_FIN, 126, n) + payload
    return struct.pack("!BBQ", _TEXT_FIN, 127, n) + payload


class PlayWebSocketProtocol(WebSocketsSansIOProtocol):
    """uvicorn's sans-I/O WebSocket protocol, plus :meth:`write_text` for the app and the slow-client drop."""

    slow_dropped = 0
    """Connections of this process dropped for not reading (all instances; shown by ``/api/health``)."""

    threaded_writes = True
    """Write through the process's sender thread (:mod:`.sender`); False: on the event loop's thread."""

    frames_via = "event_loop"
    """How this socket's frames are written (``sender_thread`` once :meth:`connection_made` made a channel)."""

    def connection_made(self, transport: Any) -> None:
        super().connection_made(transport)
        sock = transport.get_extra_info("socket")
        if sock is not None:
            with contextlib.suppress(OSError):
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, SEND_BUFFER)
        if self.threaded_writes and transport.get_extra_info("sslcontext") is None:
            self._channel = ChannelTransport(transport, self.loop)
            self.transport = self._channel  # type: ignore[assignment]
            self.write_text = self._write_text_to_channel  # type: ignore[method-assign]
            self.frames_via = "sender_thread"

    def connection_lost(self, exc: Exception | None) -> None:
        super().connection_lost(exc)
        self.transport.close()  # the sender lets go of its descriptor (uvicorn closes only on a clean end)

    def handle_connect(self, event: Any) -> None:
        super().handle_connect(event)
        scope = getattr(self, "scope", None)  # absent when the handshake was refused
        if scope is not None:
            scope["extensions"][DIRECT_FRAMES] = self  # the app's task starts on the next loop turn: in time

    def write_text(self, payload: bytes) -> bool:
        """Writes ``payload`` as one text frame now; False when the socket is closing or was dropped."""
        if self.close_sent or self.disconnected or not self.writable.is_set():
            return False
        if self.transport.is_closing():
            return False
        self.transport.write(text_frame(payload))
        return True

    def _write_text_to_channel(self, payload: bytes) -> bool:
        """:meth:`write_text` when the sender thread writes (the ticker calls it for every game on every tick)."""
        channel = self._channel
        if self.close_sent or self.disconnected or channel.closing or not self.writable.is_set():
            return False
        n = len(payload)
        channel.push(bytes((_TEXT_FIN, n)) + payload if n < 126 else text_frame(payload))
        return True

    def pause_writing(self) -> None:
        """The client stopped reading long ago (kernel buffers full, then uvicorn's): drop it rather than let
        any send wait (see the module's docstring)."""
        super().pause_writing()
        if not self.disconnected:
            PlayWebSocketProtocol.slow_dropped += 1
            log.warning("play socket of %s dropped: it stopped reading its frames", self.client)
            self.loop.call_soon(self.transport.abort)  # the channel's, when threaded: it also frees the descriptor
