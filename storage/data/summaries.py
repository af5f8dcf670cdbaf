"""Counts over the stored episodes: the stats route's totals and the dashboards' small lists and series."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from demoshape.storage.models import EpisodeRecord, GameRecord, Player, PlaySession


def stats(db: Session) -> dict[str, Any]:
    episodes = int(db.scalar(select(func.count(EpisodeRecord.id))) or 0)
    successes = int(db.scalar(select(func.count(EpisodeRecord.id)).where(EpisodeRecord.success)) or 0)
    by_source: dict[str, dict[str, int]] = {}
    rows = db.execute(
        select(
            GameRecord.source,
            func.count(EpisodeRecord.id),
            func.count(EpisodeRecord.id).filter(EpisodeRecord.success),
        )
        .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
        .group_by(GameRecord.source)
    )
    for source, n, ok in rows:
        by_source[source] = {"episodes": int(n), "successful_episodes": int(ok)}
    return {
        "players": int(db.scalar(select(func.count(Player.id))) or 0),
        "sessions": int(db.scalar(select(func.count(PlaySession.id))) or 0),
        "games": int(db.scalar(select(func.count(GameRecord.id))) or 0),
        "episodes": episodes,
        "successful_episodes": successes,
        "success_rate": successes / episodes if episodes else None,
        "by_source": by_source,
    }


def player_counts(db: Session) -> list[dict[str, Any]]:
    """Per player name and source: how many episodes, how many of them successful (by name, then source)."""
    stmt = (
        select(
            Player.name,
            GameRecord.source,
            func.count(EpisodeRecord.id),
            func.count(EpisodeRecord.id).filter(EpisodeRecord.success),
        )
        .join(GameRecord, GameRecord.player_id == Player.id)
        .join(EpisodeRecord, EpisodeRecord.game_id == GameRecord.id)
        .group_by(Player.name, GameRecord.source)
        .order_by(Player.name, GameRecord.source)
    )
    return [{"player": p, "source": s, "episodes": int(n), "successful": int(ok)} for p, s, n, ok in db.execute(stmt)]


def episode_outcomes(db: Session, source: str | None = None) -> list[tuple[datetime, bool]]:
    """(stored at, success) of every episode, of one source or all."""
    stmt = select(EpisodeRecord.created_at, EpisodeRecord.success).join(
        GameRecord, EpisodeRecord.game_id == GameRecord.id
    )
    if source is not None:
        stmt = stmt.where(GameRecord.source == source)
    return [(t, bool(ok)) for t, ok in db.execute(stmt)]
