"""The tables, as SQLAlchemy 2.0 typed models.

A game stores what is needed to replay it: its seed, its physics parameters and its input log (the ticks
on which a flap was applied). Episodes store the derived per-tick arrays as little-endian float64/int64
bytes, so that the stored trajectory is bit-for-bit what the physics produced and can be checked against a
replay.

Every table is here (over ~350 lines for that reason): one ``Base.metadata`` that the migrations are checked against.
"""

from __future__ import annotations

from datetime import UTC, datetime
from enum import StrEnum
from typing import Any

from sqlalchemy import (
    JSON,
    BigInteger,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    LargeBinary,
    MetaData,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship

NAMING_CONVENTION = {
    "ix": "ix_%(column_0_label)s",
    "uq": "uq_%(table_name)s_%(column_0_name)s",
    "ck": "ck_%(table_name)s_%(constraint_name)s",
    "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
    "pk": "pk_%(table_name)s",
}


class GameStatus(StrEnum):
    """``games.status``."""

    PLAYING = "playing"
    OVER = "over"
    """The bird hit something."""
    ENDED = "ended"
    """Stopped from outside: the player, a closed socket, a server shutting down."""
    INTERRUPTED = "interrupted"
    """The server died, or the database lost the game's writes."""
    IMPORTED = "imported"


class EndReason(StrEnum):
    """``games.end_reason``: the ``reason`` of the protocol's ``over`` frame (``demoshape.protocol.OverReason``,
    which storage does not import; a test keeps the two equal), or ``imported``."""

    CRASHED = "crashed"
    ENDED = "ended"
    TICK_LIMIT = "tick_limit"
    PAUSE_TIMEOUT = "pause_timeout"
    DISCONNECTED = "disconnected"
    SERVER_STOPPED = "server_stopped"
    STORAGE_ERROR = "storage_error"
    IMPORTED = "imported"


class JobStatus(StrEnum):
    """``jobs.status``."""

    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"


class JobKind(StrEnum):
    """``jobs.kind``."""

    ANALYSIS = "analysis"
    RUN = "run"
    SWEEP = "sweep"


JOB_STATUSES = tuple(JobStatus)
FINISHED_STATUSES = (JobStatus.SUCCEEDED, JobStatus.FAILED, JobStatus.CANCELLED)


def utcnow() -> datetime:
    return datetime.now(UTC)


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING_CONVENTION)


class Player(Base):
    """Someone (or the bot) who played; anonymous, known by the name they typed."""

    __tablename__ = "players"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    name: Mapped[str] = mapped_column(String(64), index=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class PlaySession(Base):
    """One player's visit; its token (kept only as a SHA-256 hash) opens play sockets for it."""

    __tablename__ = "sessions"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    player_id: Mapped[int] = mapped_column(ForeignKey("players.id", ondelete="CASCADE"), index=True)
    token_hash: Mapped[str] = mapped_column(String(64), unique=True)
    source: Mapped[str] = mapped_column(String(8))
    client_address: Mapped[str | None] = mapped_column(String(64))
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)

    player: Mapped[Player] = relationship()


