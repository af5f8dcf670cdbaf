"""The single database writer: a thread that drains a queue and commits writes in batches.

The ticker never touches the database. It holds each write (a new game, a finished episode) with
:meth:`Writer.hold`, which only appends to a list, and hands the list to the thread once per tick
(:meth:`Writer.hand_over`); the thread groups whatever is waiting into one transaction of a few executemany
statements (:func:`storage.data.write_batch`) and commits it, so an episode is committed within a tick or two
of its end. After the commit the acknowledgements go back to the
event loop (``on_stored``), which tells the players.

When the database is gone (PostgreSQL restarting, a lost connection) a batch is retried for about 1.5 s, then
given up: its items go to ``on_failed``, and every game with a failed write is *poisoned*: its later writes are
dropped (so no game is ever stored with a hole in its episodes) and, once the database answers again, its row
is marked ``interrupted`` with end reason ``storage_error``. What is stored always replays.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from sqlalchemy.exc import DBAPIError
from sqlalchemy.orm import Session, sessionmaker

from demoshape.storage import data

log = logging.getLogger("demoshape.writer")

Record = data.NewGame | data.FinishedEpisode
RETRIES = 5
RETRY_SLEEP = 0.05
"""The first retry waits 50 ms, each next one twice as long: about 1.5 s in all before a batch is given up."""


def _is_connection_error(exc: Exception) -> bool:
    return isinstance(exc, DBAPIError) and (
        exc.connection_invalidated
        or "OperationalError" in type(exc).__name__
        or type(exc.orig).__name__ in ("OperationalError", "InterfaceError")
    )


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
    def __init__(
        self,
        sessions: sessionmaker[Session],
        on_stored: Callable[[list[Any]], None],
        batch: int = 256,
        on_failed: Callable[[list[tuple[str, Any]]], None] | None = None,
    ) -> None:
        self._sessions = sessions
        self._on_stored = on_stored
        self._on_failed = on_failed or (lambda _: None)
        self._poisoned: set[str] = set()
        """Games with a failed write: their later writes are dropped."""
        self._to_mark: set[str] = set()
        """Poisoned games whose row still says ``playing``: marked on the next successful transaction."""
        self._batch = batch
        self._queue: queue.SimpleQueue[list[_Item] | None] = queue.SimpleQueue()
        self._held: list[_Item] = []
        """Items held by the event loop's thread until :meth:`hand_over`."""
        self._thread = threading.Thread(target=self._run, name="demoshape-writer", daemon=True)
        self.stats = WriterStats()
        # Two counters, each written by one thread only (no lock: a lock taken on every write made the ticker
        # wait for the writer thread's GIL turn whenever the two met on it).
        self._submitted = 0
        self._written = 0

    def start(self) -> None:
        self._thread.start()

    def hold(self, record: Record, ack: Any = None) -> None:
        """Queues a write without waking the thread; ``ack`` is handed to ``on_stored`` once it is committed.
        The item waits for the next :meth:`hand_over`: the ticker hands over once per tick (waking the thread for
        each item made the ticker wait for the GIL each time)."""
        self._submitted += 1
        self._held.append(_Item(record, ack))

    def hand_over(self) -> None:
        """Passes the held items to the thread (one wake-up)."""
        if self._held:
            items, self._held = self._held, []
            self._queue.put(items)

    def pending(self) -> int:
        return self._submitted - self._written

    def stop(self, timeout: float = 60.0) -> None:
        """Writes everything queued (and held) so far, then ends the thread."""
        self.hand_over()
        self._queue.put(None)
        self._thread.join(timeout)

    def _run(self) -> None:
        stopping = False
        while not stopping:
            first = self._queue.get()
            if first is None:
                break
            items = list(first)
            while len(items) < self._batch:
                try:
                    nxt = self._queue.get_nowait()
                except queue.Empty:
                    break
                if nxt is None:
                    stopping = True
                    break
                items.extend(nxt)
            for at in range(0, len(items), self._batch):
                self._write(items[at : at + self._batch])

    def _write(self, items: list[_Item]) -> None:
        start = time.perf_counter()
        dropped = [i for i in items if i.record.game_id in self._poisoned]
        if dropped:
            items = [i for i in items if i.record.game_id not in self._poisoned]
            self.stats.failures += len(dropped)
            self._done(len(dropped))
            if not items:
                return
        games = [i.record for i in items if isinstance(i.record, data.NewGame)]
        episodes = [i.record for i in items if isinstance(i.record, data.FinishedEpisode)]
        lost_connection = False
        for attempt in range(RETRIES):
            try:
                with self._sessions.begin() as db:
                    if self._to_mark:
                        data.mark_failed(db, self._to_mark)
                    data.write_batch(db, games, episodes)
                self._to_mark.clear()
                break
            except Exception as exc:  # a locked or lost database: retry, then give up (or isolate the bad item)
                lost_connection = _is_connection_error(exc)
                log.warning("write of %d items failed (attempt %d): %s", len(items), attempt + 1, type(exc).__name__)
                time.sleep(RETRY_SLEEP * 2**attempt)
        else:
            if len(items) > 1 and not lost_connection:
                for item in items:
                    self._write([item])
                return
            self._fail(items)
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

    def _fail(self, items: list[_Item]) -> None:
        ids = sorted({i.record.game_id for i in items})
        log.error("gave up writing %d items of %d games: the database does not answer", len(items), len(ids))
        self._poisoned.update(ids)
        self._to_mark.update(ids)
        self.stats.failures += len(items)
        self._on_failed([(i.record.game_id, i.ack) for i in items])
        self._done(len(items))

    def _done(self, n: int) -> None:
        self._written += n
