"""The soak test: K bot players for T minutes against a server, some of them misbehaving, with a reconciliation.

``python -m demoshape.tools.soak --players 200 --minutes 10 --misbehaving 0.1
[--server URL --database URL --server-pid PID] [--json]`` (also ``demoshape soak``). Without ``--server`` it
starts ``demoshape serve`` on a free port with a temporary SQLite database. Well-behaved bots play the
demonstrator's policy game after game. Misbehaving bots take turns at four faults: *flood* (a burst of messages,
closed with 4429), *garbage* (bad JSON, unknown types, binary junk between flaps), *drop* (the TCP connection cut
mid-episode) and *reconnect* (a normal close mid-episode, then a new socket at once).

Reported: ticks per second of every well-behaved game (min, p1, mean), flap-to-state latency after the warm-up
(p50, p99), the server's resident memory sampled from ``/proc/PID/status`` (growth after the warm-up), and the
reconciliation: every episode a client saw finish is in the database, the only other stored episodes are the
incomplete ones of sockets that went away, and every stored game replays bit for bit (``demoshape verify``).

The bots are :class:`~demoshape.tools.wsclient.RawSocket` protocols in one uvloop process: a state costs a bot a few
microseconds (one frame parse, one ``orjson.loads``, one decision; the ``flap`` frame is pre-built).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import os
import random
import sys
import tempfile
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import orjson

from demoshape.tools.wsclient import OP_BINARY, RawSocket, frame, open_socket

FLAP = frame(b'{"type":"flap"}')
START = frame(b'{"type":"start"}')
END = frame(b'{"type":"end"}')
FAULTS = ("flood", "garbage", "drop", "reconnect")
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


class Policy:
    """The demonstrator's rule (``demoshape.core.demonstrator``) on a ``random.Random``: cheap per decision."""

    __slots__ = ("miss", "offset", "rng", "spread", "spurious", "tube")

    def __init__(self, seed: int, skill: float = 0.8, window: float = 60.0) -> None:
        self.rng = random.Random(seed)
        self.spread = (1.0 - skill) * window / 3
        self.offset = -6.0 * skill
        self.tube = -1
        self.miss = 0.2
        self.spurious = 0.005

    def flap(self, y: float, v: float, m: float, k: int) -> bool:
        rng = self.rng
        if k != self.tube:
            self.tube = k
            self.offset = rng.uniform(-self.spread, self.spread) - 4.8
        below = m + self.offset - y
        r = rng.random()
        if below > 0.0 and v <= min(1.5, below / 15.0):
            return r >= self.miss
        return v <= 0.0 and r < self.spurious


