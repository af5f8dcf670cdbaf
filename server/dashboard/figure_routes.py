"""The figure endpoints: each builds one Plotly figure from the stored episodes, analyses or runs."""

from __future__ import annotations

import dataclasses
import html
from datetime import UTC
from typing import Annotated, Any, Literal

import numpy as np
from fastapi import APIRouter, Query
from pydantic import BaseModel, StringConstraints

from demoshape.core import maze as maze_mod
from demoshape.core.analysis import analyze
from demoshape.core.transfer import ValueScale, maze_values
from demoshape.core.value_model import LinearValueModel
from demoshape.presentation import figures, maze_figures
from demoshape.server.api.deps import DbDep
from demoshape.server.api.types import NO_NUL, Id, Source
from demoshape.server.dashboard.stored import (
    analysis_result,
    condition_names,
    pick_condition,
    radius_of,
    run_results,
    run_row,
)
from demoshape.server.errors import ApiError
from demoshape.storage import data

MAX_TRAJECTORIES = 200
MAX_COUNTED = 2000
"""Most successful demonstrations the on-the-fly counts of the demonstrations page use."""

router = APIRouter()

Figure = dict[str, Any]


class FigureOut(BaseModel):
    """A Plotly figure for ``Plotly.react``: traces with their columns as plain lists, and the layout (whose
    ``meta`` holds what the page shows beside it)."""

    data: list[dict[str, Any]]
    layout: dict[str, Any]


def _meta(fig: Figure, **meta: Any) -> Figure:
    fig["layout"]["meta"] = {**(fig["layout"].get("meta") or {}), **meta}
    return fig


# --- overview and demonstrations ----------------------------------------------------------------------------


@router.get("/figures/overview/success", response_model=FigureOut, summary="Success rate of the episodes over time")
def success_over_time(
    db: DbDep, bins: Annotated[int, Query(ge=1, le=200)] = 24, source: Source | None = None
) -> Figure:
    rows = data.episode_outcomes(db, source)
    times = [(t if t.tzinfo else t.replace(tzinfo=UTC)).timestamp() for t, _ in rows]
    return figures.to_json(figures.success_over_time(times, [s for _, s in rows], bins))


def _demo_filter(player: str | None, source: Source | None, success: bool | None) -> data.DemoFilter:
    return data.DemoFilter(player=player or None, source=source, success=success)


@router.get(
    "/figures/demonstrations/trajectories",
    response_model=FigureOut,
    summary="Fig. 4: the latest matching demonstrations",
)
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


@router.get(
    "/figures/demonstrations/counts",
    response_model=FigureOut,
    summary="Fig. 5 computed now over the matching successful episodes",
)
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


@router.get(
    "/figures/analysis/{analysis_id}/fit", response_model=FigureOut, summary="L's coefficients and R^2 per radius"
)
def analysis_fit(analysis_id: Id, db: DbDep) -> Figure:
    return figures.to_json(figures.model_fit(analysis_result(db, analysis_id)["radii"]))


@router.get(
    "/figures/analysis/{analysis_id}/counts",
    response_model=FigureOut,
    summary="Fig. 5: the analysis's visit counts for a radius",
)
def analysis_counts(analysis_id: Id, db: DbDep, radius: Annotated[float | None, Query(ge=0)] = None) -> Figure:
    return figures.to_json(figures.visit_counts(radius_of(analysis_result(db, analysis_id), radius)))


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


