"""Data functions for sweeps and their cells. Like :mod:`storage.jobs`, they take a session and never commit.

A sweep's cells are written when it is submitted, each with its key (the hash of the cell's config); a cell is
finished once it has a run, written in the same transaction as that run, so a sweep job that is cancelled or
restarted keeps every cell it finished and its next attempt skips them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from demoshape.storage.jobs import new_id
from demoshape.storage.models import Run, Sweep, SweepCell, utcnow


def create_sweep(
    db: Session, *, name: str, params: dict[str, Any], cells: Sequence[tuple[str, dict[str, Any]]]
) -> Sweep:
    """A sweep and its planned cells (key, settings), in order."""
    row = Sweep(id=new_id(), name=name, params=params, job_id=None)
    db.add(row)
    db.flush()
    for position, (key, settings) in enumerate(cells):
        db.add(SweepCell(sweep_id=row.id, key=key, position=position, settings=settings))
    db.flush()
    return row


def get_sweep(db: Session, sweep_id: str) -> Sweep | None:
    return db.get(Sweep, sweep_id)


def sweep_of_job(db: Session, job_id: str) -> Sweep | None:
    return db.scalar(select(Sweep).where(Sweep.job_id == job_id))


def list_sweeps(db: Session, limit: int = 50, offset: int = 0) -> tuple[int, list[Sweep]]:
    rows = db.scalars(select(Sweep).order_by(Sweep.created_at.desc(), Sweep.id).limit(limit).offset(offset))
    return int(db.scalar(select(func.count(Sweep.id))) or 0), list(rows)


def cells_of(db: Session, sweep_id: str) -> list[SweepCell]:
    """The sweep's cells in their order."""
    return list(db.scalars(select(SweepCell).where(SweepCell.sweep_id == sweep_id).order_by(SweepCell.position)))


def cell_counts(db: Session, sweep_id: str) -> tuple[int, int]:
    """(finished cells, all cells) of a sweep."""
    done = func.count(SweepCell.run_id)
    row = db.execute(select(done, func.count(SweepCell.id)).where(SweepCell.sweep_id == sweep_id)).one()
    return int(row[0]), int(row[1])


def finished_results(db: Session, sweep_id: str) -> dict[str, dict[str, Any]]:
    """Key -> results document of every finished cell (from its run)."""
    rows = db.execute(
        select(SweepCell.key, Run.result)
        .join(Run, Run.id == SweepCell.run_id)
        .where(SweepCell.sweep_id == sweep_id, Run.result.is_not(None))
    )
    return {key: result for key, result in rows}


def finish_cell(
    db: Session,
    sweep: Sweep,
    key: str,
    *,
    run_name: str,
    run_params: dict[str, Any],
    analysis_id: str | None,
    result: dict[str, Any],
    summary: dict[str, Any],
) -> SweepCell | None:
    """Record a finished cell: a run holding its results document, and the cell's summary; None if no such cell."""
    cell = db.scalar(select(SweepCell).where(SweepCell.sweep_id == sweep.id, SweepCell.key == key))
    if cell is None:
        return None
    run = Run(id=new_id(), name=run_name, params=run_params, analysis_id=analysis_id, job_id=None, result=result)
    db.add(run)
    db.flush()
    cell.run_id, cell.summary, cell.finished_at = run.id, summary, utcnow()
    db.flush()
    return cell
