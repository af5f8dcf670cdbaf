"""A minimal asyncio WebSocket client for the load generator and the frame fuzzer.

One :class:`asyncio.Protocol` per socket: the HTTP upgrade, masked client frames out, unmasked server frames in,
and a callback per text message. It does only what the play protocol needs (no extensions, no compression), so
a bot costs a few microseconds per state instead of the tens that a general client spends; frames that never
change (``flap``) are built once. :meth:`RawSocket.send_raw` writes arbitrary bytes, for fuzzing the server's
WebSocket layer itself.
"""

from __future__ import annotations

import asyncio
import base64
import os
import struct
from collections.abc import Callable
from typing import cast
from urllib.parse import urlsplit

OP_CONT, OP_TEXT, OP_BINARY, OP_CLOSE, OP_PING, OP_PONG = 0x0, 0x1, 0x2, 0x8, 0x9, 0xA


def frame(payload: bytes, opcode: int = OP_TEXT, fin: bool = True, mask: bytes | None = None, rsv: int = 0) -> bytes:
    """One client frame (masked, as RFC 6455 requires of clients)."""
    mask = os.urandom(4) if mask is None else mask
    n = len(payload)
    head = bytes([(0x80 if fin else 0) | (rsv & 0x7) << 4 | opcode])
    if n < 126:
        head += bytes([0x80 | n])
    elif n < 1 << 16:
        head += bytes([0x80 | 126]) + struct.pack("!H", n)
    else:
        head += bytes([0x80 | 127]) + struct.pack("!Q", n)
    if n:
        key = int.from_bytes((mask * (n // 4 + 1))[:n], "big")
        payload = (int.from_bytes(payload, "big") ^ key).to_bytes(n, "big")
    return head + mask + payload


def text_frame(text: str) -> bytes:
    return frame(text.encode())


class RawSocket(asyncio.Protocol):
    """A client socket; ``on_text(payload: bytes)`` gets every text (or binary) message."""

    def __init__(self, on_text: Callable[[bytes], None] | None = None) -> None:
        self.on_text = on_text or (lambda _: None)
        self.transport: asyncio.Transport | None = None
        self._buf = b""
        self._upgraded = False
        self._fragments: list[bytes] = []
        self.handshake: asyncio.Future[int] = asyncio.get_running_loop().create_future()
        self.closed: asyncio.Future[int | None] = asyncio.get_running_loop().create_future()
        """Resolves to the server's close code (None if the connection dropped without one)."""
        self.messages: list[bytes] | None = None

    # --- asyncio.Protocol ---------------------------------------------------------------------------------

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport = cast(asyncio.Transport, transport)  # a TCP connection's transport is always one

    def connection_lost(self, exc: Exception | None) -> None:
        if not self.handshake.done():
            self.handshake.set_exception(ConnectionError("closed during the handshake"))
        if not self.closed.done():
            self.closed.set_result(None)

    def data_received(self, data: bytes) -> None:
        buf = self._buf + data if self._buf else data
        if not self._upgraded:
            end = buf.find(b"\r\n\r\n")
            if end < 0:
                self._buf = buf
                return
            status = int(buf[:end].split(b" ", 2)[1])
            self._upgraded = True
            if not self.handshake.done():
                self.handshake.set_result(status)
            buf = buf[end + 4 :]
        pos, size = 0, len(buf)
        on_text = self.on_text
        while size - pos >= 2:
            b0, b1 = buf[pos], buf[pos + 1]
            n = b1 & 0x7F
            start = pos + 2
            if n == 126:
                if size - pos < 4:
                    break
                n = int.from_bytes(buf[pos + 2 : pos + 4], "big")
                start = pos + 4
            elif n == 127:
                if size - pos < 10:
                    break
                n = int.from_bytes(buf[pos + 2 : pos + 10], "big")
                start = pos + 10
            if size - start < n:
                break
            payload = buf[start : start + n]
            pos = start + n
            opcode = b0 & 0x0F
            if opcode in (OP_TEXT, OP_BINARY):
                if b0 & 0x80:
                    on_text(payload)
                else:
                    self._fragments = [payload]
            elif opcode == OP_CONT:
                self._fragments.append(payload)
                if b0 & 0x80:
                    on_text(b"".join(self._fragments))
                    self._fragments = []
            elif opcode == OP_CLOSE:
                code = int.from_bytes(payload[:2], "big") if len(payload) >= 2 else 1005
                if not self.closed.done():
                    self.closed.set_result(code)
                if self.transport is not None and not self.transport.is_closing():
                    self.transport.write(frame(payload[:2], OP_CLOSE))
                    self.transport.close()
                self._buf = b""
                return
            elif opcode == OP_PING and self.transport is not None:
                self.transport.write(frame(payload, OP_PONG))
        self._buf = buf[pos:] if pos < size else b""

    # --- sending ------------------------------------------------------------------------------------------

    def send_frame(self, data: bytes) -> None:
        """Writes a pre-built frame (see :func:`frame`)."""
        if self.transport is not None and not self.transport.is_closing():
            self.transport.write(data)

    def send_text(self, text: str) -> None:
        self.send_frame(frame(text.encode()))

    def send_raw(self, data: bytes) -> None:
        self.send_frame(data)

    def close(self, code: int = 1000) -> None:
        self.send_frame(frame(struct.pack("!H", code), OP_CLOSE))

    def abort(self) -> None:
        """Drops the TCP connection without a close frame (a lost network)."""
        if self.transport is not None:
            self.transport.abort()


async def open_socket(
    url: str,
    on_text: Callable[[bytes], None] | None = None,
    headers: dict[str, str] | None = None,
    timeout: float = 30.0,
) -> RawSocket:
    """Connects to ``ws://host:port/path?query`` and completes the upgrade; raises unless the server says 101."""
    parts = urlsplit(url)
    host, port = parts.hostname or "127.0.0.1", parts.port or 80
    path = parts.path + (f"?{parts.query}" if parts.query else "")
    loop = asyncio.get_running_loop()
    _, proto = await asyncio.wait_for(loop.create_connection(lambda: RawSocket(on_text), host, port), timeout)
    key = base64.b64encode(os.urandom(16)).decode()
    extra = "".join(f"{k}: {v}\r\n" for k, v in (headers or {}).items())
    request = (
        f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n{extra}\r\n"
    )
    assert proto.transport is not None
    proto.transport.write(request.encode())
    try:
        status = await asyncio.wait_for(proto.handshake, timeout)
    except BaseException:
        proto.abort()
        raise
    if status != 101:
        proto.abort()
        raise ConnectionError(f"the server answered the upgrade with HTTP {status}")
    return proto
