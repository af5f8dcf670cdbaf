"""Withdrawal of a person's data, and the recompute of what was built on withdrawn (or since excluded) data.

``POST /api/withdrawals`` names exactly one of a player id, a player name (every player of that name) or a
session id; it ends their live games unstored, deletes their games, episodes, labels and sessions, renames their
player row ``withdrawn``, redacts audit entries about their games, and marks every analysis, run and sweep that
used their episodes (kept, never changed: ``docs/curation.md``). A second request finds nothing left (zeros).
``POST /api/analyses/{id}/recompute`` (and runs, sweeps) queues a new one over the same episodes minus those
no longer stored or now excluded. Researchers only.
"""

from __future__ import annotations

import asyncio
import contextlib
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy.orm import Session

from demoshape import protocol
from demoshape.core.configs import StudyConfig, plan
from demoshape.server.api.access import ActorDep
from demoshape.server.api.deps import DbDep, HubDep, Researcher, get_or_404
from demoshape.server.api.job_documents import iso, job_document
from demoshape.server.api.job_schemas import JobOut
from demoshape.server.api.types import MAX_INT, NO_NUL, Id
from demoshape.server.errors import ApiError, responses
from demoshape.server.jobs import work
from demoshape.storage import data, jobs, labels, studies, sweeps, withdrawal
from demoshape.storage.models import Analysis, JobKind, Run, Sweep, Withdrawal

router = APIRouter(tags=["curation"], dependencies=[Researcher])

UNREACHABLE = [
    "files researchers downloaded from the export routes or the dashboards (demonstrations.jsonl, .npz, CSV)",
    "output folders of the demoshape command (reproduce / analyze / sweep --out) and database backups",
    "PostgreSQL: dead row versions until VACUUM runs, and WAL archives",
]
"""What a withdrawal cannot reach: the server itself writes no export files (only its database and token)."""


class ByPlayerId(BaseModel):
    model_config = ConfigDict(extra="forbid")
    player_id: int = Field(ge=1, le=MAX_INT)


class ByPlayerName(BaseModel):
    model_config = ConfigDict(extra="forbid")
    player: str = Field(min_length=1, max_length=64, pattern=NO_NUL, description="every player of this name")


class BySession(BaseModel):
    model_config = ConfigDict(extra="forbid")
    session_id: str = Field(min_length=1, max_length=64, pattern=NO_NUL)


WithdrawalIn = ByPlayerId | ByPlayerName | BySession
"""Exactly one of a player id, a player name or a session id."""


class MarkedOut(BaseModel):
    kind: Literal["analysis", "run", "sweep"]
    id: str
    episodes: int = Field(description="how many of its episodes this withdrawal deleted")


class WithdrawalOut(BaseModel):
    id: str
    at: str | None
    actor: str
    subject: Literal["player_id", "player", "session_id"]
    report: dict[str, int] = Field(description="players, sessions, games, episodes deleted; analyses... marked")
    nothing_left: bool = Field(description="true when nothing was found to delete (e.g. a repeated request)")
    marked: list[MarkedOut]
    unreachable: list[str] = Field(description="where copies may remain that the server cannot reach")


class WithdrawalList(BaseModel):
    total: int
    items: list[WithdrawalOut]


def _doc(db: Session, row: Withdrawal) -> dict[str, Any]:
    marks = withdrawal.marks_made(db, row.id)
    return {
        "id": row.id,
        "at": iso(row.at),
        "actor": row.actor,
        "subject": row.subject,
        "report": row.report,
        "nothing_left": not (row.report.get("games") or row.report.get("sessions") or row.report.get("episodes")),
        "marked": [{"kind": k, "id": t, "episodes": n} for k, t, n in marks],
        "unreachable": UNREACHABLE,
    }


def _withdraw(request: Request, body: WithdrawalIn, actor: str) -> tuple[dict[str, Any], set[str]]:
    """In a transaction of its own, committed before the sessions are forgotten for good."""
    subject, value = _subject(body)
    with request.app.state.sessions.begin() as db:
        players = withdrawal.players_named(db, subject, value)
        sessions = set(withdrawal.sessions_of(db, players))
        row = withdrawal.withdraw(db, subject, players, actor, on_players=studies.mark_withdrawn)
        doc = _doc(db, row)
    withdrawal.scrub(request.app.state.engine)
    return doc, sessions


def _subject(body: WithdrawalIn) -> tuple[str, int | str]:
    if isinstance(body, ByPlayerId):
        return "player_id", body.player_id
    if isinstance(body, ByPlayerName):
        return "player", body.player
    return "session_id", body.session_id


@router.post(
    "/withdrawals",
    response_model=WithdrawalOut,
    responses=responses(400, 401, 403, 422),
    summary="Delete one person's data everywhere; mark what was built on it (idempotent)",
)
async def create_withdrawal(body: WithdrawalIn, request: Request, hub: HubDep, actor: ActorDep) -> Any:
    # first their live play stops and the writer drains: nothing of theirs is written after the deletion
    found = await run_in_threadpool(_sessions_named, request, body)
    for conn in hub.forget_sessions(found):
        with contextlib.suppress(Exception):
            await conn.ws.close(protocol.CLOSE_UNAUTHORIZED)
    for _ in range(100):
        if hub.writer.pending() == 0:
            break
        await asyncio.sleep(0.05)
    doc, sessions = await run_in_threadpool(_withdraw, request, body, actor)
    hub.forget_sessions(sessions)
    return doc


