"""Server subcommands (``serve``, ``bot``, ``verify``), registered by :mod:`demoshape.cli`."""

from __future__ import annotations

import argparse
import os


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Adds the server's subcommands."""
    p = sub.add_parser("serve", help="run the recording server (FastAPI on uvicorn)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    p.add_argument(
        "--database",
        default=None,
        metavar="URL",
        help="SQLAlchemy URL; default DEMOSHAPE_DATABASE_URL or SQLite in DEMOSHAPE_DATA_DIR",
    )
    p.add_argument("--data-dir", default=None, help="data folder (default DEMOSHAPE_DATA_DIR or ./data)")
    p.add_argument("--log-level", default=os.environ.get("DEMOSHAPE_LOG_LEVEL", "warning"),
                   help="uvicorn's log level (default DEMOSHAPE_LOG_LEVEL or warning); tokens are always redacted")
    p.set_defaults(run=_serve)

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

    p = sub.add_parser("worker", help="run analyses and learning runs queued in the database (beside serve)")
    p.add_argument("--database", default=None, metavar="URL", help="SQLAlchemy URL (default as for serve)")
    p.add_argument("--data-dir", default=None)
    p.set_defaults(run=_worker)

    p = sub.add_parser("soak", help="K bot players (some misbehaving) for T minutes; tick rate, latency, "
                       "memory, reconciliation")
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
    p.add_argument("--database", default=None, metavar="URL", help="SQLAlchemy URL (default as for serve)")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=_verify)


def _settings(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from server.settings import Settings

    overrides = {}
    if getattr(args, "database", None):
        overrides["database_url"] = args.database
    if getattr(args, "data_dir", None):
        overrides["data_dir"] = args.data_dir
    return Settings(**overrides)


def _serve(args: argparse.Namespace) -> int:
    import uvicorn

    from server.app import create_app

    settings = _settings(args)
    app = create_app(settings)
    uvicorn.run(
        app,
        host=args.host,
        port=args.port,
        log_level=args.log_level,
        ws="websockets-sansio",
        ws_max_size=settings.max_message_bytes,
        lifespan="on",
        access_log=False,
    )
    return 0


def _bot(args: argparse.Namespace) -> int:
    from server.bot import run_bots_cli

    return run_bots_cli(args)


def _soak(args: argparse.Namespace) -> int:
    from server.soak import main

    argv = ["--players", str(args.players), "--minutes", str(args.minutes), "--misbehaving", str(args.misbehaving),
            "--seed", str(args.seed)]
    for name in ("warmup", "server", "database", "server_pid"):
        if getattr(args, name) is not None:
            argv += [f"--{name.replace('_', '-')}", str(getattr(args, name))]
    return main(argv + (["--json"] if args.json else []))


def _verify(args: argparse.Namespace) -> int:
    from server.verify import run_verify

    return run_verify(_settings(args), as_json=args.json)


def _worker(args: argparse.Namespace) -> int:
    from server.jobs.worker import worker_main

    worker_main(_settings(args).model_dump())
    return 0
