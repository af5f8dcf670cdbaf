"""Stored episodes in batches, for exports of any size: keyset pagination over the export's order.

Each batch is its own short query (``WHERE (created_at, id) > last ORDER BY created_at, id LIMIT n``), so an export
of 100,000 episodes holds no cursor open, keeps one batch in memory at a time, and reads them in the order of
``iter_demonstrations`` (oldest first). Columns are selected, not ORM objects: an export touches every byte once.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from datetime import datetime
from typing import Any

import numpy as np
from sqlalchemy import select, tuple_
from sqlalchemy.orm import Session

from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.storage.data.codec import unpack
from demoshape.storage.data.demonstrations import DemoFilter, _filtered
from demoshape.storage.models import EpisodeRecord, GameRecord, GameStatus, Player


@dataclass(frozen=True)
class EpisodeLabels:
    """The curation labels in effect for one episode (its own, else its game's): each may be unset."""

    excluded: bool | None = None
    quality: str | None = None
    reason: str | None = None


@dataclass(frozen=True)
class StoredEpisode:
    """One stored episode with what an export writes about it (its game's seed, physics, player, source)."""

    game_id: str
    episode_index: int
    """The episode's index within its game."""
    success: bool
    complete: bool
    length: int
    start_tick: int
    window_middle: float
    created_at: datetime | None
    seed: int
    source: str
    status: str
    """The game's :class:`GameStatus`; ``imported`` games were not simulated by this server."""
    physics: dict[str, Any]
    player: str
    arrays: dict[str, np.ndarray]
    labels: EpisodeLabels | None = None
    """The researcher's curation labels in effect for the episode, where the database has them."""

    @property
    def recorded(self) -> bool:
        """Whether this server simulated the game from the player's inputs (not an imported trajectory)."""
        return self.status != GameStatus.IMPORTED


_COLUMNS = (
    EpisodeRecord.id,
    EpisodeRecord.created_at,
    EpisodeRecord.game_id,
    EpisodeRecord.index,
    EpisodeRecord.success,
    EpisodeRecord.complete,
    EpisodeRecord.length,
    EpisodeRecord.start_tick,
    EpisodeRecord.window_middle,
    GameRecord.seed,
    GameRecord.source,
    GameRecord.status,
    GameRecord.physics,
    Player.name,
    *(getattr(EpisodeRecord, name) for name in TRAJECTORY_FIELDS),
)


def iter_episode_batches(db: Session, f: DemoFilter, batch: int = 500) -> Iterator[list[StoredEpisode]]:
    """The episodes ``f`` selects, ``batch`` at a time, oldest first (the order of every export)."""
    if batch < 1:
        raise ValueError("batch must be at least 1")
    after: tuple[datetime, int] | None = None
    while True:
        stmt = _filtered(select(*_COLUMNS), f).order_by(EpisodeRecord.created_at, EpisodeRecord.id).limit(batch)
        if after is not None:
            stmt = stmt.where(tuple_(EpisodeRecord.created_at, EpisodeRecord.id) > tuple_(*after))
        rows = db.execute(stmt).all()
        if not rows:
            return
        yield [_episode(row) for row in rows]
        if len(rows) < batch:
            return
        after = (rows[-1][1], rows[-1][0])  # (created_at, id) of the last row


def _episode(row: Any) -> StoredEpisode:
    # by position: a Row's attribute ``t`` would be its deprecated tuple accessor, not the column
    _, created_at, game_id, index, success, complete, length, start_tick, window_middle, *rest = row
    seed, source, status, physics, player, *arrays = rest
    return StoredEpisode(
        game_id=game_id,
        episode_index=index,
        success=success,
        complete=complete,
        length=length,
        start_tick=start_tick,
        window_middle=window_middle,
        created_at=created_at,
        seed=seed,
        source=source,
        status=status,
        physics=physics,
        player=player,
        arrays={name: unpack(name, raw) for name, raw in zip(TRAJECTORY_FIELDS, arrays, strict=True)},
    )
