"""One stored game whole, for the dashboards' episode player: its seed, physics and input log, every stored
episode with its per-tick states and window middle, and the agent space's beacons for its physics.

The player replays the game from seed + flap ticks with ``web/physics.js`` (the tubes from the episodes'
window middles) and compares every state it computes with the stored one; one request gives it all.
"""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter
from pydantic import BaseModel

from demoshape.core.analysis import source_agent_space
from demoshape.core.flappy import Physics
from demoshape.server.api.deps import DbDep, get_or_404
from demoshape.server.api.types import Id, Number, Source
from demoshape.storage import data
from demoshape.storage.models import GameRecord, Player

router = APIRouter()


class ReplayEpisode(BaseModel):
    episode_id: str
    index: int
    success: bool
    complete: bool
    window_middle: Number
    start_tick: int
    length: int
    trajectory: dict[str, list[Number]]
    """t, x, y, v, flap, dx, dy per stored state."""


class ReplayOut(BaseModel):
    game_id: str
    player: str
    source: Source
    seed: int
    physics: dict[str, Number]
    """Every constant (today's default for any the stored game lacks, as replay fills them)."""
    flap_ticks: list[int]
    n_ticks: int
    status: str
    end_reason: str | None
    beacons: list[list[Number]]
    """The source task's five beacons (dx, dy) for this game's physics, as the play socket's ``hello`` sends."""
    distance_unit: Number
    episodes: list[ReplayEpisode]


@router.get(
    "/dashboard/games/{game_id}/replay",
    response_model=ReplayOut,
    summary="A stored game with every episode's states, for the episode player",
)
def replay(game_id: Id, db: DbDep) -> dict[str, Any]:
    g = get_or_404(db, GameRecord, game_id, "game", shown=None)
    player = db.get(Player, g.player_id)
    physics = Physics.from_dict(g.physics)
    space = source_agent_space(physics)
    episodes = sorted(g.episodes, key=lambda e: e.index)
    return {
        "game_id": g.id,
        "player": player.name if player else "",
        "source": g.source,
        "seed": g.seed,
        "physics": physics.to_dict(),
        "flap_ticks": g.flap_ticks,
        "n_ticks": g.n_ticks,
        "status": g.status,
        "end_reason": g.end_reason,
        "beacons": space.to_list(),
        "distance_unit": space.unit,
        "episodes": [
            {
                "episode_id": data.episode_id(g.id, e.index),
                "index": e.index,
                "success": e.success,
                "complete": e.complete,
                "window_middle": e.window_middle,
                "start_tick": e.start_tick,
                "length": e.length,
                "trajectory": {name: values.tolist() for name, values in data.arrays_of(e).items()},
            }
            for e in episodes
        ],
    }
