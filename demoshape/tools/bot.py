"""The demonstrator as a protocol client: the reference client of ``docs/protocol.md`` and the load generator.

It builds its :class:`~demoshape.core.demonstrator.View` only from what the server sends (the state and the next
tube's window), decides one bit per received state and sends ``flap`` stamped with that state's tick when it wants
one (so the server applies it at that tick even if it arrives a tick or two late). Many bots run in one
asyncio process, each on its own socket; all share one session (source ``bot``). It talks through
:mod:`demoshape.tools.play_client`, like the load bots and the tests.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import sys
import time
from dataclasses import dataclass, field
from typing import Any

from demoshape import protocol
from demoshape.core.demonstrator import Demonstrator, Skill, View
from demoshape.core.flappy import Physics
from demoshape.tools.play_client import connect, create_session, play_url, recv


@dataclass
class GameLog:
    """What one bot saw of one game."""

    game_id: str
    seed: int
    ticks: int = 0
    first: float = 0.0
    last: float = 0.0
    finished: list[str] = field(default_factory=list)
    """Episode ids the server reported finished (``ep`` in a state, or the one cut by ``end``)."""
    stored: list[str] = field(default_factory=list)
    """Episode ids the server acknowledged as committed."""
    states: list[tuple[int, float, float]] = field(default_factory=list)
    """(t, y, v) of every state received that the server sent knowing every flap sent before it (its ``a``), when
    ``keep_states``: a state sent before a late flap arrived is superseded once the server applies the flap."""
    reason: str | None = None

    def tick_rate(self) -> float | None:
        if self.ticks < 10 or self.last <= self.first:
            return None
        return (self.ticks - 1) / (self.last - self.first)


@dataclass
class BotSummary:
    games: list[GameLog] = field(default_factory=list)
    latencies: list[float] = field(default_factory=list)
    latency_at: list[float] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)

    def to_json(self, keep_states: bool = False) -> dict[str, Any]:
        games = []
        for g in self.games:
            item: dict[str, Any] = {
                "game_id": g.game_id,
                "seed": g.seed,
                "ticks": g.ticks,
                "rate": g.tick_rate(),
                "finished": g.finished,
                "stored": g.stored,
                "reason": g.reason,
            }
            if keep_states:
                item["states"] = g.states
            games.append(item)
        return {"games": games, "latencies": self.latencies, "errors": self.errors}


class _Plan:
    """Hands out game numbers until ``games`` are taken or the deadline passes."""

    def __init__(self, games: int | None, deadline: float | None) -> None:
        self.left = games
        self.deadline = deadline
        self.taken = 0

    def take(self) -> int | None:
        if self.left is not None and self.left <= 0:
            return None
        if self.deadline is not None and time.monotonic() >= self.deadline:
            return None
        if self.left is not None:
            self.left -= 1
        self.taken += 1
        return self.taken - 1


async def _one_bot(
    url: str,
    plan: _Plan,
    summary: BotSummary,
    skill: Skill,
    seed: int,
    max_ticks: int | None,
    keep_states: bool,
    ack_timeout: float,
    delay: float = 0.0,
) -> None:
    if delay:
        await asyncio.sleep(delay)
    async with await connect(url) as ws:
        hello = await recv(ws)
        if hello.get("type") != "hello":
            summary.errors.append(f"expected hello, got {hello}")
            return
        physics = Physics.from_dict(hello["physics"])
        pending_acks: set[str] = set()
        logs: dict[str, GameLog] = {}
        while (number := plan.take()) is not None:
            await ws.send(protocol.START)
            msg = await recv(ws)
            while msg.get("type") in ("stored", "error", "pong"):  # acks, or a late flap of the last game
                if msg["type"] == "stored":
                    _ack(msg, logs, pending_acks)
                elif msg["error"]["code"] not in (protocol.NO_GAME, protocol.FLAP_IGNORED):
                    summary.errors.append(f"{msg['error']['code']}: {msg['error']['message']}")
                msg = await recv(ws)
            if msg.get("type") != "game":
                summary.errors.append(f"expected game, got {msg}")
                return
            log = GameLog(game_id=msg["game_id"], seed=msg["seed"])
            logs[log.game_id] = log
            summary.games.append(log)
            player = Demonstrator(seed * 1_000_003 + number, skill, physics)
            st = msg["state"]
            tube = 0
            middle = msg["tubes"][0][2]
            sent_at = 0.0
            sent_stamp = stamp = -1
            if player.decide(View(y=st["y"], v=st["v"], window_middle=middle, tube=tube)):
                sent_at = time.perf_counter()
                sent_stamp = stamp = st["t"]
                await ws.send(protocol.flap(stamp))
            while True:
                raw = await ws.recv()
                now = time.perf_counter()
                msg = protocol.parse(raw)
                kind = msg["type"]
                if kind == "state":
                    if log.ticks == 0:
                        log.first = now
                    log.ticks += 1
                    log.last = now
                    if keep_states and msg["a"] >= stamp:
                        log.states.append((msg["t"], msg["y"], msg["v"]))
                    if sent_at and msg["a"] >= sent_stamp:  # the first state that includes the flap
                        summary.latencies.append(now - sent_at)
                        summary.latency_at.append(now)
                        sent_at = 0.0
                    ep = msg.get("ep")
                    if ep is not None:
                        eid = protocol.episode_id(log.game_id, ep[0])
                        log.finished.append(eid)
                        pending_acks.add(eid)
                    if "over" in msg:
                        continue
                    if (max_ticks is not None and msg["t"] >= max_ticks) or (
                        plan.deadline is not None and time.monotonic() >= plan.deadline
                    ):
                        await ws.send(protocol.END)
                        continue
                    if player.decide(View(y=msg["y"], v=msg["v"], window_middle=msg["m"], tube=msg["k"])):
                        stamp = msg["t"]
                        if not sent_at:
                            sent_at = time.perf_counter()
                            sent_stamp = stamp
                        await ws.send(protocol.flap(stamp))
                elif kind == "over":
                    log.reason = msg["reason"]
                    for i in range(msg["episodes"]):  # every final episode, also those no state named
                        eid = protocol.episode_id(log.game_id, i)
                        if eid not in log.finished:
                            log.finished.append(eid)
                            if eid not in log.stored:
                                pending_acks.add(eid)
                    break
                elif kind == "stored":
                    _ack(msg, logs, pending_acks)
                elif kind == "error" and msg["error"]["code"] not in (protocol.NO_GAME, protocol.FLAP_IGNORED):
                    summary.errors.append(f"{msg['error']['code']}: {msg['error']['message']}")
        end = time.monotonic() + ack_timeout
        while pending_acks and time.monotonic() < end:
            try:
                msg = await recv(ws, timeout=max(0.01, end - time.monotonic()))
            except TimeoutError:
                break
            if msg.get("type") == "stored":
                _ack(msg, logs, pending_acks)


def _ack(msg: dict[str, Any], logs: dict[str, GameLog], pending: set[str]) -> None:
    log = logs.get(msg["game_id"])
    if log is not None:
        log.stored.append(msg["episode_id"])
    pending.discard(msg["episode_id"])


async def run_bots(
    server: str,
    *,
    games: int | None,
    concurrency: int,
    player: str = "bot",
    skill: float = 0.8,
    seed: int = 0,
    max_ticks: int | None = None,
    seconds: float | None = None,
    keep_states: bool = False,
    ack_timeout: float = 10.0,
    session: dict[str, Any] | None = None,
    ramp_seconds: float = 0.0,
) -> BotSummary:
    """``concurrency`` bots sharing one session play ``games`` games in all (or for ``seconds``); their
    connections are spread over ``ramp_seconds``."""
    session = session or await create_session(server, player)
    url = play_url(server, session)
    deadline = None if seconds is None else time.monotonic() + seconds
    plan = _Plan(games, deadline)
    summary = BotSummary()
    sk = Skill(skill=skill)
    n = concurrency if games is None else max(1, min(concurrency, games))
    results = await asyncio.gather(
        *(
            _one_bot(url, plan, summary, sk, seed * 7919 + i, max_ticks, keep_states, ack_timeout, ramp_seconds * i / n)
            for i in range(n)
        ),
        return_exceptions=True,
    )
    for r in results:
        if isinstance(r, BaseException):
            summary.errors.append(f"{type(r).__name__}: {r}")
    return summary


def run_bots_cli(args: argparse.Namespace) -> int:
    with contextlib.suppress(ImportError):
        import uvloop

        uvloop.install()
    start = time.monotonic()
    summary = asyncio.run(
        run_bots(
            args.server,
            games=args.games,
            concurrency=args.concurrency,
            player=args.player,
            skill=args.skill,
            seed=args.seed,
            max_ticks=args.max_ticks,
        )
    )
    elapsed = time.monotonic() - start
    finished = sum(len(g.finished) for g in summary.games)
    stored = sum(len(g.stored) for g in summary.games)
    out = {
        "games": len(summary.games),
        "episodes_finished": finished,
        "episodes_stored": stored,
        "seconds": round(elapsed, 2),
        "errors": summary.errors[:20],
    }
    if args.json:
        print(json.dumps(out))
    else:
        print(
            f"played {out['games']} games in {elapsed:.1f} s: {finished} episodes finished, {stored} stored"
            + (f", {len(summary.errors)} errors" if summary.errors else "")
        )
        for e in summary.errors[:5]:
            print(f"  error: {e}", file=sys.stderr)
    return 0 if not summary.errors and stored == finished else 1
