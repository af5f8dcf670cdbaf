"""Studies, for researchers: create, list, read, open/close, new consent versions, the participants table; and the
study link's page ``/study/<slug>`` (docs/studies.md). The participants' own routes are :mod:`.participants`."""

from __future__ import annotations

from datetime import datetime
from importlib import resources
from pathlib import Path as FilePath
from typing import Annotated

from fastapi import APIRouter, Path, Query
from fastapi.responses import FileResponse
from sqlalchemy.exc import IntegrityError

from demoshape.server.api.deps import DbDep, Researcher
from demoshape.server.api.routes.study_models import (
    ConsentIn,
    ConsentOut,
    ConsentVersions,
    OutcomeOut,
    ParticipantRow,
    ParticipantTable,
    RuleOut,
    StudyIn,
    StudyList,
    StudyOut,
    StudyPatch,
)
from demoshape.server.api.types import NO_NUL
from demoshape.server.errors import ApiError, responses
from demoshape.storage import studies
from demoshape.storage.models import Study, StudyConsent, utcnow

router = APIRouter(tags=["studies"])
page_router = APIRouter()
"""``/study/<slug>``: the page, outside ``/api``."""

SlugPath = Annotated[str, Path(pattern=NO_NUL, max_length=200, description="the study's slug")]
WEB_DIR = FilePath(str(resources.files("demoshape.web")))


def iso(value: datetime | None) -> str | None:
    return studies.aware(value).isoformat() if value else None


def rule_out(s: Study) -> RuleOut:
    minutes = None if s.min_play_seconds is None else s.min_play_seconds / 60
    return RuleOut(min_successes=s.min_successes, min_play_minutes=minutes, combine=s.rule_combine)


def consent_out(c: StudyConsent) -> ConsentOut:
    return ConsentOut(version=c.version, text=c.text, created_at=iso(c.created_at))


def study_link(s: Study) -> str:
    p = s.panel_params
    names = [p["participant"], p["study"], p["session"]]
    return f"/study/{s.slug}?" + "&".join(f"{n}={{{{%{n}%}}}}" for n in names)


def study_out(db: DbDep, s: Study, counts: dict[str, int] | None = None) -> StudyOut:
    return StudyOut(
        slug=s.slug,
        name=s.name,
        open=s.is_open,
        link=study_link(s),
        consent=consent_out(studies.current_consent(db, s)),
        rule=rule_out(s),
        completion=OutcomeOut(code=s.completion_code, url=s.completion_url),
        screen_out=OutcomeOut(code=s.screen_out_code, url=s.screen_out_url),
        participant_cap=s.participant_cap,
        panel_required=s.panel_required,
        panel_params=dict(s.panel_params),
        inactivity={
            "idle_seconds": s.idle_seconds,
            "max_idle_strikes": s.max_idle_strikes,
            "max_minutes": s.max_minutes,
        },
        participants=counts if counts is not None else studies.status_counts(db, [s.id])[s.id],
        created_at=iso(s.created_at),
    )


def study_or_404(db: DbDep, slug: str, *, lock: bool = False) -> Study:
    s = studies.study_by_slug(db, slug, lock=lock)
    if s is None:
        raise ApiError(404, "not_found", f"no study {slug[:64]!r}")
    return s


@router.post(
    "/studies",
    status_code=201,
    response_model=StudyOut,
    dependencies=[Researcher],
    responses=responses(400, 401, 403, 409),
)
def create_study(body: StudyIn, db: DbDep) -> StudyOut:
    """A new study with version 1 of its consent text (researcher)."""
    if studies.study_by_slug(db, body.slug) is not None:
        raise ApiError(409, "study_exists", f"a study {body.slug!r} exists already")
    try:
        s = studies.create_study(
            db,
            consent_text=body.consent_text,
            slug=body.slug,
            name=body.name.strip() or body.slug,
            is_open=body.open,
            min_successes=body.rule.min_successes,
            min_play_seconds=None if body.rule.min_play_minutes is None else body.rule.min_play_minutes * 60,
            rule_combine=body.rule.combine,
            completion_code=body.completion.code,
            completion_url=None if body.completion.url is None else str(body.completion.url),
            screen_out_code=body.screen_out.code,
            screen_out_url=None if body.screen_out.url is None else str(body.screen_out.url),
            participant_cap=body.participant_cap,
            panel_required=body.panel_required,
            panel_params=body.panel_params.model_dump(),
            idle_seconds=body.inactivity.idle_seconds,
            max_idle_strikes=body.inactivity.max_idle_strikes,
            max_minutes=body.inactivity.max_minutes,
        )
    except IntegrityError:  # the same slug created at the same moment
        raise ApiError(409, "study_exists", f"a study {body.slug!r} exists already") from None
    return study_out(db, s)


