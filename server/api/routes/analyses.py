"""Analyses as jobs: submit (202 + the job), list, fetch. Researchers only.

A submission records exactly what it will use - the matching demonstrations' ids, every setting - in the job's
params, so a result can be traced back and rerun.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query
from fastapi.responses import JSONResponse

from demoshape.core.configs import AgentSettings
from demoshape.core.settings_spec import specs
from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.job_documents import analysis_document, job_document
from demoshape.server.api.job_requests import (
    IdempotencyKey,
    existing,
    request_hash,
    submission_responses,
)
from demoshape.server.api.job_schemas import AnalysisIn, AnalysisList, AnalysisOut, JobOut
from demoshape.server.api.types import MAX_INT, Id
from demoshape.server.errors import ApiError, responses
from demoshape.server.jobs import work
from demoshape.storage import data, jobs, labels, withdrawal
from demoshape.storage.models import Analysis

router = APIRouter(tags=["jobs"], dependencies=[Researcher])


@router.post(
    "/analyses",
    status_code=202,
    response_model=JobOut,
    responses=submission_responses(400, 401, 403, 409, 422),
    summary="Count visits and fit L for some demonstrations, as a job",
)
def submit_analysis(body: AnalysisIn, db: DbDep, idempotency_key: IdempotencyKey = None) -> Any:
    digest = request_hash("analysis", body)
    again = existing(db, idempotency_key, digest)
    if again is not None:
        return again
    f = body.filter
    ids = data.episode_ids_matching(
        db,
        data.DemoFilter(
            player=f.player, success=f.success, source=f.source, since=f.since, until=f.until, min_length=f.min_length
        ),
    )
    if not ids:
        raise ApiError(422, "no_demonstrations", "the filter selects no demonstrations")
    try:
        agent = AgentSettings.from_dict({name: getattr(body, name) for name in specs(AgentSettings)})
    except ValueError as exc:
        raise ApiError(422, "invalid_analysis", str(exc)) from None
    params = {
        "filter": f.model_dump(mode="json"),
        "radii": body.radii,
        "beacon_seed": body.beacon_seed,
        "agent": agent.to_dict(),
        "episode_ids": ids,
        "labels": labels.selection_state(db, ids),  # excluded episodes were left out: the state it used
        "request_hash": digest,
    }
    job_id = jobs.new_id()
    analysis = jobs.create_analysis(db, name=body.name or f"{len(ids)} demonstrations", params=params, job_id=None)
    params["target_id"] = analysis.id
    job = jobs.create_job(
        db,
        kind="analysis",
        params=params,
        total=work.analysis_units(params),
        idempotency_key=idempotency_key,
        job_id=job_id,
    )
    analysis.job_id = job.id
    return JSONResponse(job_document(job), 202)


@router.get(
    "/analyses",
    response_model=AnalysisList,
    response_model_exclude_unset=True,
    responses=responses(401, 403),
    summary="Analyses, newest first",
)
def list_analyses(
    db: DbDep, limit: Annotated[int, Query(ge=1, le=500)] = 50, offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0
) -> Any:
    total, rows = jobs.list_analyses(db, limit, offset)
    marks = withdrawal.marks_of(db, "analysis", [r.id for r in rows])
    return {
        "total": total,
        "items": [
            analysis_document(r, jobs.get_job(db, r.job_id) if r.job_id else None, False)
            | {"withdrawn": marks.get(r.id)}
            for r in rows
        ],
    }


@router.get(
    "/analyses/{analysis_id}",
    response_model=AnalysisOut,
    response_model_exclude_unset=True,
    responses=responses(401, 403, 404),
    summary="An analysis: its demonstrations, counts, beacons, L and R^2",
)
def get_analysis(analysis_id: Id, db: DbDep) -> Any:
    row = get_or_404(db, Analysis, analysis_id, "analysis")
    doc = analysis_document(row, jobs.get_job(db, row.job_id) if row.job_id else None, True)
    return doc | {"withdrawn": withdrawal.marks_of(db, "analysis", [row.id]).get(row.id)}
