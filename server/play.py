"""The play protocol (``docs/protocol.md``): one ticker drives every live game; sockets carry key presses.

Each socket has a task that reads the client's messages (``start``, ``flap``, ``pause``, ``resume``, ``end``,
``ping``) and flips flags on its game. One asyncio task, :meth:`Hub.run`, ticks every live game at the tick
rate, applies at most one flap per game per tick, and sends each game's new state as one pre-formatted text
frame. Finished episodes go to the :class:`~server.writer.Writer` thread; once committed, the player gets a
``stored`` message. Nothing here waits for the database.
"""

from __future__ import annotations

import asyncio
import contextlib
import gc
import hashlib
import logging
import secrets
import sys
import time
import uuid
from collections import deque
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlsplit

import orjson
from fastapi import APIRouter, WebSocket
from sqlalchemy.orm import Session, sessionmaker
from starlette.websockets import WebSocketState

from demoshape.core.analysis import source_agent_space
from demoshape.core.flappy import Episode, Game, Physics
from demoshape.server.settings import Settings
from demoshape.server.writer import Writer
from demoshape.storage import data

log = logging.getLogger("demoshape.play")

TUBES_AHEAD = 3
"""Tube windows a client knows ahead of the bird (the next one and two more), enough to draw the screen."""

CLOSE_GOING_AWAY = 1001
CLOSE_MESSAGE_TOO_BIG = 1009
CLOSE_TRY_AGAIN = 1013
CLOSE_UNAUTHORIZED = 4401
CLOSE_FORBIDDEN = 4403
CLOSE_FLOOD = 4429


