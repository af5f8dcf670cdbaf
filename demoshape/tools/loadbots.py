"""The load bots: hundreds of players in one process, each the demonstrator's policy on its own socket, some of
them misbehaving; :func:`run_load` runs them against a server and returns what they saw. The soak
(:mod:`.soak`) and the server benchmark (:mod:`.server_bench`) are built on them.

A well-behaved bot plays game after game. A misbehaving one takes turns at four faults: *flood* (a burst of
messages, closed with 4429), *garbage* (bad JSON, unknown types, binary junk between flaps), *drop* (the TCP
connection cut mid-episode) and *reconnect* (a normal close mid-episode, then a new socket at once).

The bots are raw sockets (:func:`~demoshape.tools.play_client.open_raw`) in one uvloop process: a state costs a
bot a few microseconds (one frame parse, one :func:`demoshape.protocol.parse`, one decision of the
:class:`~demoshape.core.demonstrator.Demonstrator`; a ``flap`` is stamped with the tick of the state it answers).
"""

from __future__ import annotations

import asyncio
import contextlib
import random
import time
import uuid
from dataclasses import dataclass, field
from typing import Any

from demoshape import protocol
from demoshape.core.demonstrator import Demonstrator, Skill, View
from demoshape.core.flappy import Physics
from demoshape.tools.play_client import END_FRAME, START_FRAME, create_session, flap_frame, open_raw, play_url
from demoshape.tools.wsclient import OP_BINARY, RawSocket, frame

FAULTS = ("flood", "garbage", "drop", "reconnect")
FLOOD_FRAME = frame(protocol.FLAP.encode())
"""What a flooding bot sends: the same (unstamped) flap, again and again."""
GARBAGE = [b"{not json", b'{"type":"fly"}', b"[1,2,3]", b'{"type":7}', b'"\\ud800"', b"\xff\xfe\x00"]


@dataclass
class Tally:
    """What all bots of one kind saw."""

    rates: list[float] = field(default_factory=list)
    latencies: list[float] = field(default_factory=list)
    finished: set[str] = field(default_factory=set)
    """Episode ids a client saw end (``ep`` in a state, or the one cut by its own ``end``)."""
    acked: set[str] = field(default_factory=set)
    cut_games: set[str] = field(default_factory=set)
    """Games whose socket went away mid-game: the server stores their episode in flight as incomplete."""
    games: int = 0
    errors: list[str] = field(default_factory=list)
    closes: dict[str, int] = field(default_factory=dict)


