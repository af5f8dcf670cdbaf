"""Curation: researchers' labels on episodes and games, and the audit log every change goes to.

An episode's effective label is its own ``excluded`` / ``quality`` where set, else its game's (a label with
``episode_index`` = ``GAME_LABEL``), else included without a quality. Every change writes one audit entry with
the label before and after, in the caller's transaction (like the data functions, these never commit).
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from demoshape.storage.data.codec import episode_id, split_episode_id
from demoshape.storage.data.demonstrations import DemoFilter, count_demonstrations, keys_in_games
from demoshape.storage.models import GAME_LABEL, AuditEntry, EpisodeRecord, GameRecord, Label, utcnow


@dataclass(frozen=True)
class Effective:
    """An episode's label as the filters see it, and which label decided it."""

    excluded: bool
    quality: str | None
    reason: str
    source: str | None
    """``episode``, ``game`` or None (no label)."""


def target_name(game_id: str, index: int) -> str:
    return f"game:{game_id}" if index == GAME_LABEL else f"episode:{episode_id(game_id, index)}"


def label_state(row: Label | None) -> dict[str, Any] | None:
    if row is None:
        return None
    return {"excluded": row.excluded, "quality": row.quality, "reason": row.reason}


def get_label(db: Session, game_id: str, index: int) -> Label | None:
    return db.scalar(select(Label).where(Label.game_id == game_id, Label.episode_index == index))


def episode_exists(db: Session, game_id: str, index: int) -> bool:
    found = db.scalar(select(EpisodeRecord.id).where(EpisodeRecord.game_id == game_id, EpisodeRecord.index == index))
    return found is not None


def game_exists(db: Session, game_id: str) -> bool:
    return db.scalar(select(GameRecord.id).where(GameRecord.id == game_id)) is not None


def set_label(
    db: Session,
    game_id: str,
    index: int,
    *,
    excluded: bool | None,
    quality: str | None,
    reason: str,
    actor: str,
) -> tuple[Label, AuditEntry]:
    """Replaces the label of an episode (or of a game: ``index`` = ``GAME_LABEL``) and audits the change."""
    row = get_label(db, game_id, index)
    before = label_state(row)
    if row is None:
        row = Label(game_id=game_id, episode_index=index, excluded=excluded, quality=quality, reason=reason)
        db.add(row)
    else:
        row.excluded, row.quality, row.reason, row.updated_at = excluded, quality, reason, utcnow()
    db.flush()
    entry = audit(db, actor, "label", target_name(game_id, index), before, label_state(row))
    return row, entry


def audit(
    db: Session,
    actor: str,
    action: str,
    target: str,
    before: dict[str, Any] | None,
    after: dict[str, Any] | None,
) -> AuditEntry:
    entry = AuditEntry(actor=actor, action=action, target=target, before=before, after=after)
    db.add(entry)
    db.flush()
    return entry


def list_labels(
    db: Session, *, excluded: bool | None = None, limit: int = 50, offset: int = 0
) -> tuple[int, list[Label]]:
    stmt = select(Label)
    count = select(func.count(Label.id))
    if excluded is not None:
        stmt, count = stmt.where(Label.excluded == excluded), count.where(Label.excluded == excluded)
    rows = db.scalars(stmt.order_by(Label.updated_at.desc(), Label.id.desc()).limit(limit).offset(offset))
    return int(db.scalar(count) or 0), list(rows)


def list_audit(
    db: Session, *, action: str | None = None, limit: int = 50, offset: int = 0
) -> tuple[int, list[AuditEntry]]:
    """Newest first."""
    stmt = select(AuditEntry)
    count = select(func.count(AuditEntry.id))
    if action is not None:
        stmt, count = stmt.where(AuditEntry.action == action), count.where(AuditEntry.action == action)
    rows = db.scalars(stmt.order_by(AuditEntry.id.desc()).limit(limit).offset(offset))
    return int(db.scalar(count) or 0), list(rows)


def latest_audit_id(db: Session) -> int:
    """The newest audit entry's id (0: none yet): with it, any labels state can be told from a later one."""
    return int(db.scalar(select(func.max(AuditEntry.id))) or 0)


def excluded_count(db: Session) -> int:
    """Stored episodes excluded now (by their own label or their game's)."""
    return count_demonstrations(db, DemoFilter(excluded=True))


def effective(db: Session, keys: Iterable[tuple[str, int]]) -> dict[tuple[str, int], Effective]:
    """The effective labels of these episodes (game id, index); an episode without any label is left out."""
    wanted = list(keys)
    games = sorted({g for g, _ in wanted})
    labels: dict[tuple[str, int], Label] = {}
    for start in range(0, len(games), 500):
        chunk = games[start : start + 500]
        for row in db.scalars(select(Label).where(Label.game_id.in_(chunk))):
            labels[(row.game_id, row.episode_index)] = row
    out: dict[tuple[str, int], Effective] = {}
    for game_id, index in wanted:
        own, game = labels.get((game_id, index)), labels.get((game_id, GAME_LABEL))
        if own is None and game is None:
            continue
        excluded = own.excluded if own is not None and own.excluded is not None else None
        if excluded is None:
            excluded = bool(game.excluded) if game is not None and game.excluded is not None else False
        quality = own.quality if own is not None and own.quality is not None else (game.quality if game else None)
        decided = own if own is not None and (own.excluded is not None or own.quality is not None) else game
        source = None if decided is None else ("game" if decided is game else "episode")
        out[(game_id, index)] = Effective(excluded, quality, decided.reason if decided else "", source)
    return out


def usable_ids(db: Session, ids: Sequence[str]) -> list[str]:
    """Those of ``ids`` still stored and not excluded now, in the order given (what a recompute uses)."""
    wanted = [p for p in (split_episode_id(i) for i in ids) if p is not None]
    keep: set[tuple[str, int]] = set()
    games = sorted({g for g, _ in wanted})
    for start in range(0, len(games), 500):
        chunk = games[start : start + 500]
        keep |= keys_in_games(db, DemoFilter(), chunk)
    return [episode_id(g, i) for g, i in wanted if (g, i) in keep]


def ids_digest(ids: Sequence[str]) -> str:
    """SHA-256 of the episode ids in order, one per line: names the exact selection in a few characters."""
    return hashlib.sha256("\n".join(ids).encode()).hexdigest()


def selection_state(db: Session, ids: Sequence[str]) -> dict[str, Any]:
    """What an analysis records of the labels it was selected under (``params.labels``)."""
    return {
        "audit_id": latest_audit_id(db),
        "excluded_episodes": excluded_count(db),
        "episodes": len(ids),
        "episode_ids_sha256": ids_digest(ids),
    }
