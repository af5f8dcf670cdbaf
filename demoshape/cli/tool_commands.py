"""Tool subcommands: ``bot``, ``soak``, ``verify`` and ``bench`` (clients and measurements of the app)."""

from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

from demoshape.cli.server_commands import add_database_options, settings_from


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    """Adds ``bot``, ``soak``, ``verify`` and ``bench``."""
    p = sub.add_parser("bot", help="the demonstrator playing through the real protocol")
    p.add_argument("--server", default="http://127.0.0.1:8000", help="server URL")
    p.add_argument("--games", type=int, default=20, help="games to play in all (default 20)")
    p.add_argument("--concurrency", type=int, default=4, help="games at once (default 4)")
    p.add_argument("--player", default="bot", help="player name of the bot's session")
    p.add_argument("--skill", type=float, default=0.8, help="demonstrator skill in [0, 1]")
    p.add_argument("--seed", type=int, default=0, help="seed of the demonstrators' own generators")
    p.add_argument("--max-ticks", type=int, default=None, help="end each game after this many ticks")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=_bot)

    p = sub.add_parser(
        "soak", help="K bot players (some misbehaving) for T minutes; tick rate, latency, memory, reconciliation"
    )
    p.add_argument("--players", type=int, default=200)
    p.add_argument("--minutes", type=float, default=10.0)
    p.add_argument("--misbehaving", type=float, default=0.1)
    p.add_argument("--warmup", type=float, default=None)
    p.add_argument("--server", default=None)
    p.add_argument("--database", default=None)
    p.add_argument("--server-pid", type=int, default=None)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=_soak)

    p = sub.add_parser("verify", help="replay every stored game and report any that does not match")
    add_database_options(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=_verify)

    b = sub.add_parser("bench", help="throughput of the learning kernel and visit counting, or of the server")
    b.add_argument("what", nargs="?", choices=("core", "server", "sweep", "latency"), default="core")
    b.add_argument("--cells", type=int, default=6, help="bench sweep: cells (fig3 studies) to run each way")
    b.add_argument("--json", action="store_true", help="print one JSON document")
    b.add_argument("--server", help="bench server: URL of a running server (default: start one)")
    b.add_argument("--bots", type=int, default=500, help="bench server: concurrent bot games")
    b.add_argument("--seconds", type=float, default=20.0, help="bench server: duration")
    b.add_argument(
        "--processes", type=int, default=1, help="bench server: server processes to start (several: behind HAProxy)"
    )
    b.add_argument("--database", help="bench server: the started servers' database (several: PostgreSQL)")
    b.add_argument("--delays", default="0,25,50,100,150", help="bench latency: one-way delays, ms")
    b.add_argument("--jitter", type=float, default=10.0, help="bench latency: +- jitter of the jittered rows, ms")
    b.add_argument("--jitter-at", default="50,100", help="bench latency: delays also run with jitter ('' none)")
    b.add_argument("--games", type=int, default=2, help="bench latency: games per delay")
    b.add_argument("--tubes", type=int, default=6, help="bench latency: tubes the controller passes per game")
    b.add_argument("--min-play", type=float, default=20.0, help="bench latency: seconds of play per delay, at least")
    b.set_defaults(run=_bench)


def _bot(args: argparse.Namespace) -> int:
    from demoshape.tools.bot import run_bots_cli

    return run_bots_cli(args)


def _soak(args: argparse.Namespace) -> int:
    from demoshape.tools.soak import main

    argv = [
        "--players",
        str(args.players),
        "--minutes",
        str(args.minutes),
        "--misbehaving",
        str(args.misbehaving),
        "--seed",
        str(args.seed),
    ]
    for name in ("warmup", "server", "database", "server_pid"):
        if getattr(args, name) is not None:
            argv += [f"--{name.replace('_', '-')}", str(getattr(args, name))]
    return main(argv + (["--json"] if args.json else []))


def _verify(args: argparse.Namespace) -> int:
    from demoshape.tools.verify import run_verify

    return run_verify(settings_from(args), as_json=args.json)


