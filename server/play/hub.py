"""The hub: every live game and socket of the server, the one ticker that drives them all, and the sessions.

One asyncio task, :meth:`Hub.run`, ticks every live game at the tick rate, applies at most one flap per game per
tick, and sends each game's new state as one pre-formatted text frame (:func:`demoshape.protocol.state_payload`).
Finished episodes go to the :class:`~demoshape.server.writer.Writer` thread; once committed, the player gets a
``stored`` message. Nothing here waits for the database. The sockets themselves are :mod:`.socket`'s; what their
messages do is :mod:`.messages`'.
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
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from fastapi import WebSocket
from sqlalchemy.orm import Session, sessionmaker

from demoshape import protocol
from demoshape.core.analysis import source_agent_space
from demoshape.core.flappy import Episode, Game, Physics
from demoshape.protocol import OverReason
from demoshape.server.instances import instance_name
from demoshape.server.play.live import WINDOW, LiveGame
from demoshape.server.play.ws_protocol import DIRECT_FRAMES
from demoshape.server.settings import Settings
from demoshape.server.writer import Writer
from demoshape.storage import data
from demoshape.storage.models import GameStatus

log = logging.getLogger("demoshape.play")

FULL_COLLECTION_AFTER = 100
"""Middle-generation collections between two full ones: Python's default is 10 (:meth:`Hub.start`)."""

TUBES_AHEAD = 3
"""Tube windows a client knows ahead of the bird (the next one and two more), enough to draw the screen."""


def _quantiles_ms(seconds: deque[float]) -> dict[str, float | None]:
    values = sorted(seconds)
    if not values:
        return {"p50": None, "p99": None, "max": None}
    pick = lambda q: round(values[min(len(values) - 1, int(q * len(values)))] * 1000, 3)  # noqa: E731
    return {"p50": pick(0.5), "p99": pick(0.99), "max": round(values[-1] * 1000, 3)}


