"""Server subcommands: ``serve`` (the app) and ``worker`` (jobs queued in the database)."""

from __future__ import annotations

import argparse
import os
import socket
import sys
from typing import Any


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    """Adds ``serve`` and ``worker``."""
    p = sub.add_parser("serve", help="run the recording server (FastAPI on uvicorn)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    add_database_options(p, for_serve=True)
    p.add_argument(
        "--instance",
        default=None,
        metavar="NAME",
        help="this process's name in /api/health, when several run behind a proxy (default DEMOSHAPE_INSTANCE "
        "or host:port)",
    )
    p.add_argument(
        "--log-level",
        default=os.environ.get("DEMOSHAPE_LOG_LEVEL", "warning"),
        help="uvicorn's log level (default DEMOSHAPE_LOG_LEVEL or warning); tokens are always redacted",
    )
    p.set_defaults(run=_serve)

    p = sub.add_parser("worker", help="run analyses and learning runs queued in the database (beside serve)")
    add_database_options(p)
    p.set_defaults(run=_worker)


def add_database_options(p: argparse.ArgumentParser, for_serve: bool = False) -> None:
    """``--database`` and ``--data-dir``, the same for every command that opens the database."""
    p.add_argument(
        "--database",
        default=None,
        metavar="URL",
        help="SQLAlchemy URL; default DEMOSHAPE_DATABASE_URL or SQLite in DEMOSHAPE_DATA_DIR"
        if for_serve
        else "SQLAlchemy URL (default as for serve)",
    )
    p.add_argument("--data-dir", default=None, help="data folder (default DEMOSHAPE_DATA_DIR or ./data)")


def settings_from(args: argparse.Namespace) -> Any:
    """The server's :class:`~demoshape.server.settings.Settings`, with ``--database``/``--data-dir`` applied."""
    from demoshape.server.settings import Settings

    overrides = {}
    if getattr(args, "database", None):
        overrides["database_url"] = args.database
    if getattr(args, "instance", None):
        overrides["instance"] = args.instance
    if getattr(args, "data_dir", None):
        overrides["data_dir"] = args.data_dir
    return Settings(**overrides)


def _serve(args: argparse.Namespace) -> int:
    import uvicorn

    from demoshape.server.app import create_app
    from demoshape.server.play.ws_protocol import PlayWebSocketProtocol

    settings = settings_from(args)
    if not _database_answers(settings.resolved_database_url()):
        return 2
    if not settings.instance:
        settings.instance = f"{socket.gethostname()}:{args.port}"
    app = create_app(settings)

    class PlayServer(uvicorn.Server):
        """Ends the live games and closes the play sockets as ``docs/protocol.md`` says (``over`` with
        ``server_stopped``, then 1001) before uvicorn drops the connections itself (with 1012)."""

        async def shutdown(self, sockets: Any = None) -> None:
            hub = getattr(app.state, "hub", None)
            if hub is not None:
                await hub.close_sockets()
            await super().shutdown(sockets)

    config = uvicorn.Config(
        app,
        host=args.host,
        port=args.port,
        log_level=args.log_level,
        ws=PlayWebSocketProtocol,
        # State frames are ~150 bytes: compressing each costs more CPU per game than the bytes are worth.
        ws_per_message_deflate=False,
        # The app itself refuses frames over the limit, with the documented message_too_big error; the WebSocket
        # layer only cuts what is far bigger (with a bare 1009).
        ws_max_size=max(64 * 1024, 16 * settings.max_message_bytes),
        lifespan="on",
        access_log=False,
    )
    PlayServer(config).run()
    return 0


def _worker(args: argparse.Namespace) -> int:
    from demoshape.server.jobs.worker import worker_main

    worker_main(settings_from(args).worker_config())
    return 0


def _database_answers(url: str) -> bool:
    """Whether the database answers; if not, says so in one line on stderr (a container with a wrong URL then
    exits with that line, not with the startup's traceback). SQLite is left to the startup, which makes its folder."""
    if url.startswith("sqlite"):
        return True
    from demoshape.storage.db import DatabaseUnreachable, check_reachable, make_engine

    engine = make_engine(url)
    try:
        check_reachable(engine)
    except DatabaseUnreachable as e:
        print(f"demoshape serve: {e}", file=sys.stderr)
        return False
    finally:
        engine.dispose()
    return True
