"""Withdrawal: deleting one person's data everywhere in the database, and marking what was built on it.

The rule (``docs/curation.md``): the person's games, episodes, labels and sessions are deleted; their player row
stays with its name replaced by ``withdrawn`` (other tables may point at it, e.g. a study's participant, whose
status records the withdrawal); audit entries about their games lose target and contents. Analyses, runs and
sweeps that used any of their episodes are KEPT unchanged and MARKED (:class:`WithdrawnMark`); a recompute
queues a new one without the withdrawn data. Doing it again finds nothing left and reports zeros.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from datetime import UTC
from typing import Any

from sqlalchemy import Engine, delete, func, or_, select, update
from sqlalchemy.orm import Session

from demoshape.storage.data.codec import episode_id
from demoshape.storage.db import rows_changed
from demoshape.storage.jobs import new_id
from demoshape.storage.labels import audit
from demoshape.storage.models import (
    Analysis,
    AuditEntry,
    EpisodeRecord,
    GameRecord,
    Label,
    Player,
    PlaySession,
    Run,
    Sweep,
    Withdrawal,
    WithdrawnMark,
)

WITHDRAWN_NAME = "withdrawn"
"""The name a withdrawn player's row keeps."""
SUBJECTS = ("player_id", "player", "session_id")

PlayersHook = Callable[[Session, list[int]], object]
"""Called with the withdrawn players' ids before their data goes (e.g. to mark their participant withdrawn)."""


@dataclass(frozen=True)
class Marked:
    kind: str
    target_id: str
    episodes: int


def players_named(db: Session, subject: str, value: int | str) -> list[int]:
    """The player ids a request names: one id, every player with a name (names are not unique), a session's."""
    if subject == "player_id":
        found = db.scalar(select(Player.id).where(Player.id == int(value)))
        return [] if found is None else [found]
    if subject == "player":
        return list(db.scalars(select(Player.id).where(Player.name == str(value)).order_by(Player.id)))
    if subject == "session_id":
        found = db.scalar(select(PlaySession.player_id).where(PlaySession.id == str(value)))
        return [] if found is None else [found]
    raise ValueError(f"unknown subject {subject!r}; one of {', '.join(SUBJECTS)}")


def sessions_of(db: Session, player_ids: Iterable[int]) -> list[str]:
    ids = list(player_ids)
    return list(db.scalars(select(PlaySession.id).where(PlaySession.player_id.in_(ids)))) if ids else []


def _users_of(db: Session, episodes: set[str]) -> list[Marked]:
    """Every analysis, run and sweep whose recorded ``episode_ids`` hold any of ``episodes``."""
    out: list[Marked] = []
    for kind, model in (("analysis", Analysis), ("run", Run), ("sweep", Sweep)):
        for row_id, params in db.execute(select(model.id, model.params)):
            used = (params or {}).get("episode_ids") or []
            hit = sum(1 for e in used if e in episodes)
            if hit:
                out.append(Marked(kind, row_id, hit))
    return out


