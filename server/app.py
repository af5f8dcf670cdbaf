"""The FastAPI application: API under ``/api``, the play socket at ``/api/play``, ``web/`` at ``/``."""

from __future__ import annotations

import asyncio
import logging
import os
import secrets
import sys
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from importlib import resources
from pathlib import Path

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import JSONResponse
from fastapi.routing import APIRoute
from fastapi.staticfiles import StaticFiles
from starlette.routing import Match, Mount
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from demoshape.server import dashboard, errors, logsafe
from demoshape.server.api.deps import StrictQuery
from demoshape.server.api.routes import (
    analyses,
    dataset_exports,
    demonstrations,
    health,
    jobs,
    labels,
    parquet_export,
    participants,
    runs,
    sessions,
    studies,
    sweeps,
    withdrawals,
)
from demoshape.server.embedded_worker import EmbeddedWorker
from demoshape.server.instances import Liveness
from demoshape.server.play.hub import Hub
from demoshape.server.play.socket import router as play_router
from demoshape.server.settings import Settings
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade

log = logging.getLogger("demoshape.app")

WEB_DIR = Path(str(resources.files("demoshape.web")))
"""The game page and the dashboards: package data of ``demoshape.web`` (``web/`` in the repository)."""
TOKEN_FILE = "researcher_token"


def researcher_token(settings: Settings) -> str:
    """The configured token, or the one generated into the data folder on first start (printed once)."""
    if settings.researcher_token:
        return settings.researcher_token
    path = settings.data_dir / TOKEN_FILE
    if path.exists():
        return path.read_text().strip()
    token = secrets.token_urlsafe(32)
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(token + "\n")
    print(
        f"demoshape: generated the researcher token (stored in {path}, shown only now): {token}",
        file=sys.stderr,
        flush=True,
    )
    return token


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        logsafe.install()
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        engine = make_engine(settings.resolved_database_url())
        upgrade(engine)
        maker = make_sessionmaker(engine)
        liveness = Liveness(settings, maker)
        liveness.start()  # before the ticker: marks the games no live process plays (docs/operations.md)
        app.state.liveness = liveness
        app.state.engine = engine
        app.state.sessions = maker
        app.state.researcher_token = researcher_token(settings)
        app.state.session_limiter = sessions.new_limiter()
        hub = Hub(settings, maker)
        app.state.hub = hub
        hub.start()
        worker = EmbeddedWorker(settings) if settings.embedded_worker else None
        if worker is not None:
            worker.start()
        app.state.worker = worker
        try:
            yield
        finally:
            if worker is not None:
                worker.stop()
            await hub.stop()
            await asyncio.to_thread(liveness.stop)
            engine.dispose()

    app = FastAPI(
        title="demoshape recording server",
        version="0.1.0",
        lifespan=lifespan,
        description="Records Flappy Bird demonstrations over WebSockets (docs/protocol.md) and serves them over REST.",
        generate_unique_id_function=operation_id,
    )
    app.state.settings = settings
    errors.install(app)
    for module in (
        health,
        sessions,
        parquet_export,
        dataset_exports,
        demonstrations,
        analyses,
        runs,
        sweeps,
        jobs,
        studies,
        participants,
        labels,
        withdrawals,
    ):
        app.include_router(module.router, prefix="/api", responses=errors.COMMON_RESPONSES, dependencies=[StrictQuery])
    app.include_router(play_router)
    app.include_router(studies.page_router)
    app.include_router(dashboard.api, responses=errors.COMMON_RESPONSES, dependencies=[StrictQuery])
    app.include_router(dashboard.router)
    app.add_middleware(_ApiGuard)
    cors = settings.cors_origin_list()
    if cors:  # closed unless configured: without the middleware no response carries CORS headers
        app.add_middleware(
            CORSMiddleware,
            allow_origins=cors,
            allow_methods=["GET", "POST", "PUT", "DELETE"],
            allow_headers=["Authorization", "Content-Type", "X-Demoshape-Actor"],
            max_age=600,
        )
    app.router.routes.append(_WebMount("/", StaticFiles(directory=WEB_DIR, html=True), name="web"))
    return app


def operation_id(route: APIRoute) -> str:
    """``{tag}-{function}``, e.g. ``jobs-submit_run``: stable names for generated clients (the default spells out
    the path and method, so moving a route would rename its client function). Every router of the API has a tag."""
    return f"{route.tags[0]}-{route.name}" if route.tags else route.name


class _WebMount(Mount):
    """The game page at ``/``, never answering for ``/api``: a method an API route does not allow gets the
    router's 405 with the right ``Allow``, an unknown API path the JSON 404 (as do the package's Python files)."""

    def matches(self, scope: Scope) -> tuple[Match, Scope]:
        path = scope.get("path", "")
        if path == "/api" or path.startswith("/api/") or ".py" in path or "/__pycache__" in path:
            return Match.NONE, {}  # web/__init__.py only makes web/ package data; it is not a page
        return super().matches(scope)


class _ApiGuard:
    """A NUL character in a path or query is refused with 422 before any route sees it (PostgreSQL cannot
    hold one in a text value, so it would otherwise fail deep in a query as a 500); every HTTP response says
    ``X-Content-Type-Options: nosniff``, so no browser takes player-supplied text in JSON for HTML."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http":
            raw = scope.get("raw_path", b"") + b"?" + scope.get("query_string", b"")
            if b"%00" in raw or b"\x00" in raw or "\x00" in scope.get("path", ""):
                body = errors.error_body("invalid_request", "NUL characters are not allowed in paths or queries")
                await JSONResponse(body, 422, headers=_NOSNIFF)(scope, receive, send)
                return

            async def send_nosniff(message: Message) -> None:
                if message["type"] == "http.response.start":
                    message["headers"] = [*message.get("headers", []), (b"x-content-type-options", b"nosniff")]
                await send(message)

            await self.app(scope, receive, send_nosniff)
            return
        await self.app(scope, receive, send)


_NOSNIFF = {"X-Content-Type-Options": "nosniff"}
