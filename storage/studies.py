"""Data functions for studies, their consent versions and their participants (docs/studies.md).

Every number that decides a participant's fate (successes, play time, idle stretches) is counted here from what
the server stored: the participant's games and episodes (by their one player row), never from the page. Like the
other data functions, these take a session and never commit.
"""

from __future__ import annotations

import hashlib
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime, timedelta
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from demoshape.storage.jobs import new_id
from demoshape.storage.models import (
    EpisodeRecord,
    GameRecord,
    Participant,
    ParticipantStatus,
    Player,
    PlaySession,
    Study,
    StudyConsent,
    utcnow,
)

FINAL_STATUSES = (ParticipantStatus.COMPLETED, ParticipantStatus.SCREENED_OUT, ParticipantStatus.WITHDRAWN)
"""A participant in one of these is done: no more play, no more rule checks."""
FREED = (ParticipantStatus.SCREENED_OUT, ParticipantStatus.WITHDRAWN)
"""Participants that no longer take a place under the study's cap."""
HASH_CHARS = 12


def panel_hash(panel_id: str) -> str:
    """How dashboards show a panel id by default: a short SHA-256 prefix (stable, not reversible in practice)."""
    return hashlib.sha256(panel_id.encode()).hexdigest()[:HASH_CHARS]


def aware(value: datetime) -> datetime:
    """SQLite hands back naive date-times for timezone-aware columns: they are UTC."""
    return value if value.tzinfo is not None else value.replace(tzinfo=UTC)


# --- studies and consent ----------------------------------------------------------------------------------------


def create_study(db: Session, *, consent_text: str, **columns: Any) -> Study:
    """A study (``columns``: the :class:`Study` columns) and version 1 of its consent text."""
    study = Study(id=new_id(), **columns)
    db.add(study)
    db.flush()
    db.add(StudyConsent(study_id=study.id, version=1, text=consent_text))
    db.flush()
    return study


def study_by_slug(db: Session, slug: str, *, lock: bool = False) -> Study | None:
    """``lock``: hold the study's row until the transaction ends (PostgreSQL), so that two joins count the cap
    one after the other; SQLite serialises writers anyway."""
    if len(slug) > 64:
        return None
    stmt = select(Study).where(Study.slug == slug)
    if lock:
        stmt = stmt.with_for_update()
    return db.scalar(stmt)


def list_studies(db: Session) -> list[Study]:
    return list(db.scalars(select(Study).order_by(Study.created_at, Study.id)))


def consent_versions(db: Session, study: Study) -> list[StudyConsent]:
    return list(
        db.scalars(select(StudyConsent).where(StudyConsent.study_id == study.id).order_by(StudyConsent.version))
    )


def current_consent(db: Session, study: Study) -> StudyConsent:
    row = db.scalar(
        select(StudyConsent).where(StudyConsent.study_id == study.id).order_by(StudyConsent.version.desc()).limit(1)
    )
    assert row is not None, "a study is created with its first consent version"
    return row


def add_consent(db: Session, study: Study, text: str) -> StudyConsent:
    """A new version (the old ones stay as they were: participants point at the version they accepted)."""
    row = StudyConsent(study_id=study.id, version=current_consent(db, study).version + 1, text=text)
    db.add(row)
    study.updated_at = utcnow()
    db.flush()
    return row


def status_counts(db: Session, study_ids: Sequence[str]) -> dict[str, dict[str, int]]:
    """Study id -> status -> participants (every status present, zeros included)."""
    out = {sid: {s.value: 0 for s in ParticipantStatus} for sid in study_ids}
    rows = db.execute(
        select(Participant.study_id, Participant.status, func.count())
        .where(Participant.study_id.in_(list(study_ids)))
        .group_by(Participant.study_id, Participant.status)
    )
    for sid, status, n in rows:
        out[sid][status] = int(n)
    return out


def admitted(db: Session, study: Study) -> int:
    """Participants taking a place under the cap."""
    return int(
        db.scalar(select(func.count()).where(Participant.study_id == study.id, Participant.status.not_in(list(FREED))))
        or 0
    )


# --- participants -----------------------------------------------------------------------------------------------


def participant_by_panel(db: Session, study: Study, panel_id: str) -> Participant | None:
    return db.scalar(select(Participant).where(Participant.study_id == study.id, Participant.panel_id == panel_id))


def participant_by_token_hash(db: Session, study: Study, token_hash: str) -> Participant | None:
    return db.scalar(select(Participant).where(Participant.study_id == study.id, Participant.token_hash == token_hash))


def create_participant(
    db: Session,
    *,
    study: Study,
    panel_id: str,
    panel_study_id: str | None,
    panel_session_id: str | None,
    token_hash: str,
    consent_version: int,
) -> Participant:
    """A participant and the one player row that stands for them in every game (named by the panel id)."""
    player = Player(name=panel_id)
    db.add(player)
    db.flush()
    row = Participant(
        id=new_id(),
        study_id=study.id,
        player_id=player.id,
        panel_id=panel_id,
        panel_study_id=panel_study_id,
        panel_session_id=panel_session_id,
        token_hash=token_hash,
        status=ParticipantStatus.CONSENTED,
        consent_version=consent_version,
        consented_at=utcnow(),
        idle_strikes=0,
    )
    db.add(row)
    db.flush()
    return row