class GameRecord(Base):
    """One game: everything needed to replay it, and how it ended."""

    __tablename__ = "games"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    session_id: Mapped[str | None] = mapped_column(ForeignKey("sessions.id", ondelete="SET NULL"), index=True)
    player_id: Mapped[int] = mapped_column(ForeignKey("players.id", ondelete="CASCADE"), index=True)
    source: Mapped[str] = mapped_column(String(8), index=True)
    seed: Mapped[int] = mapped_column(BigInteger)
    physics: Mapped[dict[str, Any]] = mapped_column(JSON)
    flap_ticks: Mapped[list[int]] = mapped_column(JSON)
    """The input log up to ``n_ticks``: every tick on which a flap was applied."""
    n_ticks: Mapped[int] = mapped_column(Integer, default=0)
    """Ticks covered by the stored episodes (and by ``flap_ticks``)."""
    status: Mapped[str] = mapped_column(String(16))
    """One of :class:`GameStatus`."""
    end_reason: Mapped[str | None] = mapped_column(String(32))
    """One of :class:`EndReason` once the game ended."""
    started_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    ended_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    meta: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    """How the game was played: the protocol, its window, late flaps and rewinds, the client's prediction
    counts (``docs/protocol.md``); null for games before protocol v2."""
    server_instance: Mapped[str | None] = mapped_column(String(64), nullable=True)
    """The ``serve`` process (its instance name) that plays the game live; null for imported games and games
    stored before migration 0007. Lets a process restarting mark interrupted only the games of dead processes."""

    player: Mapped[Player] = relationship()
    episodes: Mapped[list[EpisodeRecord]] = relationship(
        back_populates="game",
        cascade="all, delete-orphan",
        passive_deletes=True,
        order_by="EpisodeRecord.index",
    )


class EpisodeRecord(Base):
    """One tube-to-tube stretch of a game, with its per-tick arrays (``TRAJECTORY_FIELDS``)."""

    __tablename__ = "episodes"
    __table_args__ = (
        UniqueConstraint("game_id", "index", name="uq_episodes_game_id_index"),
        Index("ix_episodes_success_length", "success", "length"),
    )

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    game_id: Mapped[str] = mapped_column(ForeignKey("games.id", ondelete="CASCADE"))
    index: Mapped[int] = mapped_column(Integer)
    success: Mapped[bool]
    complete: Mapped[bool]
    length: Mapped[int] = mapped_column(Integer)
    start_tick: Mapped[int] = mapped_column(Integer)
    window_middle: Mapped[float] = mapped_column(Float)
    t: Mapped[bytes] = mapped_column(LargeBinary)
    x: Mapped[bytes] = mapped_column(LargeBinary)
    y: Mapped[bytes] = mapped_column(LargeBinary)
    v: Mapped[bytes] = mapped_column(LargeBinary)
    flap: Mapped[bytes] = mapped_column(LargeBinary)
    dx: Mapped[bytes] = mapped_column(LargeBinary)
    dy: Mapped[bytes] = mapped_column(LargeBinary)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow, index=True)

    game: Mapped[GameRecord] = relationship(back_populates="episodes")


class Job(Base):
    """Work run in the background (an analysis or a learning run), persistent so that it survives restarts.

    ``done`` counts units of work (run-episodes for a run, radii for an analysis) out of ``total``; it never
    goes down and equals ``total`` exactly when the job has succeeded. ``params`` holds everything the job
    uses, down to the demonstration ids, so any result can be traced back and rerun.
    """

    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    kind: Mapped[str] = mapped_column(String(32), index=True)
    """One of :class:`JobKind`."""
    status: Mapped[str] = mapped_column(String(16), index=True)
    """One of :class:`JobStatus`."""
    params: Mapped[dict[str, Any]] = mapped_column(JSON)
    idempotency_key: Mapped[str | None] = mapped_column(String(128), unique=True)
    done: Mapped[int] = mapped_column(BigInteger, default=0)
    total: Mapped[int] = mapped_column(BigInteger, default=0)
    stage: Mapped[str | None] = mapped_column(String(128))
    """What is being computed now (a condition's name)."""
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    cancel_requested: Mapped[bool] = mapped_column(default=False)
    worker: Mapped[str | None] = mapped_column(String(64))
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    """Small summary and links; the documents themselves live in ``analyses`` and ``runs``."""
    error: Mapped[str | None] = mapped_column(Text)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    started_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    """When the current attempt began."""
    heartbeat_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    finished_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))


