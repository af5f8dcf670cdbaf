"""What the demonstrations and games routes answer, as pydantic models (the OpenAPI schema of each body)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from demoshape.server.api.types import Number, Source

Quality = Literal["good", "ok", "poor"]
"""A label's quality: ``demoshape.storage.models.QUALITIES`` (a test keeps the two equal)."""
QualityFilter = Literal["good", "ok", "poor", "none"]


class LabelState(BaseModel):
    """An episode's effective label (``docs/curation.md``): its own where set, else its game's."""

    excluded: bool
    quality: str | None = Field(description="good, ok, poor or null")
    reason: str
    source: str | None = Field(description="which label decided: episode, game, or null (none)")


class DemonstrationSummary(BaseModel):
    """A stored episode without its trajectory."""

    episode_id: str = Field(description="<game_id>:<index>")
    game_id: str
    episode_index: int
    player: str
    source: Source
    success: bool
    complete: bool
    length: int
    start_tick: int
    window_middle: float
    created_at: str | None = Field(description="ISO 8601")
    label: LabelState | None = Field(None, description="researchers only; null for a session token")


class DemonstrationPage(BaseModel):
    total: int = Field(description="episodes matching the filters")
    limit: int
    offset: int
    items: list[DemonstrationSummary]


class DemonstrationOut(DemonstrationSummary):
    """One episode with its game's seed and physics and its per-tick arrays (``docs/formats.md``)."""

    seed: int
    physics: dict[str, Number]
    trajectory: dict[str, list[Number]]


class Imported(BaseModel):
    imported: int = Field(description="demonstrations stored")
    games: int


class Deleted(BaseModel):
    deleted: str = Field(description="the episode id")


class GameOut(BaseModel):
    """A game's seed, physics, input log and how it ended."""

    game_id: str
    session_id: str | None
    source: Source
    seed: int
    physics: dict[str, Number]
    flap_ticks: list[int]
    n_ticks: int
    status: str
    end_reason: str | None
    episodes: int
    started_at: str | None = Field(description="ISO 8601")
    ended_at: str | None = Field(description="ISO 8601")
    meta: dict[str, Any] | None = Field(
        None, description="How it was played (protocol v2: window, late flaps, rewinds, the client's counts)"
    )
