"""The play sockets' writes, made by one thread with the GIL released: the event loop hands over bytes, the
sender thread writes them to the sockets in batches through a compiled loop of ``send(2)`` calls.

Why: at 1,000 games the server writes 30,000 frames a second, and a write on loopback or a busy host costs
several microseconds in the kernel (the peer's wake-up included), held under the GIL in the event loop's thread:
a third of the ticker's tick. Here the ticker only appends the frames of a group of games to a list; the
sender thread writes them with the GIL released while the ticker goes on with the next group and the loop
reads the players' flaps.

Every byte for a socket goes through its :class:`Channel`, in order, including what uvicorn writes itself (the
handshake's reply, pings, the close frame): :class:`ChannelTransport` stands in for the transport in the uvicorn
protocol (:mod:`.ws_protocol`), so the sender thread is the only writer of the socket and frames never
interleave. The thread writes to its own duplicate of the socket's file descriptor, so the number cannot be
reused for another connection before the thread has let go of it.

A write the kernel does not take whole (the client is not reading: its buffers are full) moves the channel to
the loop: the rest of that write, and every later one, go to the real transport, which buffers them and tells
the protocol when its buffer is too big (the protocol then drops the client).
"""

from __future__ import annotations

import asyncio
import atexit
import contextlib
import ctypes
import logging
import operator
import os
import socket
import threading
from collections.abc import Callable
from typing import Any

import numba
import numpy as np

log = logging.getLogger("demoshape.play")

_libc = ctypes.CDLL(None)
_send = _libc.send
_send.argtypes = [ctypes.c_int, ctypes.c_size_t, ctypes.c_size_t, ctypes.c_int]
"""``send(fd, address, length, flags)``: the address as an integer (numba passes the buffer's data pointer)."""
_send.restype = ctypes.c_ssize_t
_FLAGS = socket.MSG_NOSIGNAL | socket.MSG_DONTWAIT
"""Never SIGPIPE (a client gone gets EPIPE, seen as a short write) and never block."""


@numba.njit(nogil=True)
def _send_all(fds: np.ndarray, data: np.ndarray, offsets: np.ndarray, sent: np.ndarray, flags: int) -> None:
    """``send`` of ``data[offsets[i]:offsets[i + 1]]`` to ``fds[i]`` for every ``i``; the bytes taken in ``sent``
    (-1: an error). After a short write to a socket, its later writes of the batch are not tried (``sent`` 0):
    the caller passes them on, in order, after the rest of the short one. Runs without the GIL."""
    base = data.ctypes.data
    short = np.empty(fds.size, np.int32)
    n_short = 0
    for i in range(fds.size):
        fd = fds[i]
        skip = False
        for j in range(n_short):
            if short[j] == fd:
                skip = True
                break
        if skip:
            sent[i] = 0
            continue
        length = offsets[i + 1] - offsets[i]
        sent[i] = _send(fd, base + offsets[i], length, flags)
        if sent[i] != length:
            short[n_short] = fd
            n_short += 1


_CLOSE = object()
"""A marker in a channel's stream: close the transport once everything before it is written."""


class Channel:
    """One socket's ordered stream of bytes, written by the sender thread (or, once the client fell behind,
    by the event loop through the real transport)."""

    __slots__ = ("fd", "loop", "on_loop", "transport")

    def __init__(self, transport: asyncio.Transport, loop: asyncio.AbstractEventLoop) -> None:
        self.transport = transport
        self.loop = loop
        sock = transport.get_extra_info("socket")
        self.fd = os.dup(sock.fileno())
        """The sender thread's own descriptor of the socket (closed by the thread when the channel ends)."""
        self.on_loop = False
        """The client fell behind: every write goes to the real transport (set and read by the sender thread)."""


