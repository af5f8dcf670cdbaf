"""``GET /api/health`` and ``GET /api/stats``."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from demoshape.server.api.deps import DbDep, HubDep, SettingsDep
from demoshape.server.errors import ApiError
from demoshape.storage import data
from demoshape.storage.db import ping

router = APIRouter(tags=["health"])


@router.get("/health")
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
    }


@router.get("/stats")
def stats(db: DbDep) -> dict[str, Any]:
    """Counts of players, sessions, games and episodes, and the success rate of episodes."""
    return data.stats(db)
