"""Analyses and learning runs as jobs: submit (202 + the job), follow, cancel, fetch results. Researchers only.

A submission records exactly what it will use - the demonstration ids, every setting - in the job's params,
so a result can be traced back and rerun. ``Idempotency-Key`` makes a resubmission return the first job.
"""

from __future__ import annotations

import hashlib
import json
from datetime import UTC, datetime
from typing import Annotated, Any, Literal, TypeVar

from fastapi import APIRouter, Header, Path, Query, Request
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field

from demoshape.core import maze as maze_mod
from demoshape.core.experiment import LearningSettings
from demoshape.core.study import StudyConfig, plan
from demoshape.core.transfer import KINDS, ValueScale
from demoshape.server.api.deps import DbDep, Researcher
from demoshape.server.api.routes.demonstrations import MAX_INT, NO_NUL
from demoshape.server.errors import ApiError, responses
from demoshape.server.jobs import work
from demoshape.storage import data, jobs
from demoshape.storage.models import Job, Run

router = APIRouter(tags=["jobs"], dependencies=[Researcher])
T = TypeVar("T")
Id = Annotated[str, Path(pattern=NO_NUL, max_length=200)]

Kind = Literal["none", "init", "shaping", "rl-value", "reward-only", "flat"]
MAX_WORK = 50_000_000
"""Most run-episodes one run job may ask for."""
MAX_LAYOUT_CHARS = 250_000


class DemoFilterIn(BaseModel):
    player: str | None = Field(None, max_length=64, pattern=NO_NUL)
    source: Literal["human", "bot"] | None = None
    success: bool | None = Field(True, description="analyses count successful episodes: the default")
    since: datetime | None = None
    until: datetime | None = None
    min_length: int | None = Field(None, ge=0, le=MAX_INT)


class AnalysisIn(BaseModel):
    name: str = Field("", max_length=128, pattern=NO_NUL)
    filter: DemoFilterIn = Field(default_factory=DemoFilterIn)
    radii: list[Annotated[float, Field(ge=0, le=50)]] = Field([0.0, 2.0, 5.0, 10.0], min_length=1, max_length=20)
    beacon_seed: int = Field(0, ge=0, le=2**31)


class RunIn(BaseModel):
    name: str = Field("", max_length=128, pattern=NO_NUL)
    maze: Literal[maze_mod.SHIPPED] = Field("fig3", description="a shipped layout (ignored with layout)")  # type: ignore[valid-type]
    layout: str | None = Field(
        None, max_length=MAX_LAYOUT_CHARS, pattern=NO_NUL, description="an uploaded ASCII layout"
    )
    analysis_id: str | None = Field(
        None, max_length=32, pattern=NO_NUL, description="whose demonstrations to use; none: the scripted demonstrator"
    )
    conditions: list[Kind] = Field(list(KINDS), min_length=1, max_length=len(KINDS))
    demos: list[Annotated[int, Field(ge=1, le=1_000_000)]] | None = Field(None, min_length=1, max_length=20)
    radii: list[Annotated[float, Field(ge=0, le=50)]] | None = Field(None, min_length=1, max_length=20)
    fig6_radius: float | None = Field(None, ge=0, le=50)
    fig7_demos: int | None = Field(None, ge=1)
    runs: int = Field(40, ge=1, le=1000)
    episodes: int = Field(100, ge=1, le=1_000_000)
    alpha: float = Field(0.1, gt=0, le=1)
    gamma: float = Field(0.99, ge=0, le=1)
    epsilon: float = Field(0.05, ge=0, le=1)
    scale: float = Field(1.0, ge=-1e6, le=1e6)
    offset: float = Field(0.0, ge=-1e6, le=1e6)
    seed: int = Field(0, ge=0, le=2**31)
    beacon_seed: int = Field(0, ge=0, le=2**31)
    max_steps: int = Field(5_000_000, ge=1, le=50_000_000)