class Sender:
    """The sender thread and the hand-over from the event loop (one per process: see :func:`sender`)."""

    def __init__(self) -> None:
        self._pending: list[tuple[Channel, Any]] = []
        self._cond = threading.Condition()
        self._queue: list[tuple[Channel, Any]] = []
        self._stopping = False
        self._scheduled = False
        self.short_writes = 0
        """Writes the kernel did not take whole (the channel then moved to the loop)."""
        _send_all(  # compile now, not on the first frame (about a second)
            np.zeros(0, np.int32), np.zeros(1, np.uint8), np.zeros(1, np.int64), np.zeros(0, np.int64), 0
        )
        self._thread = threading.Thread(target=self._run, name="demoshape-sender", daemon=True)
        self._thread.start()
        atexit.register(self.stop)

    # --- the event loop's side ---------------------------------------------------------------------------

    def write(self, ch: Channel, data: bytes | object) -> None:
        """Queues ``data`` (or :data:`_CLOSE`) for ``ch``; handed to the thread at the end of this turn of the
        loop (or at the next :meth:`flush`)."""
        self._pending.append((ch, data))
        if not self._scheduled:
            self._scheduled = True
            ch.loop.call_soon(self.flush)

    def close(self, ch: Channel) -> None:
        self.write(ch, _CLOSE)

    def flush(self) -> None:
        self._scheduled = False
        if not self._pending:
            return
        items, self._pending = self._pending, []
        with self._cond:
            self._queue.extend(items)
            self._cond.notify()

    def stop(self, timeout: float = 5.0) -> None:
        """Writes what is queued, then ends the thread."""
        self.flush()
        with self._cond:
            self._stopping = True
            self._cond.notify()
        self._thread.join(timeout)

    # --- the thread ----------------------------------------------------------------------------------------

    def _run(self) -> None:
        while True:
            with self._cond:
                while not self._queue and not self._stopping:
                    self._cond.wait()
                items, self._queue = self._queue, []
                if not items and self._stopping:
                    return
            try:
                self._write(items)
            except Exception:  # never let the thread die: every socket of the process would go silent
                log.exception("the sender failed on a batch of %d writes", len(items))

    def _write(self, items: list[tuple[Channel, Any]]) -> None:
        batch: list[tuple[Channel, bytes]] = []
        for ch, data in items:
            if data is _CLOSE:
                self._send(batch)
                batch = []
                self._end(ch)
            elif ch.on_loop:
                self._send(batch)
                batch = []
                ch.loop.call_soon_threadsafe(_loop_write, ch, data)
            else:
                batch.append((ch, data))
        self._send(batch)

    def _send(self, batch: list[tuple[Channel, bytes]]) -> None:
        if not batch:
            return
        n = len(batch)
        channels, datas = zip(*batch, strict=True)
        lengths = np.fromiter(map(len, datas), np.int64, n)
        offsets = np.zeros(n + 1, np.int64)
        np.cumsum(lengths, out=offsets[1:])
        sent = np.empty(n, np.int64)
        fds = np.fromiter(map(_fd, channels), np.int32, n)
        _send_all(fds, np.frombuffer(b"".join(datas), np.uint8), offsets, sent, _FLAGS)
        for i in np.flatnonzero(sent != lengths):
            ch, data = batch[i]
            self.short_writes += 1
            taken = max(int(sent[i]), 0)
            if not ch.on_loop:
                ch.on_loop = True
                log.info("a play socket fell behind: its writes go through the event loop now")
            ch.loop.call_soon_threadsafe(_loop_write, ch, data[taken:])

    def _end(self, ch: Channel) -> None:
        fd, ch.fd = ch.fd, -1
        if fd >= 0:
            with contextlib.suppress(OSError):
                os.close(fd)
        ch.loop.call_soon_threadsafe(_loop_close, ch)


_fd = operator.attrgetter("fd")


def _loop_write(ch: Channel, data: bytes) -> None:
    if not ch.transport.is_closing():
        ch.transport.write(data)


def _loop_close(ch: Channel) -> None:
    ch.transport.close()


_sender: Sender | None = None
_sender_lock = threading.Lock()


def sender() -> Sender:
    """The process's sender (started on first use)."""
    global _sender
    with _sender_lock:
        if _sender is None:
            _sender = Sender()
        return _sender


class ChannelTransport:
    """What the uvicorn protocol holds as its transport: writes and closes go through the :class:`Channel`
    (in order with the ticker's frames); everything else is the real transport's."""

    def __init__(self, transport: asyncio.Transport, loop: asyncio.AbstractEventLoop) -> None:
        self.channel = Channel(transport, loop)
        self._sender = sender()
        self.closing = False
        """Closed or aborted by the protocol: nothing more is written."""

    def write(self, data: bytes | bytearray | memoryview) -> None:
        if not self.closing and data:
            self._sender.write(self.channel, bytes(data))  # bytes() of bytes is the same object: no copy

    def push(self, data: bytes) -> None:
        """:meth:`write` for a caller that checked :attr:`closing` itself."""
        self._sender.write(self.channel, data)

    def close(self) -> None:
        if not self.closing:
            self.closing = True
            self._sender.close(self.channel)

    def is_closing(self) -> bool:
        return self.closing or self.channel.transport.is_closing()

    def abort(self) -> None:
        self.channel.transport.abort()
        self.close()  # the thread lets go of its descriptor

    def __getattr__(self, name: str) -> Callable[..., Any]:
        return getattr(self.channel.transport, name)
