"""The dashboards' server side: plotly.js from the installed package, and figures as Plotly JSON.

The pages under ``/dashboard/`` (``web/dashboard/``) are static HTML and ES modules; every figure they draw is
built here by :mod:`demoshape.presentation.figures` from the stored documents and returned as ``{"data", "layout"}`` for
``Plotly.react``. Everything under ``/api/figures`` and ``/api/dashboard`` needs the researcher token.
"""

from __future__ import annotations

import html
from datetime import UTC
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import plotly
from fastapi import APIRouter, Query
from fastapi.responses import FileResponse
from pydantic import StringConstraints
from sqlalchemy import func, select

from demoshape.core import maze as maze_mod
from demoshape.core.analysis import analyze
from demoshape.core.transfer import ValueScale, maze_values
from demoshape.core.value_model import LinearValueModel
from demoshape.presentation import figures
from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.types import NO_NUL, Id, Source
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data
from demoshape.storage.models import Analysis, EpisodeRecord, GameRecord, Player, Run

PLOTLY_JS = Path(plotly.__file__).resolve().parent / "package_data" / "plotly.min.js"
MAX_TRAJECTORIES = 200
MAX_COUNTED = 2000
"""Most successful demonstrations the on-the-fly counts of the demonstrations page use."""

router = APIRouter()
"""``/dashboard/plotly.min.js``; include it before the static mount at ``/``."""
api = APIRouter(prefix="/api", tags=["dashboard"], dependencies=[Researcher], responses=responses(401, 403, 404))
"""Figures and the small lists the dashboard pages need."""

Figure = dict[str, Any]


@router.get("/dashboard/plotly.min.js", include_in_schema=False)
def plotly_js() -> FileResponse:
    if not PLOTLY_JS.is_file():
        raise ApiError(404, "not_found", f"plotly.js is not installed with the plotly package ({PLOTLY_JS})")
    return FileResponse(PLOTLY_JS, media_type="text/javascript", headers={"Cache-Control": "public, max-age=86400"})


def _meta(fig: Figure, **meta: Any) -> Figure:
    fig["layout"]["meta"] = {**(fig["layout"].get("meta") or {}), **meta}
    return fig


# --- lists --------------------------------------------------------------------------------------------------


@api.get("/dashboard/players", summary="Players with their episode counts (for the filters)")
def players(db: DbDep) -> dict[str, Any]:
    stmt = (
        select(
            Player.name,
            GameRecord.source,
            func.count(EpisodeRecord.id),
            func.count(EpisodeRecord.id).filter(EpisodeRecord.success),
        )
        .join(GameRecord, GameRecord.player_id == Player.id)
        .join(EpisodeRecord, EpisodeRecord.game_id == GameRecord.id)
        .group_by(Player.name, GameRecord.source)
        .order_by(Player.name, GameRecord.source)
    )
    return {
        "items": [
            {"player": p, "source": s, "episodes": int(n), "successful": int(ok)} for p, s, n, ok in db.execute(stmt)
        ]
    }


@api.get("/dashboard/mazes", summary="The shipped maze layouts")
def mazes() -> dict[str, Any]:
    items = []
    for name in maze_mod.SHIPPED:
        m = maze_mod.load(name)
        items.append(
            {"name": name, "rows": m.rows, "cols": m.cols, "optimal_return": m.optimal_return(), "layout": m.to_text()}
        )
    return {"items": items}


# --- overview and demonstrations ----------------------------------------------------------------------------


@api.get("/figures/overview/success", summary="Success rate of the episodes over time")
def success_over_time(
    db: DbDep, bins: Annotated[int, Query(ge=1, le=200)] = 24, source: Source | None = None
) -> Figure:
    stmt = select(EpisodeRecord.created_at, EpisodeRecord.success).join(
        GameRecord, EpisodeRecord.game_id == GameRecord.id
    )
    if source is not None:
        stmt = stmt.where(GameRecord.source == source)
    rows = db.execute(stmt).all()
    times = [(t if t.tzinfo else t.replace(tzinfo=UTC)).timestamp() for t, _ in rows]
    return figures.to_json(figures.success_over_time(times, [bool(s) for _, s in rows], bins))


def _demo_filter(player: str | None, source: Source | None, success: bool | None) -> data.DemoFilter:
    return data.DemoFilter(player=player or None, source=source, success=success)


@api.get("/figures/demonstrations/trajectories", summary="Fig. 4: the latest matching demonstrations")
def trajectories(
    db: DbDep,
    player: Annotated[str | None, Query(max_length=64, pattern=NO_NUL)] = None,
    source: Source | None = None,
    success: bool | None = None,
    limit: Annotated[int, Query(ge=1, le=MAX_TRAJECTORIES)] = 30,
) -> Figure:
    f = _demo_filter(player, source, success)
    total = data.count_demonstrations(db, f)
    rows = data.list_demonstrations(db, f, limit=limit, offset=max(0, total - limit))
    demos = []
    for e, g, _player in rows:
        arrays = data.arrays_of(e)
        demos.append(
            {
                "episode_id": data.episode_id(g.id, e.index),
                "dx": arrays["dx"],
                "dy": arrays["dy"],
                "flap": arrays["flap"],
            }
        )
    fig = figures.trajectories(demos, limit=limit)
    return _meta(figures.to_json(fig), matching=total, shown=len(demos))


