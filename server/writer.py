"""The single database writer: a thread that drains a queue and commits writes in batches.

The ticker never touches the database. It hands each write (a new game, a finished episode) to
:meth:`Writer.submit`, which only appends to a queue; the thread groups whatever is waiting into one
transaction and commits it, so an episode is committed within a few milliseconds of its end. After the commit
the acknowledgements are handed back to the event loop (``on_stored``), which tells the players.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from sqlalchemy.orm import Session, sessionmaker

log = logging.getLogger("demoshape.writer")


@dataclass
class WriteItem:
    apply: Callable[[Session], None]
    """Adds the write to the open transaction (a data function call)."""
    ack: Any = None
    """Handed to ``on_stored`` after the commit (None: nothing to tell)."""


@dataclass
class WriterStats:
    batches: int = 0
    items: int = 0
    failures: int = 0
    commit_seconds: list[float] = field(default_factory=list)


class Writer:
    def __init__(
        self, sessions: sessionmaker[Session], on_stored: Callable[[list[Any]], None], batch: int = 256
    ) -> None:
        self._sessions = sessions
        self._on_stored = on_stored
        self._batch = batch
        self._queue: queue.SimpleQueue[WriteItem | None] = queue.SimpleQueue()
        self._thread = threading.Thread(target=self._run, name="demoshape-writer", daemon=True)
        self.stats = WriterStats()
        self._idle = threading.Event()
        self._pending = 0
        self._lock = threading.Lock()

    def start(self) -> None:
        self._thread.start()

    def submit(self, item: WriteItem) -> None:
        with self._lock:
            self._pending += 1
            self._idle.clear()
        self._queue.put(item)

    def pending(self) -> int:
        return self._pending

    def wait_idle(self, timeout: float | None = None) -> bool:
        return self._idle.wait(timeout)

    def stop(self, timeout: float = 30.0) -> None:
        self._queue.put(None)
        self._thread.join(timeout)

    def _run(self) -> None:
        stopping = False
        while not stopping:
            first = self._queue.get()
            if first is None:
                break
            items = [first]
            while len(items) < self._batch:
                try:
                    nxt = self._queue.get_nowait()
                except queue.Empty:
                    break
                if nxt is None:
                    stopping = True
                    break
                items.append(nxt)
            self._write(items)

    def _write(self, items: list[WriteItem]) -> None:
        start = time.perf_counter()
        for attempt in range(5):
            try:
                with self._sessions.begin() as db:
                    for item in items:
                        item.apply(db)
                break
            except Exception:  # a locked or lost database: retry, then one by one
                log.exception("write of %d items failed (attempt %d)", len(items), attempt + 1)
                time.sleep(0.05 * (attempt + 1))
        else:
            if len(items) > 1:
                for item in items:
                    self._write([item])
                return
            self.stats.failures += 1
            self._done(1)
            return
        elapsed = time.perf_counter() - start
        self.stats.batches += 1
        self.stats.items += len(items)
        if len(self.stats.commit_seconds) < 100_000:
            self.stats.commit_seconds.append(elapsed)
        acks = [item.ack for item in items if item.ack is not None]
        if acks:
            self._on_stored(acks)
        self._done(len(items))

    def _done(self, n: int) -> None:
        with self._lock:
            self._pending -= n
            if self._pending == 0:
                self._idle.set()
