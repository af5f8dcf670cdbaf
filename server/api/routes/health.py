"""``GET /api/health`` and ``GET /api/stats``."""

from __future__ import annotations

import os
import socket
from typing import Any, Literal

from fastapi import APIRouter
from pydantic import BaseModel, Field

from demoshape.server.api.deps import DbDep, HubDep, SettingsDep
from demoshape.server.errors import ApiError
from demoshape.server.instances import instance_name
from demoshape.server.play.ws_protocol import PlayWebSocketProtocol
from demoshape.storage import data
from demoshape.storage.db import ping

router = APIRouter(tags=["health"])


class TickMs(BaseModel):
    """The ticker's own work per tick (ms) over the last 10,000 ticks; null before the first tick."""

    p50: float | None
    p99: float | None
    max: float | None


class HealthOut(BaseModel):
    status: Literal["ok"]
    database: str = Field(description="sqlite or postgresql")
    tick_rate: float
    live_games: int
    sockets: int
    ticks: int
    episodes_finished: int
    episodes_stored: int
    writes_pending: int
    writes_failed: int
    tick_ms: TickMs
    tick_late_ms: TickMs = Field(description="how late each group of games started its tick (the loop was busy)")
    frames_via: Literal["sender_thread", "event_loop", "asgi", "none"] = Field(
        description="how the last play socket's frames are written (server/play/ws_protocol.py); none: no socket yet"
    )
    slow_sockets_dropped: int = Field(description="play sockets dropped because their client stopped reading")
    instance: str = Field(description="which process answered: DEMOSHAPE_INSTANCE / serve --instance")
    pid: int = Field(description="that process's id")
    host: str = Field(description="the machine (or container) it runs on")


class SourceCounts(BaseModel):
    episodes: int
    successful_episodes: int


class StatsOut(BaseModel):
    players: int
    sessions: int
    games: int
    episodes: int
    successful_episodes: int
    success_rate: float | None = Field(description="null before the first episode")
    by_source: dict[str, SourceCounts]


@router.get("/health", response_model=HealthOut)
def health(db: DbDep, hub: HubDep, settings: SettingsDep) -> dict[str, Any]:
    """``{"status": "ok"}`` when the database answers; 503 otherwise."""
    try:
        ping(db)
    except Exception as exc:
        raise ApiError(503, "database_unavailable", f"the database does not answer: {type(exc).__name__}") from None
    return {
        "status": "ok",
        "database": settings.backend(),
        "tick_rate": settings.tick_rate,
        "live_games": len(hub.games),
        "sockets": len(hub.connections),
        "ticks": hub.ticks,
        "episodes_finished": hub.episodes_finished,
        "episodes_stored": hub.writer.stats.episodes,
        "writes_pending": hub.writer.pending(),
        "writes_failed": hub.writer.stats.failures,
        "tick_ms": hub.tick_ms(),
        "tick_late_ms": hub.late_ms(),
        "frames_via": hub.frames_via,
        "slow_sockets_dropped": PlayWebSocketProtocol.slow_dropped,
        **_process(settings),
    }


def _process(settings: SettingsDep) -> dict[str, Any]:
    """Which process answered: behind a proxy, several serve the same database."""
    host = socket.gethostname()
    return {"instance": instance_name(settings), "pid": os.getpid(), "host": host}


@router.get("/stats", response_model=StatsOut)
def stats(db: DbDep) -> dict[str, Any]:
    """Counts of players, sessions, games and episodes, and the success rate of episodes."""
    return data.stats(db)