def hash_token(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


def _j(obj: Any) -> str:
    return orjson.dumps(obj).decode()


@dataclass(frozen=True)
class SessionInfo:
    id: str
    player_id: int
    player: str
    source: str
    token_hash: str


class LiveGame:
    __slots__ = ("conn", "episodes", "game", "game_id", "paused", "paused_at", "successes", "want_flap")

    def __init__(self, conn: Connection, game: Game, game_id: str) -> None:
        self.conn = conn
        self.game = game
        self.game_id = game_id
        self.want_flap = False
        self.episodes = 0
        self.successes = 0
        self.paused = False
        self.paused_at = 0.0


class Connection:
    """One open play socket of one session."""

    __slots__ = ("_asgi_send", "allowance", "closed", "game", "last", "session", "ws")

    def __init__(self, ws: WebSocket, session: SessionInfo, rate: float) -> None:
        self.ws = ws
        # The ASGI send under Starlette's WebSocket.send: the ticker sends one frame per game per tick, and
        # skipping the wrapper's state checks (the socket is known to be open here) is measurably cheaper.
        self._asgi_send = ws._send
        self.session = session
        self.game: LiveGame | None = None
        self.allowance = rate
        self.last = time.monotonic()
        self.closed = False

    async def send(self, text: str) -> None:
        if self.closed:
            return
        try:
            await self._asgi_send({"type": "websocket.send", "text": text})
        except Exception:  # the peer went away; the reading task cleans up
            self.closed = True


class Hub:
    """Every live game and socket of the server, the ticker, and the hand-off to the writer."""

    def __init__(self, settings: Settings, sessions: sessionmaker[Session]) -> None:
        self.settings = settings
        self.sessions = sessions
        self.physics = Physics(tick_rate=settings.tick_rate)
        self.beacons = source_agent_space(self.physics).to_list()
        """The source task's agent space, for the page's overlay (the analyses use the same beacons)."""
        self.games: dict[str, LiveGame] = {}
        self.connections: set[Connection] = set()
        self._acks: deque[tuple[Connection, str]] = deque()
        self._tokens: dict[str, SessionInfo] = {}
        self.allowed_origins = settings.allowed_origin_list()
        self._failed: deque[tuple[str, Any]] = deque()
        self.storage_failures = 0
        self.writer = Writer(sessions, self._acks.extend, batch=settings.writer_batch, on_failed=self._failed.extend)
        self.ticks = 0
        self.late_ticks = 0
        self.episodes_finished = 0
        self.tick_seconds: deque[float] = deque(maxlen=10_000)
        self._task: asyncio.Task[None] | None = None

    # --- lifecycle -------------------------------------------------------------------------------

    def start(self) -> None:
        # The writer thread holds the GIL while it builds a batch: hand it back to the ticker within 1 ms.
        sys.setswitchinterval(0.001)
        # Move what start-up made (modules, the app) out of the collector's way: full collections stay short.
        gc.collect()
        gc.freeze()
        self.writer.start()
        self._task = asyncio.get_running_loop().create_task(self.run(), name="demoshape-ticker")

    async def stop(self) -> None:
        for lg in list(self.games.values()):
            self._end_game(lg, "server_stopped")
        self._flush_acks_nowait()
        for conn in list(self.connections):
            with contextlib.suppress(Exception):
                await conn.ws.close(CLOSE_GOING_AWAY)
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._task
        await asyncio.to_thread(self.writer.stop)

    def tick_ms(self) -> dict[str, float | None]:
        """The ticker's own work per tick (ms) over the last 10,000 ticks."""
        values = sorted(self.tick_seconds)
        if not values:
            return {"p50": None, "p99": None, "max": None}
        pick = lambda q: round(values[min(len(values) - 1, int(q * len(values)))] * 1000, 3)  # noqa: E731
        return {"p50": pick(0.5), "p99": pick(0.99), "max": round(values[-1] * 1000, 3)}

    def remember(self, info: SessionInfo) -> None:
        self._tokens[info.token_hash] = info

    async def session_for(self, token: str) -> SessionInfo | None:
        h = hash_token(token)
        info = self._tokens.get(h)
        if info is None:
            info = await asyncio.to_thread(self._lookup, h)
            if info is not None:
                self._tokens[h] = info
        return info

    def _lookup(self, h: str) -> SessionInfo | None:
        with self.sessions() as db:
            row = data.session_by_token_hash(db, h)
            if row is None:
                return None
            return SessionInfo(
                id=row.id, player_id=row.player_id, player=row.player.name, source=row.source, token_hash=h
            )

    # --- the ticker ------------------------------------------------------------------------------

    async def run(self) -> None:
        loop = asyncio.get_running_loop()
        period = 1.0 / self.settings.tick_rate
        deadline = loop.time()
        last_housekeeping = deadline
        while True:
            deadline += period
            delay = deadline - loop.time()
            if delay > 0:
                await asyncio.sleep(delay)
            elif delay < -5 * period:  # far behind (the machine stalled): skip ticks rather than burst
                self.late_ticks += int(-delay / period)
                deadline = loop.time()
            start = time.perf_counter()
            try:
                await self._tick_all()
                await self._flush_acks()
                now = loop.time()
                if now - last_housekeeping > 1.0:
                    last_housekeeping = now
                    self._housekeeping()
            except Exception:  # never let one bad game stop the others
                log.exception("tick failed")
            self.tick_seconds.append(time.perf_counter() - start)
            self.ticks += 1

    async def _tick_all(self) -> None:
        out: list[tuple[Connection, str]] = []
        max_ticks = self.settings.max_game_ticks
        for lg in list(self.games.values()):
            if lg.paused:
                continue
            flap = lg.want_flap
            lg.want_flap = False
            g = lg.game
            res = g.tick(flap)
            s = res.state
            extra = ""
            if res.finished is not None:
                e = res.finished
                extra = f',"ep":[{e.index},{"true" if e.success else "false"}]'
                if res.game_over:
                    self._store(lg, e, status="over", reason="crashed")
                else:
                    self._store(lg, e)
                    k = g.tube + TUBES_AHEAD - 1
                    extra += f',"tube":[{k},{g.course.right_edge(k)},{g.course.window_middle(k)!r}]'
            if res.game_over:
                extra += ',"over":"crashed"'
            out.append(
                (
                    lg.conn,
                    f'{{"type":"state","t":{s.t},"x":{s.x!r},"y":{s.y!r},"v":{s.v!r},'
                    f'"k":{g.tube},"m":{g.course.window_middle(g.tube)!r},"f":{int(flap)}{extra}}}',
                )
            )
            if res.game_over:
                out.append((lg.conn, self._over(lg, "crashed")))
            elif s.t >= max_ticks:
                out.append((lg.conn, self._end_game(lg, "tick_limit")))
        for conn, text in out:
            await conn.send(text)

    async def _flush_acks(self) -> None:
        acks = self._acks
        while acks:
            conn, text = acks.popleft()
            await conn.send(text)
        if self._failed:
            await self._storage_failed()

    async def _storage_failed(self) -> None:
        """Writes the writer gave up on (the database is gone): each game concerned ends now with a clear error,
        and no more of it is written (see :mod:`server.writer`)."""
        told: set[tuple[int, str]] = set()
        while self._failed:
            game_id, ack = self._failed.popleft()
            self.storage_failures += 1
            lg = self.games.get(game_id)
            conn = lg.conn if lg is not None else (ack[0] if ack is not None else None)
            if conn is None or (id(conn), game_id) in told:
                continue
            told.add((id(conn), game_id))
            await conn.send(
                _error(
                    "storage_unavailable",
                    f"the database is unavailable: game {game_id} could not be stored past its last "
                    "stored episode and has ended; start a new game in a moment",
                )
            )
            if lg is not None:
                await conn.send(self._over(lg, "storage_error"))

    def _flush_acks_nowait(self) -> None:
        self._acks.clear()

    def _housekeeping(self) -> None:
        now = time.monotonic()
        for lg in list(self.games.values()):
            if lg.paused and now - lg.paused_at > self.settings.pause_timeout:
                text = self._end_game(lg, "pause_timeout")
                asyncio.get_running_loop().create_task(lg.conn.send(text))

    # --- games -----------------------------------------------------------------------------------

    def new_game(self, conn: Connection) -> LiveGame:
        game_id = uuid.uuid4().hex
        seed = secrets.randbits(63)
        lg = LiveGame(conn, Game(seed, self.physics), game_id)
        info = conn.session
        self.writer.submit(
            data.NewGame(
                game_id=game_id,
                session_id=info.id,
                player_id=info.player_id,
                source=info.source,
                seed=seed,
                physics=self.physics.to_dict(),
            )
        )
        self.games[game_id] = lg
        conn.game = lg
        return lg

    def game_message(self, lg: LiveGame) -> str:
        g = lg.game
        tubes = [[k, g.course.right_edge(k), g.course.window_middle(k)] for k in range(TUBES_AHEAD)]
        return _j(
            {
                "type": "game",
                "game_id": lg.game_id,
                "seed": g.seed,
                "physics": g.physics.to_dict(),
                "tick_rate": self.settings.tick_rate,
                "tubes": tubes,
                "state": {"t": g.state.t, "x": g.state.x, "y": g.state.y, "v": g.state.v},
            }
        )

    def _store(self, lg: LiveGame, e: Episode, status: str | None = None, reason: str | None = None) -> None:
        self.episodes_finished += 1
        lg.episodes += 1
        lg.successes += e.success
        # The server keeps no history: the finished episode now belongs to the writer. Dropping it from the
        # game keeps memory flat and the garbage collector's passes short however long a game lasts.
        lg.game.episodes.clear()
        game_id = lg.game_id
        flaps = list(lg.game.flap_ticks)
        n_ticks = lg.game.state.t
        ack = _j(
            {
                "type": "stored",
                "game_id": game_id,
                "episode_id": data.episode_id(game_id, e.index),
                "index": e.index,
                "success": e.success,
                "complete": e.complete,
                "length": e.length,
            }
        )

        record = data.FinishedEpisode(
            game_id=game_id, episode=e, flap_ticks=flaps, n_ticks=n_ticks, status=status, end_reason=reason
        )
        self.writer.submit(record, ack=(lg.conn, ack))

    def _over(self, lg: LiveGame, reason: str) -> str:
        self.games.pop(lg.game_id, None)
        if lg.conn.game is lg:
            lg.conn.game = None
        g = lg.game
        return _j(
            {
                "type": "over",
                "game_id": lg.game_id,
                "reason": reason,
                "ticks": g.state.t,
                "episodes": lg.episodes,
                "successes": lg.successes,
            }
        )

    def _end_game(self, lg: LiveGame, reason: str) -> str:
        """Ends a game from outside: the episode in flight is stored as incomplete and unsuccessful."""
        e = lg.game.abandon()
        if e is not None:
            self._store(lg, e, status="ended", reason=reason)
        return self._over(lg, reason)

    # --- one socket ------------------------------------------------------------------------------

    async def serve_socket(self, ws: WebSocket) -> None:
        await ws.accept()
        origin = ws.headers.get("origin")
        if origin is not None and not origin_allowed(origin, ws.headers.get("host"), self.allowed_origins):
            await _refuse(
                ws,
                CLOSE_FORBIDDEN,
                "forbidden_origin",
                "pages from this origin may not play here (DEMOSHAPE_ALLOWED_ORIGINS)",
            )
            return
        token = ws.query_params.get("token")
        wanted = ws.query_params.get("session")
        if not token:
            await _refuse(ws, CLOSE_UNAUTHORIZED, "missing_token", "connect with ?session=<id>&token=<token>")
            return
        try:
            info = await self.session_for(token)
        except Exception as exc:  # the database is gone and the session is not cached
            log.warning("session lookup failed: %s", type(exc).__name__)
            await _refuse(ws, CLOSE_TRY_AGAIN, "storage_unavailable", "the database is unavailable; try again shortly")
            return
        if info is None:
            await _refuse(ws, CLOSE_UNAUTHORIZED, "invalid_token", "the token belongs to no session")
            return
        if wanted is not None and wanted != info.id:
            await _refuse(ws, CLOSE_FORBIDDEN, "wrong_session", f"the token belongs to another session than {wanted!r}")
            return
        rate = self.settings.max_messages_per_second
        conn = Connection(ws, info, rate)
        self.connections.add(conn)
        limits = {"max_message_bytes": self.settings.max_message_bytes, "max_messages_per_second": rate}
        await conn.send(
            _j(
                {
                    "type": "hello",
                    "session_id": info.id,
                    "player": info.player,
                    "tick_rate": self.settings.tick_rate,
                    "physics": self.physics.to_dict(),
                    "beacons": self.beacons,
                    "limits": limits,
                }
            )
        )
        try:
            await self._read_loop(conn, rate)
        finally:
            conn.closed = True
            self.connections.discard(conn)
            if conn.game is not None:
                self._end_game(conn.game, "disconnected")

    async def _read_loop(self, conn: Connection, rate: float) -> None:
        ws = conn.ws
        max_bytes = self.settings.max_message_bytes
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
                    CLOSE_MESSAGE_TOO_BIG,
                    "message_too_big",
                    f"messages are at most {max_bytes} bytes, got {len(raw)}",
                )
                return
            now = time.monotonic()
            conn.allowance = min(rate, conn.allowance + (now - conn.last) * rate)
            conn.last = now
            if conn.allowance < 1.0:
                await _refuse(ws, CLOSE_FLOOD, "flood", f"more than {rate:g} messages per second")
                return
            conn.allowance -= 1.0
            reply = self._handle(conn, raw)
            if reply is not None:
                await conn.send(reply)

    def _handle(self, conn: Connection, raw: str | bytes) -> str | None:
        try:
            msg = orjson.loads(raw)
        except orjson.JSONDecodeError as exc:
            return _error("bad_json", f"not valid JSON: {exc}")
        if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
            return _error("bad_message", 'expected an object with a string "type"')
        kind = msg["type"]
        lg = conn.game
        if kind == "flap":
            if lg is None:
                return _error("no_game", "send start first")
            if lg.paused:
                return _error("paused", "the game is paused; send resume first")
            lg.want_flap = True
            return None
        if kind == "start":
            if lg is not None:
                return _error("game_in_progress", "end the game in progress first")
            return self.game_message(self.new_game(conn))
        if kind == "ping":
            ident = msg.get("id")
            return _j(
                {
                    "type": "pong",
                    "id": ident if isinstance(ident, int | str) else None,
                    "t": None if lg is None else lg.game.state.t,
                }
            )
        if kind in ("pause", "resume", "end"):
            if lg is None:
                return _error("no_game", f"{kind} needs a game in progress")
            if kind == "end":
                return self._end_game(lg, "ended")
            lg.paused = kind == "pause"
            lg.paused_at = time.monotonic()
            lg.want_flap = False
            return _j({"type": "paused" if lg.paused else "resumed", "game_id": lg.game_id, "t": lg.game.state.t})
        return _error(
            "unknown_type",
            f"unknown message type {kind[:40]!r}; expected one of start, flap, pause, resume, end, ping",
        )


def origin_allowed(origin: str, host: str | None, allowed: list[str] | None) -> bool:
    """Whether a page from ``origin`` may open a play socket: one of ``allowed`` (``*``: any), or, when no list
    is configured, the same host and port as the request's ``Host``."""
    origin = origin.strip().rstrip("/").lower()
    if allowed is not None:
        return "*" in allowed or origin in allowed
    if host is None:
        return False
    return urlsplit(origin).netloc == host.strip().lower()


def _error(code: str, message: str) -> str:
    return _j({"type": "error", "error": {"code": code, "message": message}})


async def _refuse(ws: WebSocket, close_code: int, code: str, message: str) -> None:
    with contextlib.suppress(Exception):
        if ws.application_state == WebSocketState.CONNECTED:
            await ws.send_text(_error(code, message))
            await ws.close(close_code, reason=code)


router = APIRouter()


@router.websocket("/api/play")
async def play_socket(ws: WebSocket) -> None:
    hub: Hub = ws.app.state.hub
    await hub.serve_socket(ws)
