"""A study's participants, for themselves (no researcher token): what the study page may show before consent,
joining (consent -> a participant token and a play session), progress on the server's count, a new play session
on a return visit, and completion. Nothing is stored before the join; the participant token travels as
``Authorization: Bearer <participant token>`` (docs/studies.md has every error code)."""

from __future__ import annotations

import re
import secrets
import uuid
from datetime import timedelta

from fastapi import APIRouter, Request, Response
from sqlalchemy.exc import IntegrityError

from demoshape.server.api.deps import DbDep, HubDep, SettingsDep
from demoshape.server.api.routes.sessions import limit_new_sessions
from demoshape.server.api.routes.studies import SlugPath, consent_out, iso, rule_out, study_or_404
from demoshape.server.api.routes.study_models import (
    PANEL_ID,
    Joined,
    JoinIn,
    OutcomeOut,
    ParticipantOut,
    PlaySessionOut,
    ProgressOut,
    StudyPublic,
)
from demoshape.server.errors import ApiError, responses
from demoshape.server.play import SessionInfo, hash_token
from demoshape.server.settings import Settings
from demoshape.storage import studies
from demoshape.storage.models import Participant, ParticipantStatus, Study, utcnow

router = APIRouter(tags=["participants"])
_PANEL = re.compile(PANEL_ID)
SEEN_EVERY = timedelta(seconds=30)
"""``last_seen_at`` is refreshed at most this often (the page reads its progress every 3 s)."""
_FINISHED = {
    ParticipantStatus.COMPLETED: ("already_completed", "this panel id has already completed the study"),
    ParticipantStatus.SCREENED_OUT: ("screened_out", "this panel id was screened out of the study"),
    ParticipantStatus.WITHDRAWN: ("withdrawn", "this panel id withdrew from the study"),
}


def _fraction(s: Study, p: studies.Progress) -> float:
    parts = []
    if s.min_successes is not None:
        parts.append(min(1.0, p.successes / s.min_successes))
    if s.min_play_seconds is not None:
        parts.append(min(1.0, p.play_seconds / s.min_play_seconds))
    if not parts:
        return 0.0
    return min(parts) if s.rule_combine == "all" else max(parts)


def participant_out(s: Study, p: Participant, pr: studies.Progress) -> ParticipantOut:
    left = None
    if s.max_minutes is not None and p.status not in studies.FINAL_STATUSES:
        end = studies.aware(p.consented_at) + timedelta(minutes=s.max_minutes)
        left = max(0.0, (end - utcnow()).total_seconds())
    done = p.status == ParticipantStatus.COMPLETED
    out = p.status == ParticipantStatus.SCREENED_OUT
    return ParticipantOut(
        participant_id=p.id,
        study=s.slug,
        status=p.status,
        panel_id=p.panel_id,
        consent_version=p.consent_version,
        consented_at=iso(p.consented_at),
        progress=ProgressOut(
            games=pr.games,
            episodes=pr.episodes,
            successes=pr.successes,
            play_seconds=round(pr.play_seconds, 3),
            fraction=_fraction(s, pr),
        ),
        rule=rule_out(s),
        rule_met=studies.rule_met(s, pr),
        idle_strikes=p.idle_strikes,
        seconds_left=left,
        completion=OutcomeOut(code=s.completion_code, url=s.completion_url) if done else None,
        screen_out=OutcomeOut(code=s.screen_out_code, url=s.screen_out_url) if out else None,
        screen_out_reason=p.screen_out_reason,
    )


def _me(request: Request, db: DbDep, s: Study) -> Participant:
    header = request.headers.get("authorization") or ""
    scheme, _, token = header.partition(" ")
    if not header:
        raise ApiError(
            401,
            "missing_token",
            "send Authorization: Bearer <participant token>",
            headers={"WWW-Authenticate": "Bearer"},
        )
    token = token.strip()
    p = None
    if scheme.lower() == "bearer" and token and len(token) <= 200:
        p = studies.participant_by_token_hash(db, s, hash_token(token))
    if p is None:
        raise ApiError(403, "invalid_participant_token", "the token belongs to no participant of this study")
    now = utcnow()
    if p.last_seen_at is None or now - studies.aware(p.last_seen_at) > SEEN_EVERY:  # not a write on every poll
        p.last_seen_at = now
    return p


def _checked(db: DbDep, s: Study, p: Participant) -> studies.Progress:
    pr = studies.progress(db, p)
    studies.refresh(s, p, pr)
    db.flush()
    return pr


def _panel_value(value: str | None, what: str) -> str | None:
    if value is None or value == "":
        return None
    if not _PANEL.fullmatch(value):
        raise ApiError(422, "invalid_panel_id", f"the {what} id is malformed (1 to 64 of A-Z a-z 0-9 _ -)", field=what)
    return value


def _play_session(request: Request, db: DbDep, hub: HubDep, settings: Settings, p: Participant) -> PlaySessionOut:
    address = limit_new_sessions(request, settings)
    token = secrets.token_urlsafe(32)
    session_id = uuid.uuid4().hex
    h = hash_token(token)
    row = studies.create_play_session(db, p, session_id=session_id, token_hash=h, client_address=address)
    # the token is known only to this response, sent after the commit
    hub.remember(SessionInfo(id=session_id, player_id=row.player_id, player=p.panel_id, source="human", token_hash=h))
    return PlaySessionOut(
        session_id=session_id,
        token=token,
        player=p.panel_id,
        source="human",
        play_path=f"/api/play?v=2&session={session_id}&token=<token>",
        tick_rate=settings.tick_rate,
    )


