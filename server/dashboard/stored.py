"""The stored analysis and run documents the dashboard routes read, with the 404s for what they lack."""

from __future__ import annotations

from typing import Any

from sqlalchemy.orm import Session

from demoshape.server.api.deps import get_or_404
from demoshape.server.errors import ApiError
from demoshape.storage.models import Analysis, Run


def analysis_result(db: Session, analysis_id: str) -> dict[str, Any]:
    row = get_or_404(db, Analysis, analysis_id, "analysis")
    if row.result is None:
        raise ApiError(404, "no_results", "the analysis has no results yet")
    return row.result


def radius_of(result: dict[str, Any], radius: float | None) -> dict[str, Any]:
    """An analysis's result for one radius (the smallest when none is named)."""
    radii = result["radii"]
    if radius is None:
        return radii[sorted(radii, key=float)[0]]
    key = f"{radius:g}"
    if key not in radii:
        raise ApiError(404, "not_found", f"the analysis has no radius {key}; it has {', '.join(radii)}")
    return radii[key]


def run_row(db: Session, run_id: str) -> Run:
    return get_or_404(db, Run, run_id, "run")


def run_results(db: Session, run_id: str) -> dict[str, Any]:
    row = run_row(db, run_id)
    if row.result is None:
        raise ApiError(404, "no_results", "the run has no results yet")
    return row.result


def condition_names(results: dict[str, Any], wanted: list[str] | None) -> list[str]:
    """The run's conditions, or those of ``wanted`` it has (in the order asked)."""
    names = [c["name"] for c in results["conditions"]]
    return names if not wanted else [n for n in wanted if n in names]


def pick_condition(results: dict[str, Any], condition: str | None) -> str:
    """The named condition, or the run's last one."""
    names = [c["name"] for c in results["conditions"]]
    if not names:
        raise ApiError(404, "no_results", "the run has no finished condition yet")
    if condition is None:
        return names[-1]
    if condition not in names:
        raise ApiError(404, "not_found", f"the run has no condition {condition[:80]!r}")
    return condition
