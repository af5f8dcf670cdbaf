"""The JSON documents of jobs, analyses and runs, built from their rows (the shapes of :mod:`.job_schemas`)."""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any

from demoshape.storage.models import Job


def iso(value: datetime | None) -> str | None:
    """ISO 8601 in UTC (SQLite hands back naive datetimes: they were stored in UTC)."""
    if value is None:
        return None
    return (value if value.tzinfo else value.replace(tzinfo=UTC)).isoformat()


def eta(job: Job) -> float | None:
    """Seconds left, extrapolated from the progress so far; None unless running with some progress."""
    if job.status != "running" or not job.started_at or job.done <= 0:
        return None
    started = job.started_at if job.started_at.tzinfo else job.started_at.replace(tzinfo=UTC)
    elapsed = (datetime.now(UTC) - started).total_seconds()
    return max(0.0, elapsed * (job.total - job.done) / job.done)


def _links(job: Job) -> dict[str, str]:
    links = {"self": f"/api/jobs/{job.id}"}
    target = job.params.get("target_id")
    if job.kind == "analysis" and target:
        links["analysis"] = f"/api/analyses/{target}"
        links["dashboard"] = f"/dashboard/analysis.html?id={target}"
    if job.kind == "run" and target:
        links["run"] = f"/api/runs/{target}"
        links["results"] = f"/api/runs/{target}/results.json"
        links["dashboard"] = f"/dashboard/run.html?id={target}"
    if job.kind == "sweep" and target:
        links["sweep"] = f"/api/sweeps/{target}"
        links["dashboard"] = f"/dashboard/sweep.html?id={target}"
    return links


def job_document(job: Job) -> dict[str, Any]:
    """A job as :class:`JobOut`; a run's also counts runs and episodes."""
    out: dict[str, Any] = {
        "id": job.id,
        "kind": job.kind,
        "status": job.status,
        "done": job.done,
        "total": job.total,
        "progress": job.done / job.total if job.total else 0.0,
        "stage": job.stage,
        "attempts": job.attempts,
        "eta_s": eta(job),
        "error": job.error,
        "result": job.result or {},
        "links": _links(job),
        "created_at": iso(job.created_at),
        "started_at": iso(job.started_at),
        "finished_at": iso(job.finished_at),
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


def analysis_document(row: Any, job: Job | None, full: bool) -> dict[str, Any]:
    """An analysis as :class:`AnalysisOut` (``full``) or as :class:`AnalysisListItem`."""
    params = {k: v for k, v in row.params.items() if k not in ("request_hash", "target_id")}
    out: dict[str, Any] = {
        "id": row.id,
        "name": row.name,
        "params": params,
        "job": job_document(job) if job else None,
        "created_at": iso(row.created_at),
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


def run_document(row: Any, job: Job | None) -> dict[str, Any]:
    """A run as :class:`RunOut`: its settings without the demonstration ids (their number instead)."""
    params = {k: v for k, v in row.params.items() if k not in ("request_hash", "target_id", "episode_ids")}
    params["demonstrations"] = None if row.params.get("episode_ids") is None else len(row.params["episode_ids"])
    return {
        "id": row.id,
        "name": row.name,
        "analysis_id": row.analysis_id,
        "params": params,
        "job": job_document(job) if job else None,
        "created_at": iso(row.created_at),
        "has_results": row.result is not None,
        "partial": bool(row.result and row.result.get("partial")),
    }


def sweep_document(row: Any, job: Job | None, cells: list[Any] | None, counts: tuple[int, int]) -> dict[str, Any]:
    """A sweep as :class:`SweepOut` (with ``cells``) or as an item of a list (without)."""
    params = {k: v for k, v in row.params.items() if k not in ("request_hash", "target_id", "episode_ids")}
    params["demonstrations"] = None if row.params.get("episode_ids") is None else len(row.params["episode_ids"])
    out: dict[str, Any] = {
        "id": row.id,
        "name": row.name,
        "params": params,
        "job": job_document(job) if job else None,
        "created_at": iso(row.created_at),
        "cells_done": counts[0],
        "cells_total": counts[1],
    }
    if cells is not None:
        running = job is not None and job.status == "running"
        items = []
        for c in cells:
            status = "done" if c.run_id is not None else "running" if running else "pending"
            running = running and status == "done"  # the first unfinished cell of a running job is the one running
            links = {}
            if c.run_id is not None:
                links = {
                    "run": f"/api/runs/{c.run_id}",
                    "results": f"/api/runs/{c.run_id}/results.json",
                    "dashboard": f"/dashboard/run.html?id={c.run_id}",
                }
            items.append(
                {
                    "key": c.key,
                    "settings": c.settings,
                    "status": status,
                    "summary": c.summary,
                    "run_id": c.run_id,
                    "finished_at": iso(c.finished_at),
                    "links": links,
                }
            )
        out["cells"] = items
    return out