@router.get("/studies/{slug}/public", response_model=StudyPublic, responses=responses(404))
def public_study(slug: SlugPath, db: DbDep) -> StudyPublic:
    """What the study page shows before consent (reading it records nothing)."""
    s = study_or_404(db, slug)
    cap = s.participant_cap
    return StudyPublic(
        slug=s.slug,
        name=s.name,
        open=s.is_open,
        full=cap is not None and studies.admitted(db, s) >= cap,
        consent=consent_out(studies.current_consent(db, s)),
        rule=rule_out(s),
        panel_required=s.panel_required,
        panel_params=dict(s.panel_params),
        idle_seconds=s.idle_seconds,
        max_minutes=s.max_minutes,
    )


@router.post(
    "/studies/{slug}/participants",
    status_code=201,
    response_model=Joined,
    responses={
        200: {"model": Joined, "description": "resumed: the panel id had joined before"},
        **responses(400, 404, 409, 422, 429),
    },
)
def join(
    slug: SlugPath,
    body: JoinIn,
    request: Request,
    response: Response,
    db: DbDep,
    hub: HubDep,
    settings: SettingsDep,
) -> Joined:
    """Consent given: the participant (one player row named by the panel id), their token and a play session.

    A panel id that joined before and is still playing resumes (200, a new token replaces the old one); one that
    completed, was screened out or withdrew gets 409. New participants need an open study with a free place."""
    s = study_or_404(db, slug, lock=True)
    panel_id = _panel_value(body.panel.participant, "participant")
    study_id = _panel_value(body.panel.study, "study")
    session_id = _panel_value(body.panel.session, "session")
    if panel_id is None and s.panel_required:
        name = s.panel_params["participant"]
        raise ApiError(422, "missing_panel_id", f"this study needs your panel id (the link's {name})", field=name)
    current = studies.current_consent(db, s).version
    if body.consent_version != current:
        raise ApiError(
            409,
            "consent_not_current",
            f"consent version {body.consent_version} is not the current one ({current}): read the current text",
            current_version=current,
        )
    existing = None if panel_id is None else studies.participant_by_panel(db, s, panel_id)
    if existing is not None and existing.status in _FINISHED:
        code, message = _FINISHED[ParticipantStatus(existing.status)]
        raise ApiError(409, code, message)
    token = secrets.token_urlsafe(32)
    if existing is not None:
        p, resumed = existing, True
        p.token_hash = hash_token(token)
        p.panel_session_id = session_id or p.panel_session_id
    else:
        if not s.is_open:
            raise ApiError(409, "study_closed", "the study is closed to new participants")
        if s.participant_cap is not None and studies.admitted(db, s) >= s.participant_cap:
            raise ApiError(409, "study_full", "the study has all the participants it needs")
        try:
            with db.begin_nested():
                p = studies.create_participant(
                    db,
                    study=s,
                    panel_id=panel_id or f"anon-{uuid.uuid4().hex[:16]}",
                    panel_study_id=study_id,
                    panel_session_id=session_id,
                    token_hash=hash_token(token),
                    consent_version=current,
                )
        except IntegrityError:  # the same panel id joining twice at the same moment
            raise ApiError(409, "conflict", "this panel id is joining already; reload the page") from None
        resumed = False
    pr = _checked(db, s, p)
    if p.status in _FINISHED:  # the rules screened a returning participant out
        code, message = _FINISHED[ParticipantStatus(p.status)]
        raise ApiError(409, code, message)
    session = _play_session(request, db, hub, settings, p)
    out = participant_out(s, p, pr)
    joined = Joined(**out.model_dump(), token=token, resumed=resumed, session=session)
    if resumed:
        response.status_code = 200
    return joined


@router.get("/studies/{slug}/participants/me", response_model=ParticipantOut, responses=responses(401, 403, 404))
def me(slug: SlugPath, request: Request, db: DbDep) -> ParticipantOut:
    """The participant's status and the server's count (the study's rules applied as of now)."""
    s = study_or_404(db, slug)
    p = _me(request, db, s)
    return participant_out(s, p, _checked(db, s, p))


@router.post(
    "/studies/{slug}/participants/me/session",
    status_code=201,
    response_model=PlaySessionOut,
    responses=responses(401, 403, 404, 409, 429),
)
def new_session(slug: SlugPath, request: Request, db: DbDep, hub: HubDep, settings: SettingsDep) -> PlaySessionOut:
    """A play session for a return visit (a reload, a new tab): the same participant, the same player."""
    s = study_or_404(db, slug)
    p = _me(request, db, s)
    _checked(db, s, p)
    if p.status in _FINISHED:
        code, message = _FINISHED[ParticipantStatus(p.status)]
        raise ApiError(409, code, message)
    return _play_session(request, db, hub, settings, p)


@router.post(
    "/studies/{slug}/participants/me/complete",
    response_model=ParticipantOut,
    responses=responses(401, 403, 404, 409),
)
def complete(slug: SlugPath, request: Request, db: DbDep) -> ParticipantOut:
    """The completion code, only when the server's own count meets the rule (asking again gives it again)."""
    s = study_or_404(db, slug)
    p = _me(request, db, s)
    pr = _checked(db, s, p)
    if p.status in (ParticipantStatus.SCREENED_OUT, ParticipantStatus.WITHDRAWN):
        code, message = _FINISHED[ParticipantStatus(p.status)]
        raise ApiError(409, code, message)
    if not studies.complete(s, p, pr):
        raise ApiError(
            409,
            "rule_not_met",
            "the completion rule is not met on the server's count yet",
            progress=participant_out(s, p, pr).progress.model_dump(),
        )
    db.flush()
    return participant_out(s, p, pr)