@api.get("/figures/demonstrations/counts", summary="Fig. 5 computed now over the matching successful episodes")
def counts(
    db: DbDep,
    player: Annotated[str | None, Query(max_length=64, pattern=NO_NUL)] = None,
    source: Source | None = None,
    radius: Annotated[float, Query(ge=0, le=50)] = 2.0,
    cap: Annotated[int, Query(ge=1, le=MAX_COUNTED)] = 200,
    beacon_seed: Annotated[int, Query(ge=0, le=2**31)] = 0,
) -> Figure:
    f = _demo_filter(player, source, True)
    ids = data.episode_ids_matching(db, f)
    if not ids:
        raise ApiError(404, "no_demonstrations", "no successful demonstrations match the filter")
    used = ids[-cap:]
    result = analyze(data.demonstrations_by_ids(db, used), radius, beacon_seed=beacon_seed)
    fig = figures.visit_counts(result.to_dict())
    return _meta(
        figures.to_json(fig),
        matching=len(ids),
        counted=result.demos,
        radius=radius,
        coefficients=result.model.coefficients.tolist(),
        r2=result.model.r2,
    )


# --- analyses -----------------------------------------------------------------------------------------------


def _analysis_result(db: DbDep, analysis_id: str) -> dict[str, Any]:
    row = get_or_404(db, Analysis, analysis_id, "analysis")
    if row.result is None:
        raise ApiError(404, "no_results", "the analysis has no results yet")
    return row.result


def _radius(result: dict[str, Any], radius: float | None) -> dict[str, Any]:
    radii = result["radii"]
    if radius is None:
        return radii[sorted(radii, key=float)[0]]
    key = f"{radius:g}"
    if key not in radii:
        raise ApiError(404, "not_found", f"the analysis has no radius {key}; it has {', '.join(radii)}")
    return radii[key]


@api.get("/figures/analysis/{analysis_id}/fit", summary="L's coefficients and R^2 per radius")
def analysis_fit(analysis_id: Id, db: DbDep) -> Figure:
    return figures.to_json(figures.model_fit(_analysis_result(db, analysis_id)["radii"]))


@api.get("/figures/analysis/{analysis_id}/counts", summary="Fig. 5: the analysis's visit counts for a radius")
def analysis_counts(analysis_id: Id, db: DbDep, radius: Annotated[float | None, Query(ge=0)] = None) -> Figure:
    return figures.to_json(figures.visit_counts(_radius(_analysis_result(db, analysis_id), radius)))


def _maze_doc(m: maze_mod.Maze) -> dict[str, Any]:
    return {
        "name": m.name,
        "rows": m.rows,
        "cols": m.cols,
        "layout": list(m.grid),
        "start": list(m.start),
        "goal": list(m.goal),
        "beacons": m.agent_space.to_list(),
    }


@api.get("/figures/analysis/{analysis_id}/values", summary="The value V that L predicts over a shipped maze")
def analysis_values(
    analysis_id: Id,
    db: DbDep,
    radius: Annotated[float | None, Query(ge=0)] = None,
    maze: Annotated[str, Query(max_length=64, pattern=NO_NUL)] = "fig3",
    scale: Annotated[float, Query(ge=-1e6, le=1e6)] = 1.0,
    offset: Annotated[float, Query(ge=-1e6, le=1e6)] = 0.0,
) -> Figure:
    a = _radius(_analysis_result(db, analysis_id), radius)
    if maze not in maze_mod.SHIPPED:
        raise ApiError(404, "not_found", f"no shipped maze {maze!r}; expected one of {', '.join(maze_mod.SHIPPED)}")
    m = maze_mod.load(maze)
    model = LinearValueModel(np.asarray(a["coefficients"], dtype=float), float(a["r2"]))
    values = maze_values(m, model, ValueScale(scale=scale, offset=offset))
    fig = figures.maze_value_map(
        _maze_doc(m),
        values.tolist(),
        f"V from L (r = {a['radius']:g}) over {maze}, scaled to [{offset:g}, {offset + scale:g}]",
    )
    return _meta(figures.to_json(fig), maze=maze, radius=a["radius"])


# --- runs ---------------------------------------------------------------------------------------------------


def _run_row(db: DbDep, run_id: str) -> Run:
    return get_or_404(db, Run, run_id, "run")


def _run_results(db: DbDep, run_id: str) -> dict[str, Any]:
    row = _run_row(db, run_id)
    if row.result is None:
        raise ApiError(404, "no_results", "the run has no results yet")
    return row.result