def _request_hash(kind: str, body: BaseModel) -> str:
    raw = json.dumps({"kind": kind, **body.model_dump(mode="json")}, sort_keys=True)
    return hashlib.sha256(raw.encode()).hexdigest()


def _eta(job: Job) -> float | None:
    if job.status != "running" or not job.started_at or job.done <= 0:
        return None
    started = job.started_at if job.started_at.tzinfo else job.started_at.replace(tzinfo=UTC)
    elapsed = (datetime.now(UTC) - started).total_seconds()
    return max(0.0, elapsed * (job.total - job.done) / job.done)


def _iso(value: datetime | None) -> str | None:
    """ISO 8601 in UTC (SQLite hands back naive datetimes: they were stored in UTC)."""
    if value is None:
        return None
    return (value if value.tzinfo else value.replace(tzinfo=UTC)).isoformat()


def job_document(job: Job, db: Any = None) -> dict[str, Any]:
    links: dict[str, str] = {"self": f"/api/jobs/{job.id}"}
    result = job.result or {}
    target = job.params.get("target_id")
    if job.kind == "analysis" and target:
        links["analysis"] = f"/api/analyses/{target}"
        links["dashboard"] = f"/dashboard/analysis.html?id={target}"
    if job.kind == "run" and target:
        links["run"] = f"/api/runs/{target}"
        links["results"] = f"/api/runs/{target}/results.json"
        links["dashboard"] = f"/dashboard/run.html?id={target}"
    out: dict[str, Any] = {
        "id": job.id,
        "kind": job.kind,
        "status": job.status,
        "done": job.done,
        "total": job.total,
        "progress": job.done / job.total if job.total else 0.0,
        "stage": job.stage,
        "attempts": job.attempts,
        "eta_s": _eta(job),
        "error": job.error,
        "result": result,
        "links": links,
        "created_at": _iso(job.created_at),
        "started_at": _iso(job.started_at),
        "finished_at": _iso(job.finished_at),
        "idempotency_key": job.idempotency_key,
    }
    if job.kind == "run":
        learning = (job.params.get("config") or {}).get("learning") or {}
        runs, episodes = int(learning.get("runs", 1)), max(1, int(learning.get("episodes", 1)))
        conditions = max(1, job.total // max(1, runs * episodes))
        out["runs_total"] = runs * conditions
        out["episodes_total"] = job.total
        out["runs_done"] = (job.done // episodes) if job.status != "succeeded" else runs * conditions
        out["episodes_done"] = job.done
    return out


def _existing(db: DbDep, key: str | None, digest: str) -> JSONResponse | None:
    if key is None:
        return None
    job = jobs.job_by_key(db, key)
    if job is None:
        return None
    if job.params.get("request_hash") != digest:
        raise ApiError(
            409, "idempotency_conflict", f"Idempotency-Key {key!r} was used for a different request (job {job.id})"
        )
    return JSONResponse(job_document(job), 200)


IdempotencyKey = Annotated[str | None, Header(alias="Idempotency-Key", max_length=128)]


@router.post(
    "/analyses",
    status_code=202,
    responses={
        200: {"description": "the job an earlier request with this Idempotency-Key made"},
        **responses(400, 401, 403, 409, 422),
    },
    summary="Count visits and fit L for some demonstrations, as a job",
)
def submit_analysis(body: AnalysisIn, db: DbDep, idempotency_key: IdempotencyKey = None) -> Any:
    digest = _request_hash("analysis", body)
    again = _existing(db, idempotency_key, digest)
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
    params = {
        "filter": f.model_dump(mode="json"),
        "radii": body.radii,
        "beacon_seed": body.beacon_seed,
        "episode_ids": ids,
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
    db.commit()
    return JSONResponse(job_document(job), 202)


def _run_config(body: RunIn, db: DbDep) -> tuple[StudyConfig, list[str] | None]:
    layout = ""
    if body.layout is not None:
        try:
            maze_mod.parse(body.layout, name=body.name or "uploaded")
        except maze_mod.LayoutError as exc:
            raise ApiError(422, "invalid_layout", str(exc)) from None
        layout = body.layout
    ids: list[str] | None = None
    wins = 0
    radii: tuple[float, ...] = (0.0, 2.0, 5.0, 10.0)
    demos: tuple[int, ...] = (5, 20, 100)
    if body.analysis_id is not None:
        analysis = _found(jobs.get_analysis(db, body.analysis_id), "analysis", body.analysis_id)
        ids = list(analysis.params["episode_ids"])
        radii = tuple(analysis.params["radii"])
        wins = sum(1 for d in data.demonstrations_by_ids(db, ids) if d.success)
        if wins == 0 and set(body.conditions) & {"init", "shaping", "flat"}:
            raise ApiError(422, "no_demonstrations", "the analysis has no successful demonstrations")
        demos = (max(wins, 1),)
    demos = tuple(body.demos) if body.demos else demos
    radii = tuple(body.radii) if body.radii else radii
    fig6 = body.fig6_radius if body.fig6_radius is not None else (2.0 if 2.0 in radii else radii[0])
    try:
        config = StudyConfig(
            maze=(body.name or "uploaded") if layout else body.maze,
            layout=layout,
            demos=demos,
            radii=radii,
            conditions=tuple(body.conditions),
            fig6_radius=fig6,
            fig7_demos=body.fig7_demos or 0,
            learning=LearningSettings(
                runs=body.runs,
                episodes=body.episodes,
                alpha=body.alpha,
                gamma=body.gamma,
                epsilon=body.epsilon,
                seed=body.seed,
                max_steps=body.max_steps,
            ),
            value_scale=ValueScale(scale=body.scale, offset=body.offset),
            beacon_seed=body.beacon_seed,
            demo_seed=body.seed,
        )
    except ValueError as exc:
        raise ApiError(422, "invalid_run", str(exc)) from None
    if ids is not None:
        need = max([d for d, _ in plan(config)[0]], default=0)
        if need > wins:
            raise ApiError(
                422,
                "too_few_demonstrations",
                f"the run needs {need} successful demonstrations, the analysis has {wins}",
            )
    if config.units > MAX_WORK:
        raise ApiError(422, "too_much_work", f"{config.units} run-episodes asked; at most {MAX_WORK} per run")
    return config, ids


@router.post(
    "/runs",
    status_code=202,
    responses={
        200: {"description": "the job an earlier request with this Idempotency-Key made"},
        **responses(400, 401, 403, 404, 409, 422),
    },
    summary="Q-learning in a maze for several conditions, as a job",
)
def submit_run(body: RunIn, db: DbDep, idempotency_key: IdempotencyKey = None) -> Any:
    digest = _request_hash("run", body)
    again = _existing(db, idempotency_key, digest)
    if again is not None:
        return again
    config, ids = _run_config(body, db)
    params: dict[str, Any] = {
        "config": config.to_dict(),
        "analysis_id": body.analysis_id,
        "episode_ids": ids,
        "request_hash": digest,
    }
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
    db.commit()
    return JSONResponse(job_document(job), 202)


@router.get("/jobs", responses=responses(401, 403), summary="Jobs, newest first")
def list_jobs(
    db: DbDep,
    status: Literal["queued", "running", "succeeded", "failed", "cancelled"] | None = None,
    kind: Literal["analysis", "run"] | None = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0,
) -> dict[str, Any]:
    total, rows = jobs.list_jobs(db, status=status, kind=kind, limit=limit, offset=offset)
    return {"total": total, "items": [job_document(j) for j in rows]}


def _found(row: T | None, what: str, key: str) -> T:
    if row is None:
        raise ApiError(404, "not_found", f"no {what} {key[:40]!r}")
    return row


def _job(db: DbDep, job_id: str) -> Job:
    return _found(jobs.get_job(db, job_id) if len(job_id) <= 32 else None, "job", job_id)


@router.get(
    "/jobs/{job_id}", responses=responses(401, 403, 404), summary="A job's status, progress, time left, error and links"
)
def get_job(job_id: Id, db: DbDep) -> dict[str, Any]:
    return job_document(_job(db, job_id))


@router.delete(
    "/jobs/{job_id}",
    responses=responses(401, 403, 404),
    summary="Cancel a job (a queued one at once, a running one within a heartbeat)",
)
def cancel_job(job_id: Id, db: DbDep) -> dict[str, Any]:
    _job(db, job_id)
    job = jobs.request_cancel(db, job_id)
    db.commit()
    assert job is not None
    return job_document(job)


def _analysis_document(row: Any, job: Job | None, full: bool) -> dict[str, Any]:
    params = {k: v for k, v in row.params.items() if k not in ("request_hash", "target_id")}
    out: dict[str, Any] = {
        "id": row.id,
        "name": row.name,
        "params": params,
        "job": job_document(job) if job else None,
        "created_at": _iso(row.created_at),
    }
    if full:
        out["result"] = row.result
    else:
        params.pop("episode_ids", None)
        out["demonstrations"] = len(row.params.get("episode_ids", []))
        out["summary"] = (
            None
            if row.result is None
            else {
                r: {"coefficients": a["coefficients"], "r2": a["r2"], "demos": a["demos"]}
                for r, a in row.result["radii"].items()
            }
        )
    return out


@router.get("/analyses", responses=responses(401, 403), summary="Analyses, newest first")
def list_analyses(
    db: DbDep, limit: Annotated[int, Query(ge=1, le=500)] = 50, offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0
) -> dict[str, Any]:
    total, rows = jobs.list_analyses(db, limit, offset)
    return {
        "total": total,
        "items": [_analysis_document(r, jobs.get_job(db, r.job_id) if r.job_id else None, False) for r in rows],
    }


@router.get(
    "/analyses/{analysis_id}",
    responses=responses(401, 403, 404),
    summary="An analysis: its demonstrations, counts, beacons, L and R^2",
)
def get_analysis(analysis_id: Id, db: DbDep) -> dict[str, Any]:
    row = _found(jobs.get_analysis(db, analysis_id) if len(analysis_id) <= 32 else None, "analysis", analysis_id)
    return _analysis_document(row, jobs.get_job(db, row.job_id) if row.job_id else None, True)


def _run_document(row: Any, job: Job | None) -> dict[str, Any]:
    params = {k: v for k, v in row.params.items() if k not in ("request_hash", "target_id", "episode_ids")}
    params["demonstrations"] = None if row.params.get("episode_ids") is None else len(row.params["episode_ids"])
    return {
        "id": row.id,
        "name": row.name,
        "analysis_id": row.analysis_id,
        "params": params,
        "job": job_document(job) if job else None,
        "created_at": _iso(row.created_at),
        "has_results": row.result is not None,
        "partial": bool(row.result and row.result.get("partial")),
    }


@router.get("/runs", responses=responses(401, 403), summary="Runs, newest first")
def list_runs(
    db: DbDep, limit: Annotated[int, Query(ge=1, le=500)] = 50, offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0
) -> dict[str, Any]:
    total, rows = jobs.list_runs(db, limit, offset)
    return {"total": total, "items": [_run_document(r, jobs.get_job(db, r.job_id) if r.job_id else None) for r in rows]}


def _run(db: DbDep, run_id: str) -> Run:
    return _found(jobs.get_run(db, run_id) if len(run_id) <= 32 else None, "run", run_id)


@router.get("/runs/{run_id}", responses=responses(401, 403, 404), summary="A run: its settings and job")
def get_run(run_id: Id, db: DbDep) -> dict[str, Any]:
    row = _run(db, run_id)
    return _run_document(row, jobs.get_job(db, row.job_id) if row.job_id else None)


@router.get(
    "/runs/{run_id}/results.json",
    responses=responses(401, 403, 404),
    summary="The run's results document (partial while it runs)",
)
def run_results(run_id: Id, db: DbDep, request: Request) -> Any:
    row = _run(db, run_id)
    if row.result is None:
        raise ApiError(404, "no_results", "the run has no results yet")
    return JSONResponse(row.result)