class Bot:
    """One player: a socket at a time, a game at a time; ``fault`` set for a misbehaving one."""

    def __init__(
        self, url: str, tally: Tally, seed: int, deadline: float, steady: float, fault_rng: random.Random | None = None
    ) -> None:
        self.url = url
        self.tally = tally
        self.seed = seed
        self.player: Demonstrator | None = None
        """The demonstrator at the default skill, made at the first ``hello`` (with the server's physics)."""
        self.deadline = deadline
        self.steady = steady
        self.fault_rng = fault_rng
        self.sock: RawSocket | None = None
        self.game_id: str | None = None
        self.ticks = 0
        self.first = 0.0
        self.last = 0.0
        self.sent_at = 0.0
        self.sent_stamp = 0
        self.over: asyncio.Future[str] | None = None
        self.pending: set[str] = set()
        self.acks_done: asyncio.Future[None] | None = None
        self.stopping = False
        self.rates_from = steady
        """Games that started before this do not count for the tick rate (the soak: the warm-up)."""

    # --- messages ---------------------------------------------------------------------------------------

    def on_text(self, raw: bytes) -> None:
        if protocol.is_state(raw):  # the common case, no dispatch on the parsed type
            msg = protocol.parse(raw)
            now = time.perf_counter()
            if not self.stopping:  # the tick rate counts up to the run's end, not the end itself: then every bot
                # ends its game in the same instant, a burst of the load generator's own making
                if self.ticks == 0:
                    self.first = now
                self.ticks += 1
                self.last = now
            if self.sent_at and msg["a"] >= self.sent_stamp:  # the state that includes the flap
                if now >= self.steady:
                    self.tally.latencies.append(now - self.sent_at)
                self.sent_at = 0.0
            ep = msg.get("ep")
            if ep is not None:
                eid = protocol.episode_id(self.game_id or "", ep[0])
                self.tally.finished.add(eid)
                self.pending.add(eid)
            if "over" in msg or self.stopping:
                return
            assert self.player is not None and self.sock is not None
            if self.player.decide(View(y=msg["y"], v=msg["v"], window_middle=msg["m"], tube=msg["k"])):
                if not self.sent_at:
                    self.sent_at = now
                    self.sent_stamp = msg["t"]
                self.sock.send_frame(flap_frame(msg["t"]))
            return
        msg = protocol.parse(raw)
        kind = msg["type"]
        if kind == "hello":
            if self.player is None:
                self.player = Demonstrator(self.seed, Skill(), Physics.from_dict(msg["physics"]))
        elif kind == "game":
            self.game_id = msg["game_id"]
            self.ticks = 0
            self.tally.games += 1
        elif kind == "over":
            for i in range(msg["episodes"]):  # every final episode of the game, also those no state named
                eid = protocol.episode_id(msg["game_id"], i)
                if eid not in self.tally.finished:
                    self.tally.finished.add(eid)
                    if eid not in self.tally.acked:
                        self.pending.add(eid)
            if self.ticks >= 60 and self.last > self.first and self.first >= self.rates_from:
                self.tally.rates.append((self.ticks - 1) / (self.last - self.first))
            if self.over is not None and not self.over.done():
                self.over.set_result(msg["reason"])
        elif kind == "stored":
            self.tally.acked.add(msg["episode_id"])
            self.pending.discard(msg["episode_id"])
            if not self.pending and self.acks_done is not None and not self.acks_done.done():
                self.acks_done.set_result(None)
        elif kind == "error":
            code = msg["error"]["code"]
            expected = (
                (protocol.NO_GAME, protocol.FLAP_IGNORED)
                if self.fault_rng is None
                else (
                    protocol.NO_GAME,
                    protocol.FLAP_IGNORED,
                    protocol.BAD_JSON,
                    protocol.BAD_MESSAGE,
                    protocol.UNKNOWN_TYPE,
                    protocol.FLOOD,
                )
            )
            if code not in expected:  # no_game, flap_ignored: a flap or end that crossed the crash on the wire
                self.tally.errors.append(f"{code}: {msg['error']['message']}")

    # --- play -------------------------------------------------------------------------------------------

    async def _connect(self) -> RawSocket:
        sock = await open_raw(self.url, self.on_text, timeout=60)
        self.sock = sock
        return sock

    async def _game(self, sock: RawSocket) -> str:
        loop = asyncio.get_running_loop()
        self.over = loop.create_future()
        sock.send_frame(START_FRAME)
        return await self.over

    async def run(self) -> None:
        try:
            if self.fault_rng is None:
                await self._play_well()
            else:
                await self._misbehave()
        except Exception as exc:
            self.tally.errors.append(f"{type(exc).__name__}: {exc}")

    async def _play_well(self) -> None:
        sock = await self._connect()
        while time.perf_counter() < self.deadline:
            game = asyncio.ensure_future(self._game(sock))
            waiting: list[asyncio.Future[Any]] = [game, sock.closed]
            done, _ = await asyncio.wait(
                waiting, timeout=self.deadline - time.perf_counter(), return_when=asyncio.FIRST_COMPLETED
            )
            if sock.closed in done:
                self.tally.errors.append(f"a well-behaved socket was closed ({sock.closed.result()})")
                game.cancel()
                return
            if game not in done:  # the run is over: end the game in flight and wait for it
                self.stopping = True
                sock.send_frame(END_FRAME)
                await asyncio.wait_for(game, 30)
        await self._drain(sock)

    async def _drain(self, sock: RawSocket) -> None:
        """Waits for the acknowledgements still due, then closes normally."""
        loop = asyncio.get_running_loop()
        if self.pending:
            self.acks_done = loop.create_future()
            with contextlib.suppress(TimeoutError):
                await asyncio.wait_for(self.acks_done, 30)
        sock.close()
        with contextlib.suppress(TimeoutError):
            await asyncio.wait_for(sock.closed, 5)
        sock.abort()

    async def _misbehave(self) -> None:
        rng = self.fault_rng
        assert rng is not None
        i = rng.randrange(len(FAULTS))
        while time.perf_counter() < self.deadline - 3:
            fault = FAULTS[i % len(FAULTS)]
            i += 1
            sock = await self._connect()
            self.over = asyncio.get_running_loop().create_future()
            sock.send_frame(START_FRAME)
            await asyncio.sleep(rng.uniform(0.5, 4.0))
            if fault == "flood":
                for _ in range(200):
                    sock.send_frame(FLOOD_FRAME)
                code = await asyncio.wait_for(sock.closed, 10)
                self._closed(f"flood -> {code}")
                if code != protocol.CLOSE_FLOOD:
                    self.tally.errors.append(f"flood closed with {code}, not 4429")
            elif fault == "garbage":
                for _ in range(rng.randrange(3, 12)):
                    junk = rng.choice(GARBAGE)
                    sock.send_frame(frame(junk, OP_BINARY) if junk.startswith(b"\xff") else frame(junk))
                    await asyncio.sleep(rng.uniform(0.05, 0.5))
                if sock.closed.done():
                    self.tally.errors.append(f"garbage closed the socket ({sock.closed.result()})")
                else:
                    sock.send_frame(END_FRAME)
                    with contextlib.suppress(TimeoutError):
                        await asyncio.wait_for(self.over, 10)
                    await self._drain(sock)
                    self._closed("garbage -> kept playing")
                    continue
            elif fault == "drop":
                sock.abort()
                self._closed("drop")
            else:
                sock.close()
                with contextlib.suppress(TimeoutError):
                    await asyncio.wait_for(sock.closed, 5)
                sock.abort()
                self._closed("reconnect")
            if self.game_id is not None and not self.over.done():
                self.tally.cut_games.add(self.game_id)
            await asyncio.sleep(rng.uniform(0.0, 1.0))

    def _closed(self, what: str) -> None:
        self.tally.closes[what] = self.tally.closes.get(what, 0) + 1


