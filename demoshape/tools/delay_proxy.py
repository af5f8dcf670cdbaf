"""A TCP forwarder on loopback that delays each direction by D ms (optionally +-J ms of jitter), for measuring how
the game feels at a distance without leaving the machine.

Each chunk read from one side is written to the other side at ``read time + D + uniform(-J, J)``, but never
before the chunk read ahead of it: order is preserved per direction (TCP delivers in order; jitter here models a
varying path, not reordering). HTTP and WebSocket traffic pass through unchanged, so the page served through
the proxy plays over it as it would over the internet.
"""

from __future__ import annotations

import asyncio
import contextlib
import random
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

CHUNK = 65536


@dataclass(frozen=True)
class Delay:
    """One way delay and jitter, in milliseconds."""

    ms: float = 0.0
    jitter_ms: float = 0.0

    def label(self) -> str:
        return f"{self.ms:g} ms" + (f" +-{self.jitter_ms:g}" if self.jitter_ms else "")


async def _pump(reader: asyncio.StreamReader, writer: asyncio.StreamWriter, delay: Delay, rng: random.Random) -> None:
    """Reads as data comes; a second task writes each chunk once its release time has come, in order."""
    queue: asyncio.Queue[tuple[float, bytes]] = asyncio.Queue()
    loop = asyncio.get_running_loop()

    async def release() -> None:
        while True:
            at, chunk = await queue.get()
            wait = at - loop.time()
            if wait > 0:
                await asyncio.sleep(wait)
            if not chunk:
                break
            writer.write(chunk)
            await writer.drain()

    sender = asyncio.create_task(release())
    last = 0.0
    try:
        while True:
            chunk = await reader.read(CHUNK)
            jitter = rng.uniform(-delay.jitter_ms, delay.jitter_ms) if delay.jitter_ms else 0.0
            last = max(last, loop.time() + max(0.0, delay.ms + jitter) / 1000.0)
            queue.put_nowait((last, chunk))
            if not chunk:
                break
        await sender
    except (ConnectionError, asyncio.CancelledError):
        sender.cancel()
    finally:
        with contextlib.suppress(Exception):
            if writer.can_write_eof():
                writer.write_eof()


class DelayProxy:
    """Forwards ``127.0.0.1:port`` to ``target_host:target_port`` with ``delay`` each way, in a thread of its own
    (its own event loop, so the timing does not depend on what the caller's loop is busy with)."""

    def __init__(self, target_port: int, delay: Delay, target_host: str = "127.0.0.1", seed: int = 0) -> None:
        self.target = (target_host, target_port)
        self.delay = delay
        self.port = 0
        self.connections = 0
        self._rng = random.Random(seed)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._server: asyncio.Server | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._tasks: set[asyncio.Task[None]] = set()

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.connections += 1
        try:
            up_reader, up_writer = await asyncio.open_connection(*self.target)
        except OSError:
            writer.close()
            return
        try:
            await asyncio.gather(
                _pump(reader, up_writer, self.delay, self._rng),
                _pump(up_reader, writer, self.delay, self._rng),
                return_exceptions=True,
            )
        finally:
            for w in (writer, up_writer):
                with contextlib.suppress(Exception):
                    w.close()

    def _track(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        task = asyncio.ensure_future(self._handle(reader, writer))
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    def _run(self) -> None:
        loop = asyncio.new_event_loop()
        asyncio.set_event_loop(loop)
        self._loop = loop

        async def start() -> None:
            self._server = await asyncio.start_server(self._track, "127.0.0.1", 0)
            self.port = int(self._server.sockets[0].getsockname()[1])
            self._ready.set()

        loop.run_until_complete(start())
        loop.run_forever()
        tasks = list(self._tasks)
        for task in tasks:
            task.cancel()
        if tasks:
            loop.run_until_complete(asyncio.gather(*tasks, return_exceptions=True))
        loop.close()

    def start(self) -> DelayProxy:
        self._thread = threading.Thread(target=self._run, name=f"delay-proxy-{self.delay.label()}", daemon=True)
        self._thread.start()
        if not self._ready.wait(10):
            raise RuntimeError("the delay proxy did not start")
        return self

    def stop(self) -> None:
        loop = self._loop
        if loop is None or self._thread is None:
            return

        def shut() -> None:
            if self._server is not None:
                self._server.close()
            loop.stop()

        loop.call_soon_threadsafe(shut)
        self._thread.join(10)
        self._loop = None

    def __enter__(self) -> DelayProxy:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def round_trip_ms(url: str, request: Callable[[str], object], n: int = 5) -> float:
    """The smallest of ``n`` round trips of ``request(url)`` through the proxy, in ms (for checks)."""
    best = float("inf")
    for _ in range(n):
        start = time.perf_counter()
        request(url)
        best = min(best, (time.perf_counter() - start) * 1000.0)
    return best