def _names(results: dict[str, Any], wanted: list[str] | None) -> list[str]:
    names = [c["name"] for c in results["conditions"]]
    return names if not wanted else [n for n in wanted if n in names]


def _condition(results: dict[str, Any], condition: str | None) -> str:
    names = [c["name"] for c in results["conditions"]]
    if not names:
        raise ApiError(404, "no_results", "the run has no finished condition yet")
    if condition is None:
        return names[-1]
    if condition not in names:
        raise ApiError(404, "not_found", f"the run has no condition {condition[:80]!r}")
    return condition


Name = Annotated[str, StringConstraints(pattern=NO_NUL, max_length=200)]
Conditions = Annotated[list[Name] | None, Query(alias="condition", max_length=20)]
What = Literal["return", "steps"]


@api.get("/dashboard/runs/{run_id}/summary", summary="A run's conditions in a few numbers, for the live views")
def run_summary(run_id: Id, db: DbDep) -> dict[str, Any]:
    row = _run_row(db, run_id)
    results = row.result
    if results is None:
        return {"id": row.id, "name": row.name, "has_results": False, "partial": False, "conditions": []}
    optimal = results["maze"]["optimal_return"]
    conditions = []
    for c in results["conditions"]:
        m = c["mean_return"]
        conditions.append(
            {
                "name": c["name"],
                "kind": c["kind"],
                "demos": c["demos"],
                "radius": c["radius"],
                "runs": c["runs"],
                "episodes": len(m),
                "first": m[0] if m else None,
                "last": m[-1] if m else None,
                "total_return": c["total_return"]["mean"],
                "settle_episode": c["settle_episode"],
                "greedy_optimal": sum(1 for g in c["greedy_return"] if g is not None and g == optimal),
                "better": len((c.get("vs_none") or {}).get("better", [])),
                "worse": len((c.get("vs_none") or {}).get("worse", [])),
                "has_initial_value": c.get("initial_value") is not None,
            }
        )
    maze = {k: results["maze"][k] for k in ("name", "rows", "cols", "optimal_return", "layout")}
    return {
        "id": row.id,
        "name": row.name,
        "has_results": True,
        "partial": bool(results.get("partial")),
        "conditions": conditions,
        "maze": maze,
        "config": results["config"],
        "demonstrations": {k: v for k, v in results["demonstrations"].items() if k != "episode_ids"},
        "analyses": results["analyses"],
        "timing": results["timing"],
    }


@api.get("/figures/run/{run_id}/curves", summary="Figs. 6/7: learning curves (or steps) per condition")
def run_curves(run_id: Id, db: DbDep, conditions: Conditions = None, log: bool = True, what: What = "return") -> Figure:
    results = _run_results(db, run_id)
    title = "Steps per episode" if what == "steps" else "Learning curves"
    fig = figures.learning_curves(results, _names(results, conditions), title, log=log, what=what)
    return _meta(
        figures.to_json(fig),
        partial=bool(results.get("partial")),
        conditions=[c["name"] for c in results["conditions"]],
    )


@api.get("/figures/run/{run_id}/policy", summary="Fig. 3: the greedy policy of a condition as arrows")
def run_policy(
    run_id: Id, db: DbDep, condition: Annotated[str | None, Query(max_length=200, pattern=NO_NUL)] = None
) -> Figure:
    results = _run_results(db, run_id)
    return figures.to_json(figures.maze_policy(results, _condition(results, condition)))


@api.get("/figures/run/{run_id}/values", summary="A condition's learnt max Q, or the V it started from")
def run_values(
    run_id: Id,
    db: DbDep,
    condition: Annotated[str | None, Query(max_length=200, pattern=NO_NUL)] = None,
    which: Literal["state_value", "initial_value"] = "state_value",
) -> Figure:
    results = _run_results(db, run_id)
    name = _condition(results, condition)
    cond = next(c for c in results["conditions"] if c["name"] == name)
    values = cond.get(which)
    label = "transferred V" if which == "initial_value" else "max_a Q after learning"
    if values is None:
        raise ApiError(404, "no_values", f"condition {name!r} starts from no transferred V")
    fig = figures.maze_value_map(results["maze"], values, f"{label} ({name})")
    return figures.to_json(fig)


@api.get("/figures/compare", summary="Two or more runs' learning curves overlaid")
def compare(
    db: DbDep,
    runs: Annotated[list[Name], Query(alias="run", min_length=1, max_length=8)],
    conditions: Conditions = None,
    log: bool = True,
    what: What = "return",
) -> Figure:
    picked = []
    for run_id in dict.fromkeys(runs):
        row = _run_row(db, run_id)
        if row.result is None:
            raise ApiError(404, "no_results", f"run {run_id!r} has no results yet")
        picked.append((html.escape(row.name or row.id), row.result))
    names = list(dict.fromkeys(n for _, r in picked for n in _names(r, conditions)))
    fig = figures.compare_curves(picked, names, log=log, what=what)
    return _meta(figures.to_json(fig), runs=[r for r in dict.fromkeys(runs)], conditions=names)
