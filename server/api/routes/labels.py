"""Curation: label an episode or a whole game (exclude / include, quality, reason), list labels and the audit log.

Researchers only. ``PUT`` replaces the label (null ``excluded`` or ``quality``: not set, so an episode's falls
back to its game's) and writes one audit entry with the label before and after. ``docs/curation.md``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query
from pydantic import BaseModel, ConfigDict, Field

from demoshape.server.api.access import ActorDep
from demoshape.server.api.deps import DbDep, Researcher
from demoshape.server.api.job_documents import iso
from demoshape.server.api.routes.demonstration_models import Quality
from demoshape.server.api.routes.demonstrations import EpisodeId, GameId
from demoshape.server.api.types import MAX_INT, MAX_PAGE, NO_NUL
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data, labels
from demoshape.storage.models import GAME_LABEL, AuditEntry, Label

router = APIRouter(tags=["curation"], dependencies=[Researcher])
MAX_REASON = 500


class LabelIn(BaseModel):
    model_config = ConfigDict(extra="forbid")

    excluded: bool | None = Field(None, description="true: exclude from new analyses; false: include; null: unset")
    quality: Quality | None = Field(None, description="good, ok or poor; null: unset")
    reason: str = Field("", max_length=MAX_REASON, pattern=NO_NUL, description="free text, shown in the audit log")


class LabelOut(BaseModel):
    target: Literal["episode", "game"]
    game_id: str
    episode_id: str | None = Field(description="<game_id>:<index>; null for a game's label")
    excluded: bool | None
    quality: str | None
    reason: str
    updated_at: str | None
    audit_id: int | None = Field(None, description="the audit entry this change wrote (PUT only)")


class LabelList(BaseModel):
    total: int
    items: list[LabelOut]


class AuditOut(BaseModel):
    id: int
    at: str | None
    actor: str
    action: str
    target: str
    before: dict[str, Any] | None
    after: dict[str, Any] | None


class AuditList(BaseModel):
    total: int
    latest_id: int = Field(description="the newest entry's id (0: none): what an analysis records")
    items: list[AuditOut]


def _label_doc(row: Label, audit_id: int | None = None) -> dict[str, Any]:
    game = row.episode_index == GAME_LABEL
    return {
        "target": "game" if game else "episode",
        "game_id": row.game_id,
        "episode_id": None if game else f"{row.game_id}:{row.episode_index}",
        "excluded": row.excluded,
        "quality": row.quality,
        "reason": row.reason,
        "updated_at": iso(row.updated_at),
        "audit_id": audit_id,
    }


def _audit_doc(row: AuditEntry) -> dict[str, Any]:
    return {
        "id": row.id,
        "at": iso(row.at),
        "actor": row.actor,
        "action": row.action,
        "target": row.target,
        "before": row.before,
        "after": row.after,
    }


@router.put(
    "/episodes/{episode_id}/label",
    response_model=LabelOut,
    responses=responses(400, 401, 403, 404, 422),
    summary="Label one episode (exclude / include, quality, reason); audited",
)
def label_episode(episode_id: EpisodeId, body: LabelIn, db: DbDep, actor: ActorDep) -> Any:
    parts = data.split_episode_id(episode_id)
    if parts is None or not labels.episode_exists(db, *parts):
        raise ApiError(404, "not_found", f"no demonstration {episode_id[:80]!r} (ids look like <game_id>:<index>)")
    game_id, index = parts
    row, entry = labels.set_label(
        db, game_id, index, excluded=body.excluded, quality=body.quality, reason=body.reason, actor=actor
    )
    return _label_doc(row, entry.id)


@router.put(
    "/games/{game_id}/label",
    response_model=LabelOut,
    responses=responses(400, 401, 403, 404, 422),
    summary="Label a whole game: applies to each of its episodes without a label of its own; audited",
)
def label_game(game_id: GameId, body: LabelIn, db: DbDep, actor: ActorDep) -> Any:
    if len(game_id) > 64 or not labels.game_exists(db, game_id):
        raise ApiError(404, "not_found", f"no game {game_id[:80]!r}")
    row, entry = labels.set_label(
        db, game_id, GAME_LABEL, excluded=body.excluded, quality=body.quality, reason=body.reason, actor=actor
    )
    return _label_doc(row, entry.id)


@router.get("/labels", response_model=LabelList, responses=responses(401, 403), summary="Labels, newest first")
def list_labels(
    db: DbDep,
    excluded: bool | None = None,
    limit: Annotated[int, Query(ge=1, le=MAX_PAGE)] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0,
) -> Any:
    total, rows = labels.list_labels(db, excluded=excluded, limit=limit, offset=offset)
    return {"total": total, "items": [_label_doc(r) for r in rows]}


@router.get("/audit", response_model=AuditList, responses=responses(401, 403), summary="The audit log, newest first")
def list_audit(
    db: DbDep,
    action: Literal["label", "withdrawal"] | None = None,
    limit: Annotated[int, Query(ge=1, le=MAX_PAGE)] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0,
) -> Any:
    total, rows = labels.list_audit(db, action=action, limit=limit, offset=offset)
    return {"total": total, "latest_id": labels.latest_audit_id(db), "items": [_audit_doc(r) for r in rows]}
