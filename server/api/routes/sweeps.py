"""Sweeps as jobs: a base run request and the settings it varies (a grid or a list of cells). Researchers only.

The base is a run request (``POST /api/runs``'s body, so the same defaults, limits and derivations); every cell
is checked (bounds, the server's limits, the maze, the baseline, the demonstrations an analysis has) before
anything is queued: a bad sweep is a 422 naming the field. Each finished cell becomes a run of its own
(``/api/runs/{id}/results.json``); the sweep's document lists the cells with their scorecard summaries.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query
from fastapi.responses import JSONResponse

from demoshape.core import maze as maze_mod
from demoshape.core import sweep
from demoshape.core.configs import plan
from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.job_documents import job_document, sweep_document
from demoshape.server.api.job_requests import IdempotencyKey, existing, request_hash, submission_responses
from demoshape.server.api.job_schemas import JobOut, RunIn, SweepIn, SweepList, SweepOut
from demoshape.server.api.run_config import MAX_WORK, run_config
from demoshape.server.api.types import MAX_INT, Id
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data, jobs, labels, sweeps, withdrawal
from demoshape.storage.models import JobKind, Sweep

router = APIRouter(tags=["jobs"], dependencies=[Researcher])
MAX_SWEEP_WORK = 200_000_000
"""Most run-episodes one sweep may ask for, over all its cells."""


VARIABLE = frozenset(RunIn.model_fields) - {"name", "analysis_id"} | set(sweep.ALIASES)
"""What a sweep on the server may vary: the settings of a run request (not, say, the source task's ticks)."""


def _plan(body: SweepIn, db: DbDep) -> tuple[sweep.Sweep, list[str] | None]:
    names = list(body.grid or {}) + [n for row in body.cells or [] for n in row]
    for name in names:
        if name not in VARIABLE:
            why = "unknown setting" if name not in sweep.factors() else "not a setting of a run request"
            raise ApiError(422, "invalid_sweep", f"{name[:64]}: {why}; a sweep may vary {', '.join(sorted(VARIABLE))}")
    base, ids = run_config(body.base, db)
    for name, values in (body.grid or {}).items():  # the server loads shipped mazes only, never a path
        if name == "maze" and any(v not in maze_mod.SHIPPED for v in values):
            raise ApiError(422, "invalid_sweep", f"maze: one of {', '.join(maze_mod.SHIPPED)}")
    for row in body.cells or []:
        if "maze" in row and row["maze"] not in maze_mod.SHIPPED:
            raise ApiError(422, "invalid_sweep", f"maze: one of {', '.join(maze_mod.SHIPPED)}")
    try:
        planned = sweep.expand(base, grid=body.grid, cells=body.cells, server=True)
    except sweep.SweepError as exc:
        raise ApiError(422, "invalid_sweep", str(exc)) from None
    wins = None if ids is None else sum(1 for d in data.demonstrations_by_ids(db, ids) if d.success)
    for cell in planned.cells:
        if cell.config.units > MAX_WORK:
            raise ApiError(422, "too_much_work", f"cell {sweep.cell_label(cell)}: at most {MAX_WORK} run-episodes")
        need = max([d for d, _ in plan(cell.config)[0]], default=0)
        if wins is not None and need > wins:
            raise ApiError(
                422,
                "too_few_demonstrations",
                f"demos: cell {sweep.cell_label(cell)} needs {need} successful demonstrations, the analysis has {wins}",
            )
    if planned.units > MAX_SWEEP_WORK:
        raise ApiError(422, "too_much_work", f"{planned.units} run-episodes asked; at most {MAX_SWEEP_WORK} per sweep")
    return planned, ids


def _jsonable(value: Any) -> Any:
    return list(value) if isinstance(value, tuple) else value


@router.post(
    "/sweeps",
    status_code=202,
    response_model=JobOut,
    responses=submission_responses(400, 401, 403, 404, 409, 422),
    summary="One study per cell of a grid (or list) over settings, as a job",
)
def submit_sweep(body: SweepIn, db: DbDep, idempotency_key: IdempotencyKey = None) -> Any:
    digest = request_hash("sweep", body)
    again = existing(db, idempotency_key, digest)
    if again is not None:
        return again
    planned, ids = _plan(body, db)
    params: dict[str, Any] = {
        "base": planned.base.to_dict(),
        "analysis_id": body.base.analysis_id,
        "episode_ids": ids,
        "request_hash": digest,
    }
    if ids is not None:
        params["labels"] = labels.selection_state(db, ids)
    if body.grid is not None:
        params["grid"] = {k: [_jsonable(v) for v in vals] for k, vals in body.grid.items()}
    else:
        params["cells"] = [{k: _jsonable(v) for k, v in row.items()} for row in body.cells or []]
    cells = [(c.key, {k: _jsonable(v) for k, v in c.settings.items()}) for c in planned.cells]
    factors = ", ".join(name for name, _ in planned.factors)
    row = sweeps.create_sweep(
        db, name=body.name or f"{planned.base.maze}: sweep over {factors}", params=params, cells=cells
    )
    params["target_id"] = row.id
    job = jobs.create_job(db, kind=JobKind.SWEEP, params=params, total=planned.units, idempotency_key=idempotency_key)
    row.job_id = job.id
    return JSONResponse(job_document(job), 202)


@router.get(
    "/sweeps",
    response_model=SweepList,
    responses=responses(401, 403),
    summary="Sweeps, newest first (without their cells)",
)
def list_sweeps(
    db: DbDep, limit: Annotated[int, Query(ge=1, le=500)] = 50, offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0
) -> Any:
    total, rows = sweeps.list_sweeps(db, limit, offset)
    marks = withdrawal.marks_of(db, "sweep", [r.id for r in rows])
    items = [
        sweep_document(r, jobs.get_job(db, r.job_id) if r.job_id else None, None, sweeps.cell_counts(db, r.id))
        | {"withdrawn": marks.get(r.id)}
        for r in rows
    ]
    return {"total": total, "items": items}


@router.get(
    "/sweeps/{sweep_id}",
    response_model=SweepOut,
    responses=responses(401, 403, 404),
    summary="A sweep: its settings, job and cells (status, scorecard summary, run)",
)
def get_sweep(sweep_id: Id, db: DbDep) -> Any:
    row = get_or_404(db, Sweep, sweep_id, "sweep")
    cells = sweeps.cells_of(db, row.id)
    done = sum(c.run_id is not None for c in cells)
    doc = sweep_document(row, jobs.get_job(db, row.job_id) if row.job_id else None, cells, (done, len(cells)))
    return doc | {"withdrawn": withdrawal.marks_of(db, "sweep", [row.id]).get(row.id)}