def rss_kib(pid: int) -> int | None:
    """The resident set of a process (kB), from /proc/PID/status."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


async def run_load(
    url: str,
    players: int,
    seconds: float,
    misbehaving: float,
    warmup: float,
    ramp: float = 2.0,
    seed: int = 0,
    pid: int | None = None,
    sample_every: float = 5.0,
    player: str | None = None,
    rates_after_warmup: bool = True,
) -> dict[str, Any]:
    """``players`` bots for ``seconds`` (the connections ramped over ``ramp``); returns the raw tallies. The tick
    rate counts games that started after the warm-up, or every game (``rates_after_warmup=False``)."""
    player = player or f"soak-{uuid.uuid4().hex[:8]}"
    session = await create_session(url, player, "bot")
    address = play_url(url, session)
    start = time.perf_counter()
    deadline = start + seconds
    steady = start + warmup
    good, bad = Tally(), Tally()
    n_bad = round(players * misbehaving)
    bots = []
    for i in range(players):
        is_bad = i < n_bad
        bots.append(
            Bot(
                address,
                bad if is_bad else good,
                seed * 1_000_003 + i,
                deadline,
                steady,
                random.Random(seed * 7919 + i) if is_bad else None,
            )
        )
    if not rates_after_warmup:
        for b in bots:
            b.rates_from = 0.0
    samples: list[tuple[float, int]] = []

    async def sample() -> None:
        while time.perf_counter() < deadline:
            if pid is not None:
                kib = rss_kib(pid)
                if kib is not None:
                    samples.append((time.perf_counter() - start, kib))
            await asyncio.sleep(sample_every)

    async def ramped(i: int, bot: Bot) -> None:
        await asyncio.sleep(ramp * i / max(1, players))
        await bot.run()

    sampler = asyncio.ensure_future(sample())
    await asyncio.gather(*(ramped(i, b) for i, b in enumerate(bots)))
    sampler.cancel()
    with contextlib.suppress(asyncio.CancelledError):
        await sampler
    return {
        "player": player,
        "good": good,
        "bad": bad,
        "samples": samples,
        "misbehaving_players": n_bad,
        "elapsed": time.perf_counter() - start,
    }
