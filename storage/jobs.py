"""Data functions for jobs, analyses and runs. Like :mod:`storage.data`, they take a session and never commit.

A job is claimed by a worker with a conditional update (``status = 'queued'`` in the WHERE clause), so two
workers never run the same job. A running job whose heartbeat has gone stale (its worker died with the server)
is put back in the queue and runs again from the start; its ``done`` counter is never lowered, so progress never
goes backwards (the new attempt's progress shows once it passes the old one).
"""

from __future__ import annotations

import uuid
from datetime import datetime, timedelta
from typing import Any

from sqlalchemy import case, func, select, update
from sqlalchemy.orm import Session

from demoshape.storage.db import rows_changed
from demoshape.storage.models import FINISHED_STATUSES, Analysis, Job, JobStatus, Run, utcnow


def new_id() -> str:
    return uuid.uuid4().hex


def create_job(
    db: Session,
    *,
    kind: str,
    params: dict[str, Any],
    total: int,
    idempotency_key: str | None = None,
    job_id: str | None = None,
) -> Job:
    job = Job(
        id=job_id or new_id(),
        kind=kind,
        status=JobStatus.QUEUED,
        params=params,
        total=total,
        done=0,
        attempts=0,
        cancel_requested=False,
        idempotency_key=idempotency_key,
    )
    db.add(job)
    db.flush()
    return job


def job_by_key(db: Session, key: str) -> Job | None:
    return db.scalar(select(Job).where(Job.idempotency_key == key))


def get_job(db: Session, job_id: str) -> Job | None:
    return db.get(Job, job_id)


def list_jobs(
    db: Session, *, status: str | None = None, kind: str | None = None, limit: int = 50, offset: int = 0
) -> tuple[int, list[Job]]:
    stmt = select(Job)
    count = select(func.count(Job.id))
    if status is not None:
        stmt, count = stmt.where(Job.status == status), count.where(Job.status == status)
    if kind is not None:
        stmt, count = stmt.where(Job.kind == kind), count.where(Job.kind == kind)
    rows = db.scalars(stmt.order_by(Job.created_at.desc(), Job.id).limit(limit).offset(offset))
    return int(db.scalar(count) or 0), list(rows)


def requeue_stale(db: Session, stale_before: datetime) -> int:
    """Running jobs whose worker stopped beating before ``stale_before`` go back to the queue."""
    return rows_changed(
        db,
        update(Job)
        .where(Job.status == JobStatus.RUNNING, (Job.heartbeat_at < stale_before) | (Job.heartbeat_at.is_(None)))
        .values(status=JobStatus.QUEUED, worker=None),
    )


def claim_next(db: Session, worker: str) -> Job | None:
    """The oldest queued job, now running for ``worker``; None when the queue is empty or another won."""
    candidate = db.scalar(
        select(Job.id).where(Job.status == JobStatus.QUEUED).order_by(Job.created_at, Job.id).limit(1)
    )
    if candidate is None:
        return None
    now = utcnow()
    claimed = rows_changed(
        db,
        update(Job)
        .where(Job.id == candidate, Job.status == JobStatus.QUEUED)
        .values(status=JobStatus.RUNNING, worker=worker, started_at=now, heartbeat_at=now, attempts=Job.attempts + 1),
    )
    if claimed != 1:
        return None
    job = db.get(Job, candidate)
    if job is not None:
        db.refresh(job)
    return job


def _ours(job_id: str, worker: str) -> Any:
    return (Job.id == job_id) & (Job.status == JobStatus.RUNNING) & (Job.worker == worker)


def heartbeat(db: Session, job_id: str, worker: str, done: int, stage: str | None) -> tuple[bool, bool]:
    """Record progress; returns (still ours, cancel requested). ``done`` only grows and stays below total.

    One conditional UPDATE, so that a beat racing with :func:`finish` can never write over the final row.
    """
    below_total = case((Job.total - 1 < done, Job.total - 1), else_=done)
    beat = rows_changed(
        db,
        update(Job)
        .where(_ours(job_id, worker))
        .values(done=case((Job.done < below_total, below_total), else_=Job.done), stage=stage, heartbeat_at=utcnow()),
    )
    if beat != 1:
        return False, False
    return True, bool(db.scalar(select(Job.cancel_requested).where(Job.id == job_id)))


def finish(
    db: Session,
    job_id: str,
    worker: str,
    status: str,
    *,
    error: str | None = None,
    result: dict[str, Any] | None = None,
) -> bool:
    """End a job this worker runs: ``succeeded`` sets done = total in the same transaction."""
    if status not in FINISHED_STATUSES:
        raise ValueError(f"not a final status: {status}")
    values: dict[str, Any] = {"status": status, "error": error, "result": result, "finished_at": utcnow()}
    if status == JobStatus.SUCCEEDED:
        values["done"] = Job.total
    return rows_changed(db, update(Job).where(_ours(job_id, worker)).values(**values)) == 1


def release(db: Session, job_id: str, worker: str) -> bool:
    """A worker that stops (shutdown) hands its job back to the queue."""
    return bool(rows_changed(db, update(Job).where(_ours(job_id, worker)).values(status=JobStatus.QUEUED, worker=None)))


def request_cancel(db: Session, job_id: str) -> Job | None:
    """A queued job is cancelled at once; a running one when its worker next looks (within a heartbeat)."""
    queued = rows_changed(
        db,
        update(Job)
        .where(Job.id == job_id, Job.status == JobStatus.QUEUED)
        .values(status=JobStatus.CANCELLED, finished_at=utcnow()),
    )
    if queued != 1:
        db.execute(update(Job).where(Job.id == job_id, Job.status == JobStatus.RUNNING).values(cancel_requested=True))
    job = db.get(Job, job_id)
    if job is not None:
        db.refresh(job)
    return job


def stale_cutoff(seconds: float) -> datetime:
    return utcnow() - timedelta(seconds=seconds)


# --- analyses and runs ----------------------------------------------------------------------------


def create_analysis(db: Session, *, name: str, params: dict[str, Any], job_id: str | None) -> Analysis:
    row = Analysis(id=new_id(), name=name, params=params, job_id=job_id)
    db.add(row)
    db.flush()
    return row


def get_analysis(db: Session, analysis_id: str) -> Analysis | None:
    return db.get(Analysis, analysis_id)


def analysis_of_job(db: Session, job_id: str) -> Analysis | None:
    return db.scalar(select(Analysis).where(Analysis.job_id == job_id))


def list_analyses(db: Session, limit: int = 50, offset: int = 0) -> tuple[int, list[Analysis]]:
    rows = db.scalars(select(Analysis).order_by(Analysis.created_at.desc()).limit(limit).offset(offset))
    return int(db.scalar(select(func.count(Analysis.id))) or 0), list(rows)


def create_run(db: Session, *, name: str, params: dict[str, Any], analysis_id: str | None, job_id: str | None) -> Run:
    row = Run(id=new_id(), name=name, params=params, analysis_id=analysis_id, job_id=job_id)
    db.add(row)
    db.flush()
    return row


def get_run(db: Session, run_id: str) -> Run | None:
    return db.get(Run, run_id)


def run_of_job(db: Session, job_id: str) -> Run | None:
    return db.scalar(select(Run).where(Run.job_id == job_id))


def list_runs(db: Session, limit: int = 50, offset: int = 0) -> tuple[int, list[Run]]:
    rows = db.scalars(select(Run).order_by(Run.created_at.desc()).limit(limit).offset(offset))
    return int(db.scalar(select(func.count(Run.id))) or 0), list(rows)
