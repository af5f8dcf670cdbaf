"""The server benchmark: K bots for T seconds against a server on loopback.

Reports the tick rate each game achieved (states received per second), the flap-to-state latency (from sending
a stamped ``flap`` to receiving the first state whose ``a`` acknowledges it) and whether every finished episode is
in the database. The bots run in one or two worker processes (``python -m demoshape.tools.server_bench --worker``)
so that the load generator is not the bottleneck; without ``--server`` a server is started in a subprocess on a
free port with a temporary SQLite database.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import os
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from demoshape.tools.devserver import free_port, start_server

WORKER_BOTS = 1000
"""Bots per worker process before a second worker is used (a bot of :mod:`demoshape.tools.loadbots` costs a few
microseconds per state, so one process carries them all on two cores)."""
RAMP_SECONDS = 2.0
"""The bots' connections are spread over this long."""
WARMUP_SECONDS = 3.0
"""Latencies count only after this warm-up (the ramp included); a run lasts warm-up + ``seconds``."""


def _worker(args: argparse.Namespace) -> int:
    from demoshape.tools.loadbots import run_load

    with contextlib.suppress(ImportError):
        import uvloop

        asyncio.set_event_loop_policy(uvloop.EventLoopPolicy())
    load = asyncio.run(
        run_load(
            args.server,
            args.bots,
            args.seconds + WARMUP_SECONDS,
            0.0,
            WARMUP_SECONDS,
            ramp=RAMP_SECONDS,
            seed=args.seed,
            player=args.player,
            rates_after_warmup=False,
        )
    )
    good = load["good"]
    json.dump(
        {
            "rates": good.rates,
            "latencies": good.latencies,
            "errors": good.errors,
            "games": good.games,
            "finished": len(good.finished),
            "stored": len(good.acked & good.finished),
        },
        sys.stdout,
    )
    return 0


def run_server_bench(server_url: str | None, bots: int, seconds: float, as_json: bool) -> int:
    """K bots for T seconds; exit code 0 when the targets hold (>= 29.5 ticks/s, p99 <= 50 ms, none lost)."""
    proc = None
    tmp = None
    token = os.environ.get("DEMOSHAPE_RESEARCHER_TOKEN")  # a running server's, to count the stored episodes
    if server_url is None:
        tmp = tempfile.TemporaryDirectory(prefix="demoshape-bench-")
        port = free_port()
        token = uuid.uuid4().hex
        proc = start_server(Path(tmp.name), port, env={"DEMOSHAPE_RESEARCHER_TOKEN": token})
        server_url = f"http://127.0.0.1:{port}"
    try:
        return _bench(server_url.rstrip("/"), bots, seconds, as_json, token)
    finally:
        if proc is not None:
            proc.terminate()
            try:
                proc.wait(30)
            except subprocess.TimeoutExpired:
                proc.kill()
        if tmp is not None:
            tmp.cleanup()


def _bench(url: str, bots: int, seconds: float, as_json: bool, token: str | None) -> int:
    player = f"bench-{uuid.uuid4().hex[:8]}"
    workers = max(1, -(-bots // WORKER_BOTS))
    shares = [bots // workers + (1 if i < bots % workers else 0) for i in range(workers)]
    procs = [
        subprocess.Popen(
            [
                sys.executable,
                "-m",
                "demoshape.tools.server_bench",
                "--worker",
                "--server",
                url,
                "--bots",
                str(k),
                "--seconds",
                str(seconds),
                "--player",
                player,
                "--seed",
                str(i),
            ],
            stdout=subprocess.PIPE,
        )
        for i, k in enumerate(shares)
    ]
    results = []
    for p in procs:
        out, _ = p.communicate(timeout=seconds + 180)
        results.append(json.loads(out))
    health = httpx.get(f"{url}/api/health", timeout=30).json()
    for _ in range(100):  # the writer has committed everything the bots were told about; wait for the rest
        if health.get("writes_pending", 0) == 0:
            break
        time.sleep(0.1)
        health = httpx.get(f"{url}/api/health", timeout=30).json()
    auth = {"Authorization": f"Bearer {token}"} if token else {}  # the demonstrations need the researcher token
    in_db = httpx.get(
        f"{url}/api/demonstrations", params={"player": player, "limit": 1}, headers=auth, timeout=60
    ).json()["total"]
    rates = np.array([r for res in results for r in res["rates"]], dtype=float)
    lat = np.array([x for res in results for x in res["latencies"]], dtype=float) * 1000
    finished = sum(res["finished"] for res in results)
    stored_acks = sum(res["stored"] for res in results)
    errors = [e for res in results for e in res["errors"]]
    report: dict[str, Any] = {
        "bots": bots,
        "seconds": seconds,
        "workers": workers,
        "games": sum(res["games"] for res in results),
        "ticks_per_second": {
            "min": _q(rates, 0),
            "p1": _q(rates, 1),
            "mean": float(rates.mean()) if rates.size else None,
        },
        "latency_ms": {"p50": _q(lat, 50), "p99": _q(lat, 99), "max": _q(lat, 100), "samples": int(lat.size)},
        "episodes_finished": finished,
        "episodes_acknowledged": stored_acks,
        "episodes_in_database": in_db,
        "errors": errors[:10],
        "server": health,
    }
    ok = (
        rates.size > 0
        and report["ticks_per_second"]["min"] >= 29.5
        and lat.size > 0
        and report["latency_ms"]["p99"] <= 50
        and finished == in_db
        and not errors
    )
    report["ok"] = bool(ok)
    if as_json:
        print(json.dumps(report))
    else:
        t, la = report["ticks_per_second"], report["latency_ms"]
        print(f"{bots} bots for {seconds:g} s ({report['games']} games, {workers} bot processes)")
        print(f"  ticks/s per game: min {t['min']:.2f}  p1 {t['p1']:.2f}  mean {t['mean']:.2f}")
        print(f"  flap-to-state latency: p50 {la['p50']:.1f} ms  p99 {la['p99']:.1f} ms  ({la['samples']} flaps)")
        print(f"  episodes: {finished} finished, {stored_acks} acknowledged, {in_db} in the database")
        for e in errors[:5]:
            print(f"  error: {e}")
        print("  OK" if ok else "  NOT MET")
    return 0 if ok else 1


def _q(values: np.ndarray, q: float) -> float | None:
    return float(np.percentile(values, q)) if values.size else None


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m demoshape.tools.server_bench")
    p.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--server", default=None)
    p.add_argument("--bots", type=int, default=100)
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--player", default="bench")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    if args.worker:
        return _worker(args)
    return run_server_bench(args.server, args.bots, args.seconds, args.json)


if __name__ == "__main__":
    sys.exit(main())
