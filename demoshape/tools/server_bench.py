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
import io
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
from demoshape.tools.proxy import Backend, Proxy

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


def run_server_bench(
    server_url: str | None,
    bots: int,
    seconds: float,
    as_json: bool,
    processes: int = 1,
    database: str | None = None,
) -> int:
    """K bots for T seconds; exit code 0 when the targets hold (>= 29.5 ticks/s, p99 <= 50 ms, none lost).

    Without ``server_url``: ``processes`` servers are started on ``database`` (default: a temporary SQLite file,
    for one process only), with HAProxy in front of them when there are several (:mod:`.proxy`); the bots then
    connect through it, as a lab's players would."""
    if server_url is not None:
        token = os.environ.get("DEMOSHAPE_RESEARCHER_TOKEN")  # a running server's, to count the stored episodes
        return _bench(server_url.rstrip("/"), bots, seconds, as_json, token)
    if processes > 1 and (database is None or database.startswith("sqlite")):
        raise SystemExit("several processes share one PostgreSQL: give --database postgresql+psycopg://...")
    token = uuid.uuid4().hex
    env = {"DEMOSHAPE_RESEARCHER_TOKEN": token, "DEMOSHAPE_EMBEDDED_WORKER": "false"}
    procs: list[subprocess.Popen[bytes]] = []
    proxy = None
    with tempfile.TemporaryDirectory(prefix="demoshape-bench-") as tmp:
        try:
            backends = []
            for i in range(processes):
                port = free_port()
                root = Path(tmp) / f"app{i + 1}"
                root.mkdir()
                procs.append(
                    start_server(root, port, env={**env, "DEMOSHAPE_INSTANCE": f"app{i + 1}"}, database=database)
                )
                backends.append(Backend(f"app{i + 1}", f"127.0.0.1:{port}"))
            url = f"http://{backends[0].address}"
            if processes > 1:
                proxy = Proxy(Path(tmp), free_port(), free_port(), backends).start()
                url = proxy.url
            return _bench(url, bots, seconds, as_json, token, [f"http://{b.address}" for b in backends])
        finally:
            if proxy is not None:
                proxy.stop()
            for proc in procs:
                proc.terminate()
            for proc in procs:
                try:
                    proc.wait(30)
                except subprocess.TimeoutExpired:
                    proc.kill()


def _bench(
    url: str, bots: int, seconds: float, as_json: bool, token: str | None, backends: list[str] | None = None
) -> int:
    """The run itself, against ``url`` (``backends``: the processes behind it, asked one by one for health)."""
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
    healths = [_settled_health(u) for u in (backends or [url])]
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
        "processes": len(healths),
        "server": healths[0] if len(healths) == 1 else healths,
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
        print(
            f"{bots} bots for {seconds:g} s ({report['games']} games, {workers} bot processes, "
            f"{len(healths)} server processes)"
        )
        print(f"  ticks/s per game: min {t['min']:.2f}  p1 {t['p1']:.2f}  mean {t['mean']:.2f}")
        print(f"  flap-to-state latency: p50 {la['p50']:.1f} ms  p99 {la['p99']:.1f} ms  ({la['samples']} flaps)")
        print(f"  episodes: {finished} finished, {stored_acks} acknowledged, {in_db} in the database")
        for e in errors[:5]:
            print(f"  error: {e}")
        print("  OK" if ok else "  NOT MET")
    return 0 if ok else 1


def run_ladder(
    ladder: list[int], runs: int, seconds: float, processes: int, database: str | None, server_url: str | None
) -> int:
    """The largest K that holds: ``runs`` runs at each K of ``ladder`` (fresh servers each run), a line per run
    with the load average before it, and the largest K whose runs all held. Exit code 0 if one did."""
    held = []
    print(f"server processes: {processes}; {runs} runs of {seconds:g} s per K; database: {database or 'SQLite'}")
    print(f"{'K':>6} {'run':>4} {'load':>5} {'tps min':>8} {'p50 ms':>7} {'p99 ms':>7} {'stored':>13}  result")
    for k in ladder:
        oks = []
        for r in range(runs):
            load = os.getloadavg()[0]
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                run_server_bench(server_url, k, seconds, True, processes, database)
            rep = json.loads(out.getvalue().strip().splitlines()[-1])
            t, la = rep["ticks_per_second"], rep["latency_ms"]
            stored = f"{rep['episodes_in_database']}/{rep['episodes_finished']}"
            print(
                f"{k:>6} {r + 1:>4} {load:>5.2f} {t['min'] or 0:>8.2f} {la['p50'] or 0:>7.1f} {la['p99'] or 0:>7.1f} "
                f"{stored:>13}  {'OK' if rep['ok'] else 'NOT MET'}",
                flush=True,
            )
            oks.append(rep["ok"])
        if all(oks):
            held.append(k)
    best = max(held, default=None)
    print(f"largest K that held {runs} of {runs} runs: {best if best is not None else 'none'}")
    return 0 if best is not None else 1


def _settled_health(url: str) -> dict[str, Any]:
    """A server's ``/api/health`` once its writer has committed everything the bots were told about."""
    health = httpx.get(f"{url}/api/health", timeout=30).json()
    for _ in range(100):
        if health.get("writes_pending", 0) == 0:
            break
        time.sleep(0.1)
        health = httpx.get(f"{url}/api/health", timeout=30).json()
    return dict(health)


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
    p.add_argument("--processes", type=int, default=1, help="servers to start (several: behind HAProxy)")
    p.add_argument("--database", default=None, help="the servers' database (several processes: PostgreSQL)")
    p.add_argument("--ladder", default=None, help="comma-separated K: find the largest that holds every run")
    p.add_argument("--runs", type=int, default=3, help="runs per K of --ladder")
    args = p.parse_args(argv)
    if args.worker:
        return _worker(args)
    if args.ladder:
        ks = [int(k) for k in args.ladder.split(",")]
        return run_ladder(ks, args.runs, args.seconds, args.processes, args.database, args.server)
    return run_server_bench(args.server, args.bots, args.seconds, args.json, args.processes, args.database)


if __name__ == "__main__":
    sys.exit(main())
