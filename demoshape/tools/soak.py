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

The bots are :mod:`demoshape.tools.loadbots`; this module runs them, reconciles and reports.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import os
import sys
import tempfile
import time
import uuid
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from demoshape.tools.loadbots import Tally, run_load


def reconcile(database: str, player: str, good: Tally, bad: Tally) -> dict[str, Any]:
    """Client-side episode ids against the database, and a bit-exact replay of every game of the run."""
    from demoshape.storage import data
    from demoshape.storage.db import make_engine, make_sessionmaker
    from demoshape.tools.verify import check_game

    engine = make_engine(database)
    try:
        with make_sessionmaker(engine).begin() as db:
            stored = data.episodes_of_player(db, player)
            games = data.games_of_player(db, player)
            checks = [check_game(g) for g in games]
            statuses: dict[str, int] = {}
            for g in games:
                statuses[g.status] = statuses.get(g.status, 0) + 1
    finally:
        engine.dispose()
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
