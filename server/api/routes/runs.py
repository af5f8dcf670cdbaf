"""Learning runs as jobs: submit (202 + the job), list, fetch, and their results document. Researchers only.

A submission records exactly what it will use - the demonstration ids, every setting (:mod:`..run_config`) - in
the job's params, so a result can be traced back and rerun.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query
from fastapi.responses import JSONResponse

from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.job_documents import job_document, run_document
from demoshape.server.api.job_requests import (
    IdempotencyKey,
    existing,
    request_hash,
    submission_responses,
)
from demoshape.server.api.job_schemas import JobOut, ResultsDocument, RunIn, RunList, RunOut
from demoshape.server.api.run_config import run_config
from demoshape.server.api.types import MAX_INT, Id
from demoshape.server.errors import ApiError, responses
from demoshape.server.jobs import work
from demoshape.storage import jobs, labels, withdrawal
from demoshape.storage.models import Run

router = APIRouter(tags=["jobs"], dependencies=[Researcher])


@router.post(
    "/runs",
    status_code=202,
    response_model=JobOut,
    responses=submission_responses(400, 401, 403, 404, 409, 422),
    summary="Q-learning in a maze for several conditions, as a job",
)
def submit_run(body: RunIn, db: DbDep, idempotency_key: IdempotencyKey = None) -> Any:
    digest = request_hash("run", body)
    again = existing(db, idempotency_key, digest)
    if again is not None:
        return again
    config, ids = run_config(body, db)
    params: dict[str, Any] = {
        "config": config.to_dict(),
        "analysis_id": body.analysis_id,
        "episode_ids": ids,
        "request_hash": digest,
    }
    if ids is not None:
        params["labels"] = labels.selection_state(db, ids)
    run = jobs.create_run(
        db,
        name=body.name or f"{config.maze}: {', '.join(config.conditions)}",
        params=params,
        analysis_id=body.analysis_id,
        job_id=None,
    )
    params["target_id"] = run.id
    job = jobs.create_job(db, kind="run", params=params, total=work.run_units(config), idempotency_key=idempotency_key)
    run.job_id = job.id
    return JSONResponse(job_document(job), 202)


@router.get(
    "/runs",
    response_model=RunList,
    response_model_exclude_unset=True,
    responses=responses(401, 403),
    summary="Runs, newest first",
)
def list_runs(
    db: DbDep, limit: Annotated[int, Query(ge=1, le=500)] = 50, offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0
) -> Any:
    total, rows = jobs.list_runs(db, limit, offset)
    marks = withdrawal.marks_of(db, "run", [r.id for r in rows])
    items = [
        run_document(r, jobs.get_job(db, r.job_id) if r.job_id else None) | {"withdrawn": marks.get(r.id)} for r in rows
    ]
    return {"total": total, "items": items}


def _run(db: DbDep, run_id: str) -> Run:
    return get_or_404(db, Run, run_id, "run")


@router.get(
    "/runs/{run_id}",
    response_model=RunOut,
    response_model_exclude_unset=True,
    responses=responses(401, 403, 404),
    summary="A run: its settings and job",
)
def get_run(run_id: Id, db: DbDep) -> Any:
    row = _run(db, run_id)
    doc = run_document(row, jobs.get_job(db, row.job_id) if row.job_id else None)
    return doc | {"withdrawn": withdrawal.marks_of(db, "run", [row.id]).get(row.id)}


@router.get(
    "/runs/{run_id}/results.json",
    response_model=ResultsDocument,
    responses=responses(401, 403, 404),
    summary="The run's results document (partial while it runs)",
)
def run_results(run_id: Id, db: DbDep) -> Any:
    row = _run(db, run_id)
    if row.result is None:
        raise ApiError(404, "no_results", "the run has no results yet")
    return JSONResponse(row.result)