def create_play_session(
    db: Session, participant: Participant, *, session_id: str, token_hash: str, client_address: str | None
) -> PlaySession:
    """A new play session of the participant's player (every visit gets its own; all count towards the rule)."""
    assert participant.player_id is not None, "a withdrawn participant plays no more"
    row = PlaySession(
        id=session_id,
        player_id=participant.player_id,
        token_hash=token_hash,
        source="human",
        client_address=client_address,
    )
    db.add(row)
    db.flush()
    return row


@dataclass
class Progress:
    """What the server stored of one participant: the numbers the completion rule is checked against."""

    games: int = 0
    episodes: int = 0
    successes: int = 0
    play_seconds: float = 0.0
    last_activity: datetime | None = None
    outcomes: list[bool] = field(default_factory=list)
    """Success of each stored episode, oldest first (the learning curve)."""


def progress_of(db: Session, players: Sequence[int]) -> dict[int, Progress]:
    """Player id -> :class:`Progress`, from the stored games and episodes (two queries for any number)."""
    out: dict[int, Progress] = defaultdict(Progress)
    ids = list(players)
    if not ids:
        return {}
    for pid, n_ticks, physics, started, ended in db.execute(
        select(
            GameRecord.player_id, GameRecord.n_ticks, GameRecord.physics, GameRecord.started_at, GameRecord.ended_at
        ).where(GameRecord.player_id.in_(ids))
    ):
        p = out[pid]
        p.games += 1
        p.play_seconds += n_ticks / float(physics.get("tick_rate") or 30.0)
        for at in (started, ended):
            if at is not None and (p.last_activity is None or aware(at) > p.last_activity):
                p.last_activity = aware(at)
    for pid, success, created in db.execute(
        select(GameRecord.player_id, EpisodeRecord.success, EpisodeRecord.created_at)
        .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
        .where(GameRecord.player_id.in_(ids))
        .order_by(EpisodeRecord.created_at, EpisodeRecord.id)
    ):
        p = out[pid]
        p.episodes += 1
        p.successes += bool(success)
        p.outcomes.append(bool(success))
        if p.last_activity is None or aware(created) > p.last_activity:
            p.last_activity = aware(created)
    return {pid: out[pid] for pid in ids}


def progress(db: Session, participant: Participant) -> Progress:
    if participant.player_id is None:
        return Progress()
    return progress_of(db, [participant.player_id])[participant.player_id]


def rule_met(study: Study, p: Progress) -> bool:
    parts = []
    if study.min_successes is not None:
        parts.append(p.successes >= study.min_successes)
    if study.min_play_seconds is not None:
        parts.append(p.play_seconds >= study.min_play_seconds)
    if not parts:
        return False
    return all(parts) if study.rule_combine == "all" else any(parts)


def refresh(study: Study, participant: Participant, p: Progress, now: datetime | None = None) -> None:
    """Applies the study's rules to a participant as of ``now``: ``consented`` -> ``playing`` once a game is
    stored; one idle strike per stretch of ``idle_seconds`` without play; screened out after
    ``max_idle_strikes`` strikes, or ``max_minutes`` after consent, unless the completion rule is already met."""
    if participant.status in FINAL_STATUSES:
        return
    now = now or utcnow()
    if participant.status == ParticipantStatus.CONSENTED and p.games > 0:
        participant.status = ParticipantStatus.PLAYING
    met = rule_met(study, p)
    consented = aware(participant.consented_at)
    last = max(consented, p.last_activity) if p.last_activity is not None else consented
    counted = participant.idle_counted_for
    if now - last > timedelta(seconds=study.idle_seconds) and (counted is None or aware(counted) != last):
        participant.idle_strikes += 1
        participant.idle_counted_for = last
    if met:
        return
    if study.max_idle_strikes is not None and participant.idle_strikes >= study.max_idle_strikes:
        screen_out(participant, "inactive", now)
    elif study.max_minutes is not None and now - consented > timedelta(minutes=study.max_minutes):
        screen_out(participant, "time_limit", now)


def screen_out(participant: Participant, reason: str, now: datetime | None = None) -> None:
    participant.status = ParticipantStatus.SCREENED_OUT
    participant.screened_out_at = now or utcnow()
    participant.screen_out_reason = reason


def complete(study: Study, participant: Participant, p: Progress, now: datetime | None = None) -> bool:
    """Marks the participant completed if the rule holds on the stored count; whether they are completed."""
    if participant.status == ParticipantStatus.COMPLETED:
        return True
    if participant.status in FINAL_STATUSES or not rule_met(study, p):
        return False
    participant.status = ParticipantStatus.COMPLETED
    participant.completed_at = now or utcnow()
    return True


def participants_of(db: Session, study: Study) -> list[Participant]:
    return list(
        db.scalars(
            select(Participant)
            .where(Participant.study_id == study.id)
            .order_by(Participant.consented_at, Participant.id)
        )
    )


def mark_withdrawn(db: Session, player_ids: Sequence[int]) -> int:
    """For a withdrawal (issue 12's curation): the participants standing for these players become ``withdrawn``
    (their rows stay for the study's accounting; call before the players' data is deleted). How many changed."""
    ids = list(player_ids)
    if not ids:
        return 0
    rows = list(db.scalars(select(Participant).where(Participant.player_id.in_(ids))))
    for p in rows:
        p.status = ParticipantStatus.WITHDRAWN
    db.flush()
    return len(rows)
