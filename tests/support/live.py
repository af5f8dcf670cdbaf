"""A real ``demoshape serve`` in a subprocess on a free loopback port; the protocol helpers the tests use are
:mod:`demoshape.tools.play_client`'s (``recv_json`` is its ``recv`` with a 10 s timeout)."""

from __future__ import annotations

import atexit
import signal
import subprocess
import uuid
from pathlib import Path
from typing import Any

import httpx
from websockets.asyncio.client import ClientConnection

from demoshape.tools.devserver import free_port, start_server, wait_healthy
from demoshape.tools.play_client import open_game, recv, recv_type

FAST = {
    "DEMOSHAPE_TICK_RATE": "300",
    "DEMOSHAPE_MAX_MESSAGES_PER_SECOND": "1000",
    "DEMOSHAPE_SESSIONS_PER_MINUTE": "1000",
    "DEMOSHAPE_EMBEDDED_WORKER": "false",
}
"""Settings that let tests play whole games in seconds (and no job worker: the jobs tests turn it on)."""


_STARTED: list[subprocess.Popen[bytes]] = []
"""Every server a test started: whatever a failing test left running is killed when pytest exits."""


@atexit.register
def _kill_leftovers() -> None:
    for proc in _STARTED:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


class LiveServer:
    """``demoshape serve`` with its own researcher token and database (SQLite in ``data_dir`` by default).

    ``fast`` (the default) applies :data:`FAST`; the browser tests play at the real 30 Hz without it.
    """

    def __init__(
        self, data_dir: Path, database: str | None = None, env: dict[str, str] | None = None, fast: bool = True
    ) -> None:
        self.data_dir = data_dir
        self.database = database or f"sqlite:///{data_dir / 'demoshape.sqlite3'}"
        self.token = uuid.uuid4().hex
        self.env = {"DEMOSHAPE_RESEARCHER_TOKEN": self.token, **(FAST if fast else {}), **(env or {})}
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.ws_url = f"ws://127.0.0.1:{self.port}/api/play"
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self) -> LiveServer:
        self.data_dir.mkdir(parents=True, exist_ok=True)
        self.proc = start_server(self.data_dir, self.port, env=self.env, database=self.database)
        _STARTED.append(self.proc)
        return self

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc = None

    def kill(self) -> None:
        assert self.proc is not None
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait()
        self.proc = None

    def wait(self) -> None:
        wait_healthy(self.url, self.proc)

    def get(self, path: str, **params: Any) -> Any:
        """GET with the researcher token (people's data needs it); the JSON body of a 2xx answer."""
        r = httpx.get(f"{self.url}{path}", params=params, headers=self.researcher(), timeout=10.0)
        r.raise_for_status()
        return r.json()

    def client(self) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=30)

    def researcher(self) -> dict[str, str]:
        return {"Authorization": f"Bearer {self.token}"}

    def session(self, player: str = "tester", source: str = "human") -> dict[str, Any]:
        with self.client() as c:
            r = c.post("/api/sessions", json={"player": player, "source": source})
            assert r.status_code == 201, r.text
            return r.json()

    def play_url(self, session: dict[str, Any]) -> str:
        return f"{self.ws_url}?v=2&session={session['session_id']}&token={session['token']}"


async def recv_json(ws: ClientConnection, timeout: float = 10.0) -> dict[str, Any]:
    """The next message, read by the one protocol client (:mod:`demoshape.tools.play_client`)."""
    return await recv(ws, timeout)


__all__ = ["FAST", "LiveServer", "open_game", "recv_json", "recv_type"]