@router.get("/studies", response_model=StudyList, dependencies=[Researcher], responses=responses(401, 403))
def list_studies(db: DbDep) -> StudyList:
    rows = studies.list_studies(db)
    counts = studies.status_counts(db, [s.id for s in rows])
    return StudyList(items=[study_out(db, s, counts[s.id]) for s in rows])


@router.get("/studies/{slug}", response_model=StudyOut, dependencies=[Researcher], responses=responses(401, 403, 404))
def get_study(slug: SlugPath, db: DbDep) -> StudyOut:
    return study_out(db, study_or_404(db, slug))


@router.patch(
    "/studies/{slug}", response_model=StudyOut, dependencies=[Researcher], responses=responses(400, 401, 403, 404)
)
def patch_study(slug: SlugPath, body: StudyPatch, db: DbDep) -> StudyOut:
    """Opens or closes the study, changes or clears its cap (the rule and the codes stay as created)."""
    s = study_or_404(db, slug)
    if body.open is not None:
        s.is_open = body.open
    if body.clear_cap:
        s.participant_cap = None
    elif body.participant_cap is not None:
        s.participant_cap = body.participant_cap
    s.updated_at = utcnow()
    db.flush()
    return study_out(db, s)


@router.post(
    "/studies/{slug}/consent",
    status_code=201,
    response_model=ConsentOut,
    dependencies=[Researcher],
    responses=responses(400, 401, 403, 404),
)
def add_consent(slug: SlugPath, body: ConsentIn, db: DbDep) -> ConsentOut:
    """A new consent version, current from now on; earlier versions stay unchanged (participants keep theirs)."""
    return consent_out(studies.add_consent(db, study_or_404(db, slug, lock=True), body.text))


@router.get(
    "/studies/{slug}/consent",
    response_model=ConsentVersions,
    dependencies=[Researcher],
    responses=responses(401, 403, 404),
)
def consent_versions(slug: SlugPath, db: DbDep) -> ConsentVersions:
    rows = studies.consent_versions(db, study_or_404(db, slug))
    return ConsentVersions(current=rows[-1].version, versions=[consent_out(c) for c in rows])


@router.get(
    "/studies/{slug}/participants",
    response_model=ParticipantTable,
    dependencies=[Researcher],
    responses=responses(401, 403, 404),
)
def participant_table(
    slug: SlugPath,
    db: DbDep,
    reveal: Annotated[bool, Query(description="show the panel ids themselves, not their SHA-256 prefix")] = False,
) -> ParticipantTable:
    """Every participant with the server's count, their episodes' outcomes (the learning curve) and their times;
    the study's rules are applied as of now first (a participant who left stays idle and is screened out)."""
    s = study_or_404(db, slug)
    rows = studies.participants_of(db, s)
    prog = studies.progress_of(db, [p.player_id for p in rows if p.player_id is not None])
    items = []
    for p in rows:
        pr = prog.get(p.player_id) if p.player_id is not None else None
        pr = pr or studies.Progress()
        studies.refresh(s, p, pr)
        done = None
        if p.completed_at is not None:
            done = (studies.aware(p.completed_at) - studies.aware(p.consented_at)).total_seconds()
        items.append(
            ParticipantRow(
                participant_id=p.id,
                panel=p.panel_id if reveal else studies.panel_hash(p.panel_id),
                status=p.status,
                consent_version=p.consent_version,
                consented_at=iso(p.consented_at),
                completed_at=iso(p.completed_at),
                seconds_to_complete=done,
                screen_out_reason=p.screen_out_reason,
                idle_strikes=p.idle_strikes,
                games=pr.games,
                episodes=pr.episodes,
                successes=pr.successes,
                play_seconds=round(pr.play_seconds, 3),
                outcomes=[int(o) for o in pr.outcomes],
            )
        )
    db.flush()
    counts = {st: 0 for st in studies.status_counts(db, [s.id])[s.id]}
    for row in items:
        counts[row.status] += 1
    return ParticipantTable(study=s.slug, counts=counts, hashed=not reveal, items=items)


@page_router.get("/study/{slug}", include_in_schema=False)
def study_page(slug: str, db: DbDep) -> FileResponse:
    """The study link: the game page in study mode (consent, play, completion). An unknown study gets the same
    page with 404, which says so."""
    known = "\x00" not in slug and studies.study_by_slug(db, slug) is not None
    return FileResponse(WEB_DIR / "study.html", status_code=200 if known else 404, media_type="text/html")