def _bench(args: argparse.Namespace) -> int:
    if args.what == "latency":
        return _bench_latency(args)
    if args.what == "sweep":
        return _bench_sweep(args)
    if args.what == "server":
        from demoshape.tools.server_bench import run_server_bench

        return run_server_bench(
            args.server, args.bots, args.seconds, args.json, args.processes, getattr(args, "database", None)
        )
    from demoshape.tools.core_bench import run_core_bench

    figures = run_core_bench()
    if args.json:
        print(json.dumps(figures, indent=2))
    else:
        q, v = figures["qlearning"], figures["visits"]
        print(f"machine: {os.cpu_count()} cores; maze {q['maze']}")
        print(f"Q-learning kernel, one core : {q['kernel_steps_per_s'] / 1e6:8.1f} M agent-steps/s")
        print(
            f"Q-learning kernel, all cores: {q['parallel_steps_per_s'] / 1e6:8.1f} M agent-steps/s "
            f"({q['parallel_speedup']:.2f}x one core, {q['threads']} threads, {q['default_lanes']} lanes a thread)"
        )
        lanes = ", ".join(f"{n}: {rate / 1e6:.1f}" for n, rate in q["lanes_steps_per_s"].items())
        print(
            f"{'kernel, ' + str(q['interleaved_lanes']) + ' runs interleaved':<28}: "
            f"{q['interleaved_steps_per_s'] / 1e6:8.1f} M agent-steps/s (one core; M/s by lanes {lanes})"
        )
        if q["c_steps_per_s"] is None:
            print(f"tight serial C loop         : not measured ({q['c_unavailable']})")
        else:
            print(
                f"tight serial C loop         : {q['c_steps_per_s'] / 1e6:8.1f} M agent-steps/s ({q['c_compiler']}; "
                f"kernel = {q['kernel_vs_c']:.2f}x C, serial kernel = {q['serial_kernel_vs_c']:.2f}x C)"
            )
        print(
            f"pure-Python loop            : {q['python_steps_per_s'] / 1e6:8.3f} M agent-steps/s "
            f"(kernel = {q['kernel_vs_python']:.0f}x Python)"
        )
        print(
            f"visit counting, radius {v['radius']:g}   : {v['visits_per_s'] / 1e6:8.1f} M visits/s "
            f"({v['vs_brute']:.0f}x the brute force)"
        )
    return 0


def _bench_sweep(args: argparse.Namespace) -> int:
    from demoshape.tools.sweep_bench import SCALES, run_sweep_bench

    if not 1 <= args.cells <= len(SCALES):
        print(f"demoshape: --cells: 1 to {len(SCALES)}, got {args.cells}", file=sys.stderr)
        return 2
    f = run_sweep_bench(args.cells)
    if args.json:
        print(json.dumps(f, indent=2))
        return 0
    print(f"sweep of {f['cells']} cells, each {f['cell']}; {f['cores']} cores")
    print(
        f"locally                  : {f['local_s']:6.1f} s ({f['local_cells_per_min']:.1f} cells/min; "
        f"100 cells ~ {f['local_100_cells_s']:.0f} s)"
    )
    print(
        f"Dask, {f['dask_workers']} loopback workers : {f['dask_s']:6.1f} s ({f['dask_cells_per_min']:.1f} cells/min; "
        f"{f['dask_vs_local']:.2f}x the local time; same numbers)"
    )
    return 0


def _bench_latency(args: argparse.Namespace) -> int:
    from demoshape.tools.latency_bench import Plan, default_delays, run_latency_bench

    try:
        delays = [float(d) for d in args.delays.split(",") if d.strip()]
        jitter_at = [float(d) for d in args.jitter_at.split(",") if d.strip()]
    except ValueError:
        print("demoshape: --delays and --jitter-at take comma-separated milliseconds", file=sys.stderr)
        return 2
    if (
        not delays
        or min(delays + jitter_at) < 0
        or args.jitter < 0
        or args.games < 1
        or args.tubes < 1
        or args.min_play < 0
    ):
        print("demoshape: delays and jitter >= 0 ms, --games and --tubes >= 1", file=sys.stderr)
        return 2
    plan = Plan(
        default_delays(delays, args.jitter, jitter_at), games=args.games, tubes=args.tubes, min_play_s=args.min_play
    )
    return run_latency_bench(plan, args.server, args.json)