class Bot:
    """One player: a socket at a time, a game at a time; ``fault`` set for a misbehaving one."""

    def __init__(
        self, url: str, tally: Tally, seed: int, deadline: float, steady: float, fault_rng: random.Random | None = None
    ) -> None:
        self.url = url
        self.tally = tally
        self.policy = Policy(seed)
        self.deadline = deadline
        self.steady = steady
        self.fault_rng = fault_rng
        self.sock: RawSocket | None = None
        self.game_id: str | None = None
        self.ticks = 0
        self.first = 0.0
        self.last = 0.0
        self.sent_at = 0.0
        self.over: asyncio.Future[str] | None = None
        self.pending: set[str] = set()
        self.acks_done: asyncio.Future[None] | None = None
        self.stopping = False
        self.rates_from = steady
        """Games that started before this do not count for the tick rate (the soak: the warm-up)."""

    # --- messages ---------------------------------------------------------------------------------------

    def on_text(self, raw: bytes) -> None:
        if raw[9:14] == b"state":  # '{"type":"state",...': the common case, no dispatch on the parsed type
            msg = orjson.loads(raw)
            now = time.perf_counter()
            if self.ticks == 0:
                self.first = now
            self.ticks += 1
            self.last = now
            if msg["f"] and self.sent_at:
                if now >= self.steady:
                    self.tally.latencies.append(now - self.sent_at)
                self.sent_at = 0.0
            ep = msg.get("ep")
            if ep is not None:
                eid = f"{self.game_id}:{ep[0]}"
                self.tally.finished.add(eid)
                self.pending.add(eid)
            if "over" in msg or self.stopping:
                return
            if self.policy.flap(msg["y"], msg["v"], msg["m"], msg["k"]):
                if not self.sent_at:
                    self.sent_at = now
                assert self.sock is not None
                self.sock.send_frame(FLAP)
            return
        msg = orjson.loads(raw)
        kind = msg.get("type")
        if kind == "game":
            self.game_id = msg["game_id"]
            self.ticks = 0
            self.tally.games += 1
        elif kind == "over":
            if msg["reason"] == "ended":
                eid = f"{msg['game_id']}:{msg['episodes'] - 1}"
                self.tally.finished.add(eid)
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
                ("no_game",)
                if self.fault_rng is None
                else ("no_game", "bad_json", "bad_message", "unknown_type", "flood")
            )
            if code not in expected:  # no_game: a flap or end that crossed the crash on the wire
                self.tally.errors.append(f"{code}: {msg['error']['message']}")

    # --- play -------------------------------------------------------------------------------------------

    async def _connect(self) -> RawSocket:
        sock = await open_socket(self.url, self.on_text, timeout=60)
        self.sock = sock
        return sock

    async def _game(self, sock: RawSocket) -> str:
        loop = asyncio.get_running_loop()
        self.over = loop.create_future()
        sock.send_frame(START)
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
            done, _ = await asyncio.wait(
                {game, sock.closed}, timeout=self.deadline - time.perf_counter(), return_when=asyncio.FIRST_COMPLETED
            )
            if sock.closed in done:
                self.tally.errors.append(f"a well-behaved socket was closed ({sock.closed.result()})")
                game.cancel()
                return
            if game not in done:  # the run is over: end the game in flight and wait for it
                self.stopping = True
                sock.send_frame(END)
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
            sock.send_frame(START)
            await asyncio.sleep(rng.uniform(0.5, 4.0))
            if fault == "flood":
                for _ in range(200):
                    sock.send_frame(FLAP)
                code = await asyncio.wait_for(sock.closed, 10)
                self._closed(f"flood -> {code}")
                if code != 4429:
                    self.tally.errors.append(f"flood closed with {code}, not 4429")
            elif fault == "garbage":
                for _ in range(rng.randrange(3, 12)):
                    junk = rng.choice(GARBAGE)
                    sock.send_frame(frame(junk, OP_BINARY) if junk.startswith(b"\xff") else frame(junk))
                    await asyncio.sleep(rng.uniform(0.05, 0.5))
                if sock.closed.done():
                    self.tally.errors.append(f"garbage closed the socket ({sock.closed.result()})")
                else:
                    sock.send_frame(END)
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


# --- the run ----------------------------------------------------------------------------------------------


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
    async with httpx.AsyncClient(base_url=url, timeout=60) as client:
        player = player or f"soak-{uuid.uuid4().hex[:8]}"
        r = await client.post("/api/sessions", json={"player": player, "source": "bot"})
        r.raise_for_status()
        session = r.json()
    ws = url.replace("http://", "ws://").replace("https://", "wss://")
    play_url = f"{ws}/api/play?session={session['session_id']}&token={session['token']}"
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
                play_url,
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


def reconcile(database: str, player: str, good: Tally, bad: Tally) -> dict[str, Any]:
    """Client-side episode ids against the database, and a bit-exact replay of every game of the run."""
    from sqlalchemy import select

    from demoshape.storage import data
    from demoshape.storage.db import make_engine, make_sessionmaker
    from demoshape.storage.models import EpisodeRecord, GameRecord, Player
    from demoshape.tools.verify import check_game

    engine = make_engine(database)
    try:
        with make_sessionmaker(engine)() as db:
            rows = db.execute(
                select(EpisodeRecord.game_id, EpisodeRecord.index, EpisodeRecord.complete)
                .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
                .join(Player, GameRecord.player_id == Player.id)
                .where(Player.name == player)
            ).all()
            games = db.scalars(
                select(GameRecord).join(Player, GameRecord.player_id == Player.id).where(Player.name == player)
            ).all()
            checks = [check_game(g) for g in games]
            statuses: dict[str, int] = {}
            for g in games:
                statuses[g.status] = statuses.get(g.status, 0) + 1
    finally:
        engine.dispose()
    stored = {data.episode_id(g, i): complete for g, i, complete in rows}
    finished = good.finished | bad.finished
    lost = sorted(finished - set(stored))
    extra = set(stored) - finished
    cut = good.cut_games | bad.cut_games
    # A socket that went away mid-game cannot have seen its last episodes: the one in flight (stored incomplete)
    # and any that ended while the close was on its way. Every other stored episode must be one a client saw.
    unexplained = sorted(e for e in extra if e.rpartition(":")[0] not in cut)
    failed = [c for c in checks if not c.ok]
    return {
        "episodes_finished_by_clients": len(finished),
        "episodes_stored": len(stored),
        "episodes_lost": len(lost),
        "lost_examples": lost[:5],
        "unseen_of_cut_sockets": len(extra) - len(unexplained),
        "unexplained_stored": len(unexplained),
        "unexplained_examples": unexplained[:5],
        "games": len(games),
        "games_by_status": statuses,
        "games_replayed": len(checks),
        "games_not_replaying": len(failed),
        "replay_problems": [f"{c.game_id}: {c.problem}" for c in failed[:5]],
        "acknowledged_by_well_behaved": len(good.acked & good.finished),
        "finished_by_well_behaved": len(good.finished),
    }


