"""This process's liveness record, for several ``serve`` processes on one database (``storage.instances``).

At start-up (before the ticker runs) the process registers its instance name and marks the games no live process
plays; then a daemon thread refreshes ``last_seen`` every ``instance_heartbeat_seconds`` and marks the games of
instances gone stale. The thread only waits on the database (which releases the GIL): the ticker never waits for it.
"""

from __future__ import annotations

import functools
import hashlib
import logging
import os
import socket
import threading
import time

from sqlalchemy.orm import Session, sessionmaker

from demoshape.server.settings import Settings
from demoshape.storage import instances
from demoshape.storage.db import key_length
from demoshape.storage.models import ServerInstance

log = logging.getLogger("demoshape.instances")

NAME_LENGTH = key_length(ServerInstance) or 64


def instance_name(settings: Settings) -> str:
    """``settings.instance`` (``serve`` always sets it), else ``<host>:<pid>`` (an app made in-process): unique
    per live process. Shortened to the column's 64 characters, with a hash so long names stay distinct."""
    return _fit(settings.instance or _host_pid())


@functools.cache
def _host_pid() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


@functools.cache
def _fit(name: str) -> str:
    if len(name) <= NAME_LENGTH:
        return name
    return name[: NAME_LENGTH - 9] + "~" + hashlib.sha256(name.encode()).hexdigest()[:8]


class Liveness:
    """Registers this process, beats, and sweeps the games of dead ones."""

    def __init__(self, settings: Settings, sessions: sessionmaker[Session]) -> None:
        self.name = instance_name(settings)
        self.host = socket.gethostname()[:255]
        self.pid = os.getpid()
        self.heartbeat = settings.instance_heartbeat_seconds
        self.stale = settings.instance_stale_seconds
        self._sessions = sessions
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="demoshape-liveness", daemon=True)
        self._answering_since: float | None = None
        self.beats = 0
        self.swept = 0
        """Games of other instances this process marked interrupted (at start-up and since)."""

    def start(self) -> instances.Swept:
        """Registers and sweeps (synchronously: before the first game), then starts the heartbeat thread."""
        with self._sessions.begin() as db:
            now = instances.database_now(db)
            found = instances.register(db, self.name, self.host, self.pid, now, self.stale)
            swept = instances.sweep_at_start(db, self.name, now, self.stale)
        if found.previous_alive:
            log.warning(
                "instance %r was seen alive as another process less than %.0f s ago: if one still runs under this "
                "name, give each process its own --instance (its live games were just marked interrupted)",
                self.name,
                self.stale,
            )
        if swept.total:
            log.warning(
                "marked interrupted the games left playing: %d by this instance's previous run, %d by dead "
                "instances, %d stored before instances were recorded",
                swept.own,
                swept.dead,
                swept.legacy,
            )
        self.swept += swept.dead + swept.legacy
        self._answering_since = time.monotonic()
        self._thread.start()
        return swept

    def stop(self) -> None:
        """Ends the thread; marks what of this process's games still says ``playing`` and deletes its row."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(self.heartbeat + 30)
        try:
            with self._sessions.begin() as db:
                left = instances.forget(db, self.name, instances.database_now(db))
            if left:
                log.warning("%d games of this process were still playing as it stopped: marked interrupted", left)
        except Exception as exc:  # the database is gone: the next start of this name, or a peer, marks them
            log.warning("could not remove this instance's liveness row: %s", type(exc).__name__)

    def _run(self) -> None:
        while not self._stop.wait(self.heartbeat):
            try:
                self._beat()
            except Exception as exc:  # the database does not answer: beat again later, sweep nobody meanwhile
                self._answering_since = None
                log.warning("liveness beat failed: %s", type(exc).__name__)

    def _beat(self) -> None:
        """One beat; and a sweep, once this process's own beats have gone through for a whole stale threshold
        (after the database was unreachable, every live peer needs that long to beat again: none is taken for
        dead meanwhile)."""
        marked: dict[str, int] = {}
        with self._sessions.begin() as db:
            now = instances.database_now(db)
            instances.beat(db, self.name, self.host, self.pid, now)
            if self._answering_since is None:
                self._answering_since = time.monotonic()
            if time.monotonic() - self._answering_since >= self.stale:
                marked = instances.sweep_dead(db, self.name, now, self.stale)
        self.beats += 1
        for name, n in marked.items():
            log.warning("instance %r went stale (no beat for %.0f s): marked %d games interrupted", name, self.stale, n)
            self.swept += n