@router.get(
    "/figures/analysis/{analysis_id}/values",
    response_model=FigureOut,
    summary="The value V that L predicts over a shipped maze",
)
def analysis_values(
    analysis_id: Id,
    db: DbDep,
    radius: Annotated[float | None, Query(ge=0)] = None,
    maze: Annotated[str, Query(max_length=64, pattern=NO_NUL)] = "fig3",
    scale: Annotated[float, Query(ge=-1e6, le=1e6)] = 1.0,
    offset: Annotated[float, Query(ge=-1e6, le=1e6)] = 0.0,
) -> Figure:
    a = radius_of(analysis_result(db, analysis_id), radius)
    if maze not in maze_mod.SHIPPED:
        raise ApiError(404, "not_found", f"no shipped maze {maze!r}; expected one of {', '.join(maze_mod.SHIPPED)}")
    m = maze_mod.load(maze)
    unit = float(a.get("agent", {}).get("distance_unit", 1.0))  # the maze reads its beacons in L's unit
    if unit != 1.0:
        m = dataclasses.replace(m, agent_space=dataclasses.replace(m.agent_space, unit=unit))
    model = LinearValueModel(np.asarray(a["coefficients"], dtype=float), float(a["r2"]))
    values = maze_values(m, model, ValueScale(scale=scale, offset=offset))
    fig = maze_figures.maze_value_map(
        _maze_doc(m),
        values.tolist(),
        f"V from L (r = {a['radius']:g}) over {maze}, scaled to [{offset:g}, {offset + scale:g}]",
    )
    return _meta(figures.to_json(fig), maze=maze, radius=a["radius"])


# --- runs ---------------------------------------------------------------------------------------------------


Name = Annotated[str, StringConstraints(pattern=NO_NUL, max_length=200)]
Conditions = Annotated[list[Name] | None, Query(alias="condition", max_length=20)]
What = Literal["return", "steps"]


@router.get(
    "/figures/run/{run_id}/curves",
    response_model=FigureOut,
    summary="Figs. 6/7: learning curves (or steps) per condition",
)
def run_curves(run_id: Id, db: DbDep, conditions: Conditions = None, log: bool = True, what: What = "return") -> Figure:
    results = run_results(db, run_id)
    title = "Steps per episode" if what == "steps" else "Learning curves"
    fig = figures.learning_curves(results, condition_names(results, conditions), title, log=log, what=what)
    return _meta(
        figures.to_json(fig),
        partial=bool(results.get("partial")),
        conditions=[c["name"] for c in results["conditions"]],
    )


@router.get(
    "/figures/run/{run_id}/policy",
    response_model=FigureOut,
    summary="Fig. 3: the greedy policy of a condition as arrows",
)
def run_policy(
    run_id: Id, db: DbDep, condition: Annotated[str | None, Query(max_length=200, pattern=NO_NUL)] = None
) -> Figure:
    results = run_results(db, run_id)
    return figures.to_json(maze_figures.maze_policy(results, pick_condition(results, condition)))


@router.get(
    "/figures/run/{run_id}/values",
    response_model=FigureOut,
    summary="A condition's learnt max Q, or the V it started from",
)
def run_values(
    run_id: Id,
    db: DbDep,
    condition: Annotated[str | None, Query(max_length=200, pattern=NO_NUL)] = None,
    which: Literal["state_value", "initial_value"] = "state_value",
) -> Figure:
    results = run_results(db, run_id)
    name = pick_condition(results, condition)
    cond = next(c for c in results["conditions"] if c["name"] == name)
    values = cond.get(which)
    label = "transferred V" if which == "initial_value" else "max_a Q after learning"
    if values is None:
        raise ApiError(404, "no_values", f"condition {name!r} starts from no transferred V")
    fig = maze_figures.maze_value_map(results["maze"], values, f"{label} ({name})")
    return figures.to_json(fig)


@router.get("/figures/compare", response_model=FigureOut, summary="Two or more runs' learning curves overlaid")
def compare(
    db: DbDep,
    runs: Annotated[list[Name], Query(alias="run", min_length=1, max_length=8)],
    conditions: Conditions = None,
    log: bool = True,
    what: What = "return",
) -> Figure:
    picked = []
    for run_id in dict.fromkeys(runs):
        row = run_row(db, run_id)
        if row.result is None:
            raise ApiError(404, "no_results", f"run {run_id!r} has no results yet")
        picked.append((html.escape(row.name or row.id), row.result))
    names = list(dict.fromkeys(n for _, r in picked for n in condition_names(r, conditions)))
    fig = figures.compare_curves(picked, names, log=log, what=what)
    return _meta(figures.to_json(fig), runs=[r for r in dict.fromkeys(runs)], conditions=names)