def withdraw(
    db: Session, subject: str, player_ids: list[int], actor: str, on_players: PlayersHook | None = None
) -> Withdrawal:
    """Deletes the players' data, marks what used it, and records the withdrawal (without personal data)."""
    if on_players is not None and player_ids:
        on_players(db, player_ids)
    games = list(db.scalars(select(GameRecord.id).where(GameRecord.player_id.in_(player_ids)))) if player_ids else []
    episodes: set[str] = set()
    if games:
        for g, i in db.execute(
            select(EpisodeRecord.game_id, EpisodeRecord.index).where(EpisodeRecord.game_id.in_(games))
        ):
            episodes.add(episode_id(g, i))
    sessions = sessions_of(db, player_ids)
    marked = _users_of(db, episodes) if episodes else []
    redacted = 0
    for start in range(0, len(games), 200):
        chunk = games[start : start + 200]
        targets = or_(
            AuditEntry.target.in_([f"game:{g}" for g in chunk]),
            *(AuditEntry.target.like(f"episode:{g}:%") for g in chunk),
        )
        redacted += rows_changed(
            db, update(AuditEntry).where(targets).values(target="withdrawn", before=None, after={"redacted": True})
        )
        db.execute(delete(Label).where(Label.game_id.in_(chunk)))
        db.execute(delete(EpisodeRecord).where(EpisodeRecord.game_id.in_(chunk)))
        db.execute(delete(GameRecord).where(GameRecord.id.in_(chunk)))
    if sessions:
        db.execute(delete(PlaySession).where(PlaySession.id.in_(sessions)))
    renamed = 0
    if player_ids:
        renamed = rows_changed(
            db,
            update(Player).where(Player.id.in_(player_ids), Player.name != WITHDRAWN_NAME).values(name=WITHDRAWN_NAME),
        )
    report: dict[str, Any] = {
        "players": len(player_ids),
        "players_renamed": renamed,
        "sessions": len(sessions),
        "games": len(games),
        "episodes": len(episodes),
        "audit_entries_redacted": redacted,
        "analyses_marked": sum(m.kind == "analysis" for m in marked),
        "runs_marked": sum(m.kind == "run" for m in marked),
        "sweeps_marked": sum(m.kind == "sweep" for m in marked),
    }
    row = Withdrawal(id=new_id(), actor=actor, subject=subject, report=report)
    db.add(row)
    db.flush()
    for m in marked:
        db.add(WithdrawnMark(withdrawal_id=row.id, kind=m.kind, target_id=m.target_id, episodes=m.episodes))
    audit(db, actor, "withdrawal", f"withdrawal:{row.id}", None, {"subject": subject, **report})
    db.flush()
    return row


def marks_of(db: Session, kind: str, target_ids: Iterable[str]) -> dict[str, dict[str, Any]]:
    """Target id -> its mark (``withdrawals``: id, when, episodes each; ``episodes``: their sum), if marked."""
    ids = list(target_ids)
    out: dict[str, dict[str, Any]] = {}
    if not ids:
        return out
    rows = db.execute(
        select(WithdrawnMark.target_id, WithdrawnMark.episodes, Withdrawal.id, Withdrawal.at)
        .join(Withdrawal, Withdrawal.id == WithdrawnMark.withdrawal_id)
        .where(WithdrawnMark.kind == kind, WithdrawnMark.target_id.in_(ids))
        .order_by(Withdrawal.at, Withdrawal.id)
    )
    for target, n, wid, at in rows:
        mark = out.setdefault(target, {"built_on_withdrawn_data": True, "episodes": 0, "withdrawals": []})
        mark["episodes"] += n
        mark["withdrawals"].append(
            {"id": wid, "at": (at if at.tzinfo else at.replace(tzinfo=UTC)).isoformat(), "episodes": n}
        )
    return out


def marks_made(db: Session, withdrawal_id: str) -> list[tuple[str, str, int]]:
    """(kind, target id, episodes) of every mark one withdrawal made."""
    rows = db.execute(
        select(WithdrawnMark.kind, WithdrawnMark.target_id, WithdrawnMark.episodes)
        .where(WithdrawnMark.withdrawal_id == withdrawal_id)
        .order_by(WithdrawnMark.id)
    )
    return [(k, t, n) for k, t, n in rows]


def scrub(engine: Engine) -> None:
    """After the commit: SQLite (``secure_delete`` on, see :mod:`storage.db`) copies the WAL into the file and
    truncates it, so no deleted page lingers in the log; PostgreSQL keeps dead rows until VACUUM."""
    if engine.dialect.name == "sqlite":
        with engine.connect() as conn:
            conn.exec_driver_sql("PRAGMA wal_checkpoint(TRUNCATE)")


def list_withdrawals(db: Session, limit: int = 50, offset: int = 0) -> tuple[int, list[Withdrawal]]:
    rows = db.scalars(select(Withdrawal).order_by(Withdrawal.at.desc(), Withdrawal.id).limit(limit).offset(offset))
    return int(db.scalar(select(func.count(Withdrawal.id))) or 0), list(rows)