def _sessions_named(request: Request, body: WithdrawalIn) -> set[str]:
    with request.app.state.sessions.begin() as db:
        subject, value = _subject(body)
        return set(withdrawal.sessions_of(db, withdrawal.players_named(db, subject, value)))


@router.get(
    "/withdrawals", response_model=WithdrawalList, responses=responses(401, 403), summary="Withdrawals, newest first"
)
def list_withdrawals(
    db: DbDep,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0,
) -> Any:
    total, rows = withdrawal.list_withdrawals(db, limit, offset)
    return {"total": total, "items": [_doc(db, r) for r in rows]}


# --- recompute -----------------------------------------------------------------------------------------------


def _remaining(db: Session, ids: list[str]) -> list[str]:
    left = labels.usable_ids(db, ids)
    if not left:
        raise ApiError(422, "no_demonstrations", "none of its demonstrations is still stored and included")
    return left


@router.post(
    "/analyses/{analysis_id}/recompute",
    status_code=202,
    response_model=JobOut,
    responses=responses(401, 403, 404, 422),
    summary="Queue the analysis again without its withdrawn or since excluded demonstrations",
)
def recompute_analysis(analysis_id: Id, db: DbDep) -> Any:
    old = get_or_404(db, Analysis, analysis_id, "analysis")
    ids = _remaining(db, list(old.params.get("episode_ids") or []))
    params = {k: v for k, v in old.params.items() if k not in ("request_hash", "target_id")}
    params |= {"episode_ids": ids, "labels": labels.selection_state(db, ids), "recomputed_from": old.id}
    job_id = jobs.new_id()
    row = jobs.create_analysis(db, name=f"{old.name} (recomputed)"[:128], params=params, job_id=None)
    params["target_id"] = row.id
    job = jobs.create_job(db, kind=JobKind.ANALYSIS, params=params, total=work.analysis_units(params), job_id=job_id)
    row.job_id = job.id
    return JSONResponse(job_document(job), 202)


def _enough(db: Session, config: StudyConfig, ids: list[str]) -> None:
    wins = sum(1 for d in data.demonstrations_by_ids(db, ids) if d.success)
    need = max([d for d, _ in plan(config)[0]], default=0)
    if need > wins:
        raise ApiError(
            422,
            "too_few_demonstrations",
            f"cannot recompute: it needs {need} successful demonstrations and {wins} remain",
        )


@router.post(
    "/runs/{run_id}/recompute",
    status_code=202,
    response_model=JobOut,
    responses=responses(401, 403, 404, 409, 422),
    summary="Queue the run again without its withdrawn or since excluded demonstrations",
)
def recompute_run(run_id: Id, db: DbDep) -> Any:
    old = get_or_404(db, Run, run_id, "run")
    if old.params.get("sweep_id"):
        raise ApiError(
            409, "part_of_a_sweep", f"the run is a cell of sweep {old.params['sweep_id']}: recompute the sweep"
        )
    config = StudyConfig.from_dict(old.params["config"])
    ids = old.params.get("episode_ids")
    if ids is not None:
        ids = _remaining(db, list(ids))
        _enough(db, config, ids)
    params: dict[str, Any] = {
        "config": old.params["config"],
        "analysis_id": old.analysis_id,
        "episode_ids": ids,
        "recomputed_from": old.id,
    }
    if ids is not None:
        params["labels"] = labels.selection_state(db, ids)
    row = jobs.create_run(
        db, name=f"{old.name} (recomputed)"[:128], params=params, analysis_id=old.analysis_id, job_id=None
    )
    params["target_id"] = row.id
    job = jobs.create_job(db, kind=JobKind.RUN, params=params, total=work.run_units(config))
    row.job_id = job.id
    return JSONResponse(job_document(job), 202)


@router.post(
    "/sweeps/{sweep_id}/recompute",
    status_code=202,
    response_model=JobOut,
    responses=responses(401, 403, 404, 422),
    summary="Queue the sweep again (every cell) without its withdrawn or since excluded demonstrations",
)
def recompute_sweep(sweep_id: Id, db: DbDep) -> Any:
    old = get_or_404(db, Sweep, sweep_id, "sweep")
    planned = work.sweep_plan(old.params)
    ids = old.params.get("episode_ids")
    if ids is not None:
        ids = _remaining(db, list(ids))
        for cell in planned.cells:
            _enough(db, cell.config, ids)
    params = {k: v for k, v in old.params.items() if k not in ("request_hash", "target_id")}
    params |= {"episode_ids": ids, "recomputed_from": old.id}
    if ids is not None:
        params["labels"] = labels.selection_state(db, ids)
    cells = [(c.key, {k: list(v) if isinstance(v, tuple) else v for k, v in c.settings.items()}) for c in planned.cells]
    row = sweeps.create_sweep(db, name=f"{old.name} (recomputed)"[:128], params=params, cells=cells)
    params["target_id"] = row.id
    job = jobs.create_job(db, kind=JobKind.SWEEP, params=params, total=planned.units)
    row.job_id = job.id
    return JSONResponse(job_document(job), 202)