def hash_token(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


@dataclass(frozen=True)
class SessionInfo:
    id: str
    player_id: int
    player: str
    source: str
    token_hash: str


class Connection:
    """One open play socket of one session."""

    __slots__ = ("_asgi_send", "allowance", "closed", "direct", "frames_via", "game", "last", "session", "ws")

    def __init__(self, ws: WebSocket, session: SessionInfo, rate: float) -> None:
        self.ws = ws
        # The ASGI send under Starlette's WebSocket.send, for servers that do not offer direct frames: skipping
        # the wrapper's state checks (the socket is known to be open here) is measurably cheaper.
        self._asgi_send = ws._send
        frames = ws.scope.get("extensions", {}).get(DIRECT_FRAMES)
        self.direct: Callable[[bytes], bool] | None = None if frames is None else frames.write_text
        """Writes one text frame straight to the transport (:mod:`.ws_protocol`); None: frames go through ASGI."""
        self.frames_via: str = "asgi" if frames is None else frames.frames_via
        """``sender_thread``, ``event_loop`` (direct frames) or ``asgi``."""
        self.session = session
        self.game: LiveGame | None = None
        self.allowance = rate
        self.last = time.monotonic()
        self.closed = False

    async def send(self, text: str) -> None:
        if self.closed:
            return
        if self.direct is not None:
            if not self.direct(text.encode()):
                self.closed = True  # closing, or dropped for not reading: the reading task cleans up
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
        self.instance = instance_name(settings)
        """This process's name on the games it plays (:mod:`demoshape.server.instances`)."""
        self.games: dict[str, LiveGame] = {}
        self.groups: list[dict[str, LiveGame]] = [{} for _ in range(settings.tick_groups)]
        """The live games in the groups the ticker takes in turn (:meth:`run`); each game is in one."""
        self.connections: set[Connection] = set()
        self.frames_via = "none"
        """How the newest socket's frames are written: ``sender_thread``, ``event_loop`` or ``asgi``."""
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
        self.late_seconds: deque[float] = deque(maxlen=10_000)
        """How late each group's tick started after its deadline (the loop was busy: reads, GC, the GIL)."""
        self._task: asyncio.Task[None] | None = None

    # --- lifecycle -------------------------------------------------------------------------------

    def start(self) -> None:
        # The writer thread holds the GIL while it builds a batch: hand it back to the ticker within 1 ms.
        sys.setswitchinterval(0.001)
        # Move what start-up made (modules, the app) out of the collector's way: full collections stay short.
        gc.collect()
        gc.freeze()
        # A full collection scans every live object: with 1,000 play sockets (their coroutine chains, protocol
        # objects, games) about 200,000, which takes 40-190 ms here, and the games' episodes (alive for seconds,
        # then freed by reference counting) brought one every ~8 s. Ten times fewer of them; the young
        # generations, which find the little cyclic garbage a server makes, run as often as before.
        young, middle, old = gc.get_threshold()
        gc.set_threshold(young, middle, max(old, FULL_COLLECTION_AFTER))
        self.writer.start()
        self._task = asyncio.get_running_loop().create_task(self.run(), name="demoshape-ticker")

    async def close_sockets(self) -> None:
        """The server is going away: every live game ends as ``server_stopped`` (its player gets the ``over``),
        then every play socket is closed with 1001. Run before the web server drops the connections (it would
        close them with 1012 and the games would end as ``disconnected``)."""
        for lg in list(self.games.values()):
            await lg.conn.send(self.end_game(lg, OverReason.SERVER_STOPPED))
        for conn in list(self.connections):
            with contextlib.suppress(Exception):
                await conn.ws.close(protocol.CLOSE_GOING_AWAY)
            conn.closed = True

    async def stop(self) -> None:
        await self.close_sockets()
        self._flush_acks_nowait()
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._task
        await asyncio.to_thread(self.writer.stop)

    def tick_ms(self) -> dict[str, float | None]:
        """The ticker's own work per tick (ms) over the last 10,000 ticks."""
        return _quantiles_ms(self.tick_seconds)

    def late_ms(self) -> dict[str, float | None]:
        """How late the groups' ticks started (ms) over the last 10,000."""
        return _quantiles_ms(self.late_seconds)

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
        with self.sessions.begin() as db:
            row = data.session_by_token_hash(db, h)
            if row is None:
                return None
            return SessionInfo(
                id=row.id, player_id=row.player_id, player=row.player.name, source=row.source, token_hash=h
            )

    # --- the ticker ------------------------------------------------------------------------------

    async def run(self) -> None:
        """Ticks every game at the tick rate, one group of games after the other: group ``i`` ticks ``i / N``
        of a period after group 0. Each game still ticks once per period, but the frames of a tick go out in
        ``N`` bursts rather than one, the players' flaps are read between them, and a flap waits for the work
        of its own group only, not of every game (``docs/operations.md``, "How many games")."""
        loop = asyncio.get_running_loop()
        period = 1.0 / self.settings.tick_rate
        groups = self.groups
        step = period / len(groups)
        deadline = loop.time()
        last_housekeeping = deadline
        turn = 0
        work = 0.0
        while True:
            deadline += step
            delay = deadline - loop.time()
            # Always yield, even when late: the sockets' reads (the players' flaps) run between the groups.
            await asyncio.sleep(max(delay, 0.0))
            self.late_seconds.append(max(0.0, loop.time() - deadline))
            if delay < -5 * period:  # far behind (the machine stalled): skip ticks rather than burst
                self.late_ticks += int(-delay / period)
                deadline = loop.time()
            start = time.perf_counter()
            try:
                await self._tick_all(groups[turn])
                if turn == len(groups) - 1:  # once a tick: fewer, bigger transactions, and fewer GIL hand-offs
                    self.writer.hand_over()
                await self._flush_acks()
                now = loop.time()
                if now - last_housekeeping > 1.0:
                    last_housekeeping = now
                    self._housekeeping()
            except Exception:  # never let one bad game stop the others
                log.exception("tick failed")
            work += time.perf_counter() - start
            turn += 1
            if turn == len(groups):
                turn = 0
                self.tick_seconds.append(work)
                work = 0.0
                self.ticks += 1

    async def _tick_all(self, games: dict[str, LiveGame]) -> None:
        # The hot loop: one tick of every game of a group, each game's frames handed to its socket at once. The
        # window costs a clock increment and a look at the oldest pending episode; a finished episode (every 80
        # ticks) and a finality go the slow way.
        later: list[tuple[Connection, str]] = []  # for sockets without direct frames (another ASGI server)
        state_payload = protocol.state_payload
        window = WINDOW
        for lg in list(games.values()):
            if lg.paused:
                continue
            g = lg.game
            now = lg.now + 1
            lg.now = now
            pending = lg.pending
            final = None
            crash_final = False
            frame = None
            if g.over:  # crashed, not final yet: only the clock runs (a late flap may still undo the crash)
                if pending[0].t[-1] + window <= now:
                    final, crash_final = self._finalize(lg)
            else:
                flap = lg.want_flap
                if flap:
                    lg.want_flap = False
                if lg.planned and now - 1 in lg.planned:
                    lg.planned.discard(now - 1)
                    flap = True
                done = g.advance(flap)
                tube = None
                if done is not None:
                    lg.finished(done, g.over)
                    if lg.tube_due is not None:
                        k = lg.tube_due
                        lg.tube_due = None
                        tube = (k, g.course.right_edge(k), g.course.window_middle(k))
                if pending and pending[0].t[-1] + window <= now:
                    final, crash_final = self._finalize(lg)
                ep = None if final is None else (final.index, final.success)
                frame = state_payload(g.t, g.x, g.y, g.v, g.tube, g.tube_middle, flap, ep, tube, g.over, lg.last_stamp)
            end = None
            if crash_final:
                end = self.over(lg, OverReason.CRASHED)
            elif now >= lg.stop_at:  # the tick limit, or a stamped end
                end = self.end_game(lg, lg.stop_reason)
            conn = lg.conn
            direct = conn.direct
            if direct is None:
                if frame is not None:
                    later.append((conn, frame.decode()))
                if end is not None:
                    later.append((conn, end))
            elif not conn.closed:
                ok = frame is None or direct(frame)
                if ok and end is not None:
                    ok = direct(end.encode())
                if not ok:
                    conn.closed = True  # closing, or dropped for not reading: the reading task cleans up
        for conn, text in later:
            await conn.send(text)

    def _finalize(self, lg: LiveGame) -> tuple[Episode | None, bool]:
        """Stores the episodes that became final on this tick; the last of them, and whether it was the crash
        (then the game is over)."""
        last = None
        while (e := lg.final()) is not None:
            last = e
            if lg.game.over and e is lg.game.current:
                self._store(lg, e, status=GameStatus.OVER, reason=OverReason.CRASHED)
                return e, True
            self._store(lg, e)
        return last, False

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
                protocol.error_frame(
                    protocol.STORAGE_UNAVAILABLE,
                    f"the database is unavailable: game {game_id} could not be stored past its last "
                    "stored episode and has ended; start a new game in a moment",
                )
            )
            if lg is not None:
                await conn.send(self.over(lg, OverReason.STORAGE_ERROR))

    def _flush_acks_nowait(self) -> None:
        self._acks.clear()

    def _housekeeping(self) -> None:
        now = time.monotonic()
        for lg in list(self.games.values()):
            if lg.paused and now - lg.paused_at > self.settings.pause_timeout:
                text = self.end_game(lg, OverReason.PAUSE_TIMEOUT)
                asyncio.get_running_loop().create_task(lg.conn.send(text))

    # --- games -----------------------------------------------------------------------------------

    def new_game(self, conn: Connection) -> LiveGame:
        game_id = uuid.uuid4().hex
        seed = secrets.randbits(63)
        lg = LiveGame(
            conn, Game(seed, self.physics), game_id, revealed=TUBES_AHEAD - 1, stop_at=self.settings.max_game_ticks
        )
        info = conn.session
        self.writer.hold(
            data.NewGame(
                game_id=game_id,
                session_id=info.id,
                player_id=info.player_id,
                source=info.source,
                seed=seed,
                physics=self.physics.to_dict(),
                server_instance=self.instance,
            )
        )
        self.games[game_id] = lg
        lg.group = min(range(len(self.groups)), key=lambda i: len(self.groups[i]))
        self.groups[lg.group][game_id] = lg
        conn.game = lg
        return lg

    def game_message(self, lg: LiveGame) -> str:
        g = lg.game
        tubes = [[k, g.course.right_edge(k), g.course.window_middle(k)] for k in range(TUBES_AHEAD)]
        st = g.state
        return protocol.game_frame(
            lg.game_id, g.seed, g.physics.to_dict(), self.settings.tick_rate, tubes, st.t, st.x, st.y, st.v
        )

    def _store(self, lg: LiveGame, e: Episode, status: str | None = None, reason: str | None = None) -> None:
        """Hands a final episode to the writer, with the input log up to its end (never rewritten: nothing
        before a final episode's end can change)."""
        self.episodes_finished += 1
        lg.episodes += 1
        lg.successes += e.success
        game_id = lg.game_id
        end = e.t[-1]
        ack = protocol.stored_frame(
            game_id, data.episode_id(game_id, e.index), e.index, e.success, e.complete, e.length
        )
        record = data.FinishedEpisode(
            game_id=game_id,
            episode=e,
            flap_ticks=lg.log_until(end),
            n_ticks=end,
            status=status,
            end_reason=reason,
            meta=lg.meta() if status else None,
        )
        self.writer.hold(record, ack=(lg.conn, ack))

    def over(self, lg: LiveGame, reason: str) -> str:
        """Drops a game that is over; its ``over`` frame."""
        self.games.pop(lg.game_id, None)
        self.groups[lg.group].pop(lg.game_id, None)
        if lg.conn.game is lg:
            lg.conn.game = None
        return protocol.over_frame(lg.game_id, reason, lg.game.state.t, lg.episodes, lg.successes)

    def end_game(self, lg: LiveGame, reason: str) -> str:
        """Ends a game from outside: every pending episode is final now (no flap can come any more); the episode
        in flight is stored as incomplete and unsuccessful. A crash not yet final is final now (``crashed``)."""
        g = lg.game
        while lg.pending:
            e = lg.pending.popleft()
            if g.over and e is g.current:
                self._store(lg, e, status=GameStatus.OVER, reason=OverReason.CRASHED)
                return self.over(lg, OverReason.CRASHED)
            self._store(lg, e)
        cut = g.abandon()
        if cut is not None:
            g.episodes.clear()
            self._store(lg, cut, status=GameStatus.ENDED, reason=reason)
        return self.over(lg, reason)

    def forget_sessions(self, session_ids: set[str]) -> list[Connection]:
        """A withdrawal: these sessions' tokens are forgotten and their live games dropped without storing the
        episode in flight; returns their open sockets, for the caller to close."""
        for h in [h for h, info in self._tokens.items() if info.id in session_ids]:
            del self._tokens[h]
        conns = [c for c in self.connections if c.session.id in session_ids]
        for c in conns:
            if c.game is not None:
                self.over(c.game, OverReason.ENDED)
            c.closed = True
        return conns
