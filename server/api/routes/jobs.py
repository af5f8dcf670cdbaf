"""Jobs (analyses and learning runs): list, follow, cancel. Researchers only.

Submitting them is in :mod:`.analyses` and :mod:`.runs`; the documents in :mod:`..job_documents`.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query

from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.job_documents import job_document
from demoshape.server.api.job_schemas import JobList, JobOut
from demoshape.server.api.types import MAX_INT, Id
from demoshape.server.errors import responses
from demoshape.storage import jobs
from demoshape.storage.models import Job, JobKind, JobStatus

__all__ = ["Id", "router"]  # Id: server/dashboard.py takes its path ids from here

router = APIRouter(tags=["jobs"], dependencies=[Researcher])


@router.get(
    "/jobs",
    response_model=JobList,
    response_model_exclude_unset=True,
    responses=responses(401, 403),
    summary="Jobs, newest first",
)
def list_jobs(
    db: DbDep,
    status: JobStatus | None = None,
    kind: JobKind | None = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0,
) -> Any:
    total, rows = jobs.list_jobs(db, status=status, kind=kind, limit=limit, offset=offset)
    return {"total": total, "items": [job_document(j) for j in rows]}


def _job(db: DbDep, job_id: str) -> Job:
    return get_or_404(db, Job, job_id, "job")


@router.get(
    "/jobs/{job_id}",
    response_model=JobOut,
    response_model_exclude_unset=True,
    responses=responses(401, 403, 404),
    summary="A job's status, progress, time left, error and links",
)
def get_job(job_id: Id, db: DbDep) -> Any:
    return job_document(_job(db, job_id))


@router.delete(
    "/jobs/{job_id}",
    response_model=JobOut,
    response_model_exclude_unset=True,
    responses=responses(401, 403, 404),
    summary="Cancel a job (a queued one at once, a running one within a heartbeat)",
)
def cancel_job(job_id: Id, db: DbDep) -> Any:
    _job(db, job_id)
    job = jobs.request_cancel(db, job_id)
    assert job is not None
    return job_document(job)