class Analysis(Base):
    """Visit counts and L of a set of demonstrations, for one or more radii (``result``: per radius)."""

    __tablename__ = "analyses"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    name: Mapped[str] = mapped_column(String(128))
    params: Mapped[dict[str, Any]] = mapped_column(JSON)
    """``filter``, ``radii``, ``beacon_seed`` and the exact ``episode_ids`` used."""
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    job_id: Mapped[str | None] = mapped_column(ForeignKey("jobs.id", ondelete="SET NULL"), index=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class Run(Base):
    """A learning study in the maze: ``result`` is the ``results.json`` document, partial while it runs."""

    __tablename__ = "runs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    name: Mapped[str] = mapped_column(String(128))
    analysis_id: Mapped[str | None] = mapped_column(ForeignKey("analyses.id", ondelete="SET NULL"), index=True)
    params: Mapped[dict[str, Any]] = mapped_column(JSON)
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    job_id: Mapped[str | None] = mapped_column(ForeignKey("jobs.id", ondelete="SET NULL"), index=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class Sweep(Base):
    """A base study and the settings it varies (``params``: ``base`` config, ``grid`` or ``cells``), run as one job.

    Its cells are planned at submission (:class:`SweepCell`); each finished cell is a :class:`Run` of its own.
    """

    __tablename__ = "sweeps"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    name: Mapped[str] = mapped_column(String(128))
    params: Mapped[dict[str, Any]] = mapped_column(JSON)
    job_id: Mapped[str | None] = mapped_column(ForeignKey("jobs.id", ondelete="SET NULL"), index=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class SweepCell(Base):
    """One cell of a sweep: its settings, and once finished its scorecard summary and the run holding its results.

    A restarted sweep job skips the cells that have a run (their key is the hash of the cell's config).
    """

    __tablename__ = "sweep_cells"
    __table_args__ = (UniqueConstraint("sweep_id", "key", name="uq_sweep_cells_sweep_id_key"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    sweep_id: Mapped[str] = mapped_column(ForeignKey("sweeps.id", ondelete="CASCADE"), index=True)
    key: Mapped[str] = mapped_column(String(32))
    position: Mapped[int] = mapped_column(Integer)
    """The cell's place in the sweep's order."""
    settings: Mapped[dict[str, Any]] = mapped_column(JSON)
    summary: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    run_id: Mapped[str | None] = mapped_column(ForeignKey("runs.id", ondelete="SET NULL"))
    finished_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))


# --- studies (issue 12): recruited participants, versioned consent, completion ------------------------------


class ParticipantStatus(StrEnum):
    """``participants.status``: where a participant is on the study's journey (docs/studies.md)."""

    CONSENTED = "consented"
    """Accepted the consent text; no game stored yet."""
    PLAYING = "playing"
    """At least one game stored, the completion rule not yet met (or not yet claimed)."""
    COMPLETED = "completed"
    """Met the completion rule on the server's count and was given the completion code."""
    SCREENED_OUT = "screened_out"
    """Stopped by an inactivity or time rule; given the screen-out code."""
    WITHDRAWN = "withdrawn"
    """Asked for their data to be deleted (set by the withdrawal of issue 12's curation slice)."""


PARTICIPANT_STATUSES = tuple(ParticipantStatus)


class Study(Base):
    """A recruited study: who may join (panel ids, cap, open), what completes a participant, what they are told.

    The consent text lives in :class:`StudyConsent`, one row per version, never rewritten. The completion rule
    is counted by the server from the participant's stored games and episodes, never from the page.
    """

    __tablename__ = "studies"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    slug: Mapped[str] = mapped_column(String(64), unique=True)
    """The study link's part: ``/study/<slug>``."""
    name: Mapped[str] = mapped_column(String(128))
    is_open: Mapped[bool] = mapped_column(default=True)
    min_successes: Mapped[int | None] = mapped_column(Integer)
    """Successful episodes (tubes passed) that complete a participant; None: not part of the rule."""
    min_play_seconds: Mapped[float | None] = mapped_column(Float)
    """Seconds of stored play (game ticks / tick rate) that complete a participant; None: not part of it."""
    rule_combine: Mapped[str] = mapped_column(String(8), default="all")
    """``all``: every part of the rule must hold; ``any``: one is enough."""
    completion_code: Mapped[str | None] = mapped_column(String(128))
    completion_url: Mapped[str | None] = mapped_column(String(2048))
    screen_out_code: Mapped[str | None] = mapped_column(String(128))
    screen_out_url: Mapped[str | None] = mapped_column(String(2048))
    participant_cap: Mapped[int | None] = mapped_column(Integer)
    """Most participants admitted (completed and in progress; screened-out and withdrawn ones free a place)."""
    panel_required: Mapped[bool] = mapped_column(default=True)
    panel_params: Mapped[dict[str, Any]] = mapped_column(JSON)
    """URL parameter names: ``participant``, ``study``, ``session`` (Prolific: PROLIFIC_PID, STUDY_ID, SESSION_ID)."""
    idle_seconds: Mapped[int] = mapped_column(Integer, default=60)
    """Seconds without play (no game running, no episode stored) that count as one idle strike."""
    max_idle_strikes: Mapped[int | None] = mapped_column(Integer)
    """Idle strikes that screen a participant out; None: never."""
    max_minutes: Mapped[float | None] = mapped_column(Float)
    """Minutes after consent by which the rule must be met, else screened out; None: no limit."""
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class StudyConsent(Base):
    """One version of a study's consent text. Versions are only ever added; the newest is the current one."""

    __tablename__ = "study_consents"
    __table_args__ = (UniqueConstraint("study_id", "version", name="uq_study_consents_study_id_version"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    study_id: Mapped[str] = mapped_column(ForeignKey("studies.id", ondelete="CASCADE"), index=True)
    version: Mapped[int] = mapped_column(Integer)
    text: Mapped[str] = mapped_column(Text)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class Participant(Base):
    """Someone who consented to a study: exactly one :class:`Player` (named by the panel id), any number of
    play sessions of that player, and the consent version they accepted and when.

    ``player_id`` is set to NULL when the player's data is deleted (withdrawal), so the participant's row, and
    its ``withdrawn`` status, stays for the study's accounting.
    """

    __tablename__ = "participants"
    __table_args__ = (UniqueConstraint("study_id", "panel_id", name="uq_participants_study_id_panel_id"),)

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    study_id: Mapped[str] = mapped_column(ForeignKey("studies.id", ondelete="CASCADE"), index=True)
    player_id: Mapped[int | None] = mapped_column(ForeignKey("players.id", ondelete="SET NULL"), unique=True)
    panel_id: Mapped[str] = mapped_column(String(64))
    """The panel's participant id (e.g. PROLIFIC_PID), or a generated ``anon-...`` id when none is required."""
    panel_study_id: Mapped[str | None] = mapped_column(String(64))
    panel_session_id: Mapped[str | None] = mapped_column(String(64))
    token_hash: Mapped[str] = mapped_column(String(64), unique=True)
    """SHA-256 of the participant token (the page keeps the token; a new one replaces it on a resume by panel id)."""
    status: Mapped[str] = mapped_column(String(16), index=True)
    """One of :class:`ParticipantStatus`."""
    consent_version: Mapped[int] = mapped_column(Integer)
    consented_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    completed_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    screened_out_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    screen_out_reason: Mapped[str | None] = mapped_column(String(32))
    idle_strikes: Mapped[int] = mapped_column(Integer, default=0)
    idle_counted_for: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    """The last activity time an idle strike was counted for: one idle stretch is one strike, however often seen."""
    last_seen_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))


# --- curation and withdrawal (issue 12) ------------------------------------------------------------------------

QUALITIES = ("good", "ok", "poor")
"""The quality vocabulary of a label (``docs/curation.md``)."""
GAME_LABEL = -1
"""``labels.episode_index`` of a label on a whole game (it applies to every episode without a label of its own)."""


class Label(Base):
    """A researcher's label on one episode or (``episode_index`` = :data:`GAME_LABEL`) on a whole game.

    ``excluded`` and ``quality`` may be null (not set); an episode's own value wins over its game's, and an
    episode neither sets is included with no quality. Deleting a game deletes its labels.
    """

    __tablename__ = "labels"
    __table_args__ = (UniqueConstraint("game_id", "episode_index", name="uq_labels_game_id_episode_index"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    game_id: Mapped[str] = mapped_column(ForeignKey("games.id", ondelete="CASCADE"))
    episode_index: Mapped[int] = mapped_column(Integer)
    excluded: Mapped[bool | None]
    quality: Mapped[str | None] = mapped_column(String(8))
    """One of :data:`QUALITIES`."""
    reason: Mapped[str] = mapped_column(Text, default="")
    updated_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class AuditEntry(Base):
    """One change a researcher made (a label, a withdrawal): who, when, what, before and after.

    The researcher token has no identity: ``actor`` is ``researcher`` or ``researcher:<X-Demoshape-Actor>``.
    """

    __tablename__ = "audit_log"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow, index=True)
    actor: Mapped[str] = mapped_column(String(80))
    action: Mapped[str] = mapped_column(String(32), index=True)
    """``label`` or ``withdrawal``."""
    target: Mapped[str] = mapped_column(String(160))
    """``episode:<game_id>:<index>``, ``game:<game_id>``, ``withdrawal:<id>`` (or ``withdrawn`` once redacted)."""
    before: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    after: Mapped[dict[str, Any] | None] = mapped_column(JSON)


class Withdrawal(Base):
    """A withdrawal request as carried out: what kind of subject it named and what it deleted and marked.

    It keeps no personal data: neither the name, nor the player or session id it named, only counts.
    """

    __tablename__ = "withdrawals"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    actor: Mapped[str] = mapped_column(String(80))
    subject: Mapped[str] = mapped_column(String(16))
    """``player_id``, ``player`` (a name) or ``session_id``: what the request named."""
    report: Mapped[dict[str, Any]] = mapped_column(JSON)
    """Counts: players, sessions, games, episodes deleted; analyses, runs, sweeps marked."""


class WithdrawnMark(Base):
    """An analysis, run or sweep built (partly) on episodes a withdrawal deleted: kept, and marked so."""

    __tablename__ = "withdrawn_marks"
    __table_args__ = (
        UniqueConstraint("withdrawal_id", "kind", "target_id", name="uq_withdrawn_marks_withdrawal_id_kind_target_id"),
        Index("ix_withdrawn_marks_kind_target_id", "kind", "target_id"),
    )

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    withdrawal_id: Mapped[str] = mapped_column(ForeignKey("withdrawals.id", ondelete="CASCADE"))
    kind: Mapped[str] = mapped_column(String(16))
    """``analysis``, ``run`` or ``sweep``."""
    target_id: Mapped[str] = mapped_column(String(32))
    episodes: Mapped[int] = mapped_column(Integer)
    """How many of its episodes this withdrawal deleted."""


class ServerInstance(Base):
    """A ``serve`` process's liveness record: upserted at its start, ``last_seen`` refreshed every few seconds
    (``storage.instances``). A process whose ``last_seen`` is stale is dead; its ``playing`` games get marked."""

    __tablename__ = "server_instances"

    name: Mapped[str] = mapped_column(String(64), primary_key=True)
    """``serve --instance`` / ``DEMOSHAPE_INSTANCE`` (``games.server_instance``)."""
    host: Mapped[str] = mapped_column(String(255))
    pid: Mapped[int] = mapped_column(Integer)
    started_at: Mapped[datetime] = mapped_column(DateTime(timezone=True))
    last_seen: Mapped[datetime] = mapped_column(DateTime(timezone=True))
