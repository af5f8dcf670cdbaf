"""The small lists the dashboard pages fill their controls and live views with: players, mazes, a run's summary."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter
from pydantic import BaseModel

from demoshape.core import maze as maze_mod
from demoshape.server.api.deps import DbDep
from demoshape.server.api.types import Id, Number, Source
from demoshape.server.dashboard.stored import run_row
from demoshape.storage import data

router = APIRouter()


class PlayerCount(BaseModel):
    player: str
    source: Source
    episodes: int
    successful: int


class PlayersOut(BaseModel):
    items: list[PlayerCount]


class ShippedMaze(BaseModel):
    name: str
    rows: int
    cols: int
    optimal_return: float
    layout: str
    """The layout as ASCII text, one line per row."""


class MazesOut(BaseModel):
    items: list[ShippedMaze]


class ConditionSummary(BaseModel):
    name: str
    kind: str
    demos: int | None
    radius: Number | None
    runs: int
    episodes: int
    first: Number | None
    """Mean return of the first episode."""
    last: Number | None
    total_return: Number | None
    settle_episode: int | None
    greedy_optimal: int
    """Runs whose greedy policy reaches the optimal return."""
    better: int
    """Episodes where the condition beats ``none`` significantly."""
    worse: int
    has_initial_value: bool


class MazeBrief(BaseModel):
    name: str
    rows: int
    cols: int
    optimal_return: Number
    layout: list[str]


class RunSummary(BaseModel):
    """Without results only ``id``, ``name``, ``has_results``, ``partial`` and ``conditions`` are present."""

    id: str
    name: str
    has_results: bool
    partial: bool
    conditions: list[ConditionSummary]
    maze: MazeBrief | None = None
    config: dict[str, Any] | None = None
    demonstrations: dict[str, Any] | None = None
    analyses: list[dict[str, Any]] | None = None
    timing: dict[str, Any] | None = None
    scorecard: dict[str, Any] | None = None
    """The results document's scorecard without its per-episode p-values (``episodes`` holds the counts of
    significant episodes per correction instead); absent for a document written before it existed."""


def scorecard_brief(card: dict[str, Any]) -> dict[str, Any]:
    """The scorecard for a table: each comparison's per-episode p arrays replaced by how many episodes are
    significantly better and worse, raw and after each correction."""
    against = {}
    for base, part in card["against"].items():
        rows = []
        for r in part["conditions"]:
            counts = {
                k: {side: len(v[side]) for side in ("better", "worse")} for k, v in r["episodes"]["significant"].items()
            }
            rows.append({**{k: v for k, v in r.items() if k != "episodes"}, "episodes": counts})
        against[base] = {**part, "conditions": rows}
    return {**card, "against": against}


@router.get(
    "/dashboard/players", response_model=PlayersOut, summary="Players with their episode counts (for the filters)"
)
def players(db: DbDep) -> dict[str, Any]:
    return {"items": data.player_counts(db)}


@router.get("/dashboard/mazes", response_model=MazesOut, summary="The shipped maze layouts")
def mazes() -> dict[str, Any]:
    items = []
    for name in maze_mod.SHIPPED:
        m = maze_mod.load(name)
        items.append(
            {"name": name, "rows": m.rows, "cols": m.cols, "optimal_return": m.optimal_return(), "layout": m.to_text()}
        )
    return {"items": items}


@router.get(
    "/dashboard/runs/{run_id}/summary",
    response_model=RunSummary,
    response_model_exclude_unset=True,
    summary="A run's conditions in a few numbers, for the live views",
)
def run_summary(run_id: Id, db: DbDep) -> dict[str, Any]:
    row = run_row(db, run_id)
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
        **({"scorecard": scorecard_brief(results["scorecard"])} if results.get("scorecard") else {}),
    }