def _q(values: list[float] | np.ndarray, q: float) -> float | None:
    arr = np.asarray(values, dtype=float)
    return float(np.percentile(arr, q)) if arr.size else None


def summarize(
    load: dict[str, Any], recon: dict[str, Any] | None, warmup: float, health: dict[str, Any] | None
) -> dict[str, Any]:
    good: Tally = load["good"]
    bad: Tally = load["bad"]
    lat = np.asarray(good.latencies, dtype=float) * 1000
    samples = [(t, kib) for t, kib in load["samples"] if t >= warmup]
    memory: dict[str, Any] = {"samples": len(load["samples"])}
    if len(samples) >= 2:
        t = np.array([s[0] for s in samples]) / 60
        mib = np.array([s[1] for s in samples]) / 1024
        slope = float(np.polyfit(t, mib, 1)[0]) if len(samples) >= 3 else float("nan")
        memory |= {
            "after_warmup_mib": round(float(mib[0]), 1),
            "end_mib": round(float(mib[-1]), 1),
            "max_mib": round(float(mib.max()), 1),
            "growth_mib": round(float(mib[-1] - mib[0]), 1),
            "slope_mib_per_min": round(slope, 3),
        }
        memory["flat"] = bool(memory["growth_mib"] <= max(5.0, 0.05 * memory["after_warmup_mib"]))
    report: dict[str, Any] = {
        "players": len(good.rates) and None,
        "ticks_per_second": {
            "games": len(good.rates),
            "min": _q(good.rates, 0),
            "p1": _q(good.rates, 1),
            "mean": float(np.mean(good.rates)) if good.rates else None,
        },
        "latency_ms": {"p50": _q(lat, 50), "p99": _q(lat, 99), "max": _q(lat, 100), "samples": int(lat.size)},
        "memory": memory,
        "games": {"well_behaved": good.games, "misbehaving": bad.games},
        "misbehaviour": bad.closes,
        "errors": (good.errors + bad.errors)[:10],
        "error_count": len(good.errors) + len(bad.errors),
        "reconciliation": recon,
        "server": health,
    }
    report.pop("players")
    ok = (
        bool(good.rates)
        and report["ticks_per_second"]["min"] >= 29.5
        and lat.size > 0
        and report["latency_ms"]["p99"] <= 50
        and not report["error_count"]
        and (
            recon is None
            or (recon["episodes_lost"] == 0 and recon["unexplained_stored"] == 0 and recon["games_not_replaying"] == 0)
        )
        and memory.get("flat", True)
    )
    report["ok"] = bool(ok)
    return report


