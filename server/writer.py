"""The single database writer: a thread that drains a queue and commits writes in batches.

The ticker never touches the database. It hands each write (a new game, a finished episode) to
:meth:`Writer.submit`, which only appends to a queue; the thread groups whatever is waiting into one
transaction of a few executemany statements (:func:`storage.data.write_batch`) and commits it, so an
episode is committed within milliseconds of its end. After the commit the acknowledgements go back to the
event loop (``on_stored``), which tells the players.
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

from storage import data

log = logging.getLogger("demoshape.writer")

Record = data.NewGame | data.FinishedEpisode


@dataclass
class WriterStats:
    batches: int = 0
    games: int = 0
    episodes: int = 0
    failures: int = 0
    last_commit_ms: float = 0.0
    max_commit_ms: float = 0.0


@dataclass
class _Item:
    record: Record
    ack: Any = None


@dataclass
class _Batch:
    items: list[_Item] = field(default_factory=list)


class Writer:
    def __init__(self, sessions: sessionmaker[Session], on_stored: Callable[[list[Any]], None],
                 batch: int = 256) -> None:
        self._sessions = sessions
        self._on_stored = on_stored
        self._batch = batch
        self._queue: queue.SimpleQueue[_Item | None] = queue.SimpleQueue()
        self._thread = threading.Thread(target=self._run, name="demoshape-writer", daemon=True)
        self.stats = WriterStats()
        self._pending = 0
        self._lock = threading.Lock()

    def start(self) -> None:
        self._thread.start()

    def submit(self, record: Record, ack: Any = None) -> None:
        """Queues a write; ``ack`` is handed to ``on_stored`` once it is committed."""
        with self._lock:
            self._pending += 1
        self._queue.put(_Item(record, ack))

    def pending(self) -> int:
        return self._pending

    def stop(self, timeout: float = 60.0) -> None:
        """Writes everything queued so far, then ends the thread."""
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

    def _write(self, items: list[_Item]) -> None:
        start = time.perf_counter()
        games = [i.record for i in items if isinstance(i.record, data.NewGame)]
        episodes = [i.record for i in items if isinstance(i.record, data.FinishedEpisode)]
        for attempt in range(5):
            try:
                with self._sessions.begin() as db:
                    data.write_batch(db, games, episodes)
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
        ms = (time.perf_counter() - start) * 1000
        st = self.stats
        st.batches += 1
        st.games += len(games)
        st.episodes += len(episodes)
        st.last_commit_ms = ms
        st.max_commit_ms = max(st.max_commit_ms, ms)
        acks = [item.ack for item in items if item.ack is not None]
        if acks:
            self._on_stored(acks)
        self._done(len(items))

    def _done(self, n: int) -> None:
        with self._lock:
            self._pending -= n