def soak(
    server: str | None,
    database: str | None,
    pid: int | None,
    players: int,
    seconds: float,
    misbehaving: float,
    warmup: float | None = None,
    seed: int = 0,
    env: dict[str, str] | None = None,
) -> dict[str, Any]:
    """Runs the soak (starting a server unless ``server`` is given) and returns the report."""
    from demoshape.tools.devserver import free_port, start_server

    warmup = min(60.0, seconds / 4) if warmup is None else warmup
    proc = None
    tmp = None
    if server is None:
        tmp = tempfile.TemporaryDirectory(prefix="demoshape-soak-")
        port = free_port()
        db_path = Path(tmp.name) / "demoshape.sqlite3"
        proc = start_server(
            Path(tmp.name),
            port,
            env={
                "DEMOSHAPE_RESEARCHER_TOKEN": uuid.uuid4().hex,
                "DEMOSHAPE_SESSIONS_PER_MINUTE": "1000",
                **(env or {}),
            },
        )
        server, database, pid = f"http://127.0.0.1:{port}", f"sqlite:///{db_path}", proc.pid
    url = server.rstrip("/")
    try:
        with contextlib.suppress(ImportError):
            import uvloop

            asyncio.set_event_loop_policy(uvloop.EventLoopPolicy())
        load = asyncio.run(run_load(url, players, seconds, misbehaving, warmup, seed=seed, pid=pid))
        asyncio.set_event_loop_policy(None)
        health = _settled_health(url)
        recon = reconcile(database, load["player"], load["good"], load["bad"]) if database else None
        report = summarize(load, recon, warmup, health)
        report |= {
            "players": players,
            "misbehaving_players": load["misbehaving_players"],
            "seconds": seconds,
            "warmup_seconds": warmup,
            "cpus": os.cpu_count(),
            "load_average": os.getloadavg(),
        }
        return report
    finally:
        if proc is not None:
            proc.terminate()
            try:
                proc.wait(60)
            except Exception:
                proc.kill()
        if tmp is not None:
            tmp.cleanup()


def _settled_health(url: str) -> dict[str, Any] | None:
    """The server's health once its writer has caught up."""
    health = None
    for _ in range(300):
        with contextlib.suppress(httpx.HTTPError):
            health = httpx.get(f"{url}/api/health", timeout=30).json()
            if health.get("writes_pending", 0) == 0:
                break
        time.sleep(0.1)
    return health


def print_report(r: dict[str, Any]) -> None:
    t, la, m, rc = r["ticks_per_second"], r["latency_ms"], r["memory"], r["reconciliation"]
    print(
        f"{r['players']} players ({r['misbehaving_players']} misbehaving) for {r['seconds'] / 60:g} min "
        f"(warm-up {r['warmup_seconds']:g} s); load average at the end {r['load_average'][0]:.2f}"
    )
    fmt = lambda v, f=".2f": "n/a" if v is None else format(v, f)  # noqa: E731
    print(
        f"  ticks/s of well-behaved games ({t['games']}): min {fmt(t['min'])}  p1 {fmt(t['p1'])}  mean {fmt(t['mean'])}"
    )
    print(
        f"  flap-to-state latency: p50 {fmt(la['p50'], '.1f')} ms  p99 {fmt(la['p99'], '.1f')} ms  "
        f"({la['samples']} flaps)"
    )
    if "growth_mib" in m:
        print(
            f"  server RSS after warm-up {m['after_warmup_mib']} MiB, end {m['end_mib']} MiB, max {m['max_mib']} "
            f"MiB: growth {m['growth_mib']} MiB ({m['slope_mib_per_min']} MiB/min) -> "
            + ("flat" if m["flat"] else "GROWING")
        )
    print(f"  misbehaviour: {r['misbehaviour']}")
    if rc:
        print(
            f"  episodes: {rc['episodes_finished_by_clients']} finished by clients, {rc['episodes_stored']} "
            f"stored ({rc['unseen_of_cut_sockets']} unseen by sockets that went away), {rc['episodes_lost']} lost, "
            f"{rc['unexplained_stored']} unexplained; {rc['games_replayed']} games replayed, "
            f"{rc['games_not_replaying']} do not replay"
        )
    for e in r["errors"][:5]:
        print(f"  error: {e}")
    print("  OK" if r["ok"] else "  NOT MET")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m demoshape.tools.soak", description=__doc__.split("\n\n")[0])
    p.add_argument("--players", type=int, default=200)
    p.add_argument("--minutes", type=float, default=10.0)
    p.add_argument("--misbehaving", type=float, default=0.1, help="fraction of players that misbehave")
    p.add_argument(
        "--warmup",
        type=float,
        default=None,
        help="seconds before latency and memory count (default a quarter of the run, at most 60)",
    )
    p.add_argument("--server", default=None, help="a running server (default: start one on SQLite)")
    p.add_argument("--database", default=None, help="its database URL, for the reconciliation")
    p.add_argument("--server-pid", type=int, default=None, help="its process id, for the memory samples")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    report = soak(
        args.server,
        args.database,
        args.server_pid,
        args.players,
        args.minutes * 60,
        args.misbehaving,
        args.warmup,
        args.seed,
    )
    if args.json:
        print(json.dumps(report))
    else:
        print_report(report)
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
