"""Demonstrations (stored episodes): list, one with its trajectory, export, import, delete; and games."""

from __future__ import annotations

import io
from collections.abc import Iterator
from datetime import datetime
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends, Path, Query, Request, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import StreamingResponse
from pydantic import BeforeValidator
from sqlalchemy.orm import Session

from demoshape.core.demos_format import Demonstration, DemosFormatError, dumps, iter_lines, loads
from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.routes.demonstration_models import (
    Deleted,
    DemonstrationOut,
    DemonstrationPage,
    DemonstrationSummary,
    GameOut,
    Imported,
)
from demoshape.server.api.types import MAX_INT, MAX_PAGE, NO_NUL, Offset, Source, Text
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data
from demoshape.storage.models import EpisodeRecord, GameRecord

router = APIRouter(tags=["demonstrations"])

MAX_ID_LENGTH = 64
EpisodeId = Annotated[str, Path(pattern=NO_NUL, description="<game_id>:<index>")]
GameId = Annotated[str, Path(pattern=NO_NUL)]


def _iso(value: object) -> object:
    """Dates only as ISO 8601 text (pydantic alone would also take a number as a Unix time)."""
    if isinstance(value, str):
        try:
            return datetime.fromisoformat(value)
        except ValueError:
            raise ValueError("expected an ISO 8601 date or date-time, e.g. 2026-01-31T12:00:00Z") from None
    return value


IsoDate = Annotated[datetime | None, BeforeValidator(_iso), Query(description="ISO 8601 date or date-time")]


def _filter(
    player: Text = None,
    success: bool | None = None,
    source: Source | None = None,
    since: IsoDate = None,
    until: IsoDate = None,
    min_length: Annotated[int | None, Query(ge=0, le=MAX_INT)] = None,
    game_id: Text = None,
) -> data.DemoFilter:
    return data.DemoFilter(
        player=player,
        success=success,
        source=source,
        since=since,
        until=until,
        min_length=min_length,
        game_id=game_id,
    )


FilterDep = Annotated[data.DemoFilter, Depends(_filter)]


def _summary(e: EpisodeRecord, g: GameRecord, player: str) -> dict[str, Any]:
    return {
        "episode_id": data.episode_id(g.id, e.index),
        "game_id": g.id,
        "episode_index": e.index,
        "player": player,
        "source": g.source,
        "success": e.success,
        "complete": e.complete,
        "length": e.length,
        "start_tick": e.start_tick,
        "window_middle": e.window_middle,
        "created_at": _iso_text(e.created_at),
    }


def _iso_text(value: datetime | None) -> str | None:
    return value.isoformat() if value else None


def _parse_id(episode_id: str) -> tuple[str, int]:
    parts = data.split_episode_id(episode_id)
    if parts is None:
        raise ApiError(404, "not_found", f"no demonstration {episode_id!r} (ids look like <game_id>:<index>)")
    return parts


@router.get("/demonstrations", response_model=DemonstrationPage, responses=responses(422))
def list_demonstrations(
    db: DbDep,
    f: FilterDep,
    limit: Annotated[int, Query(ge=1, le=MAX_PAGE)] = 50,
    offset: Offset = 0,
) -> DemonstrationPage:
    """Stored episodes matching the filters, oldest first, one page at a time."""
    total = data.count_demonstrations(db, f)
    rows = data.list_demonstrations(db, f, limit=limit, offset=offset)
    items = [DemonstrationSummary.model_validate(_summary(*r)) for r in rows]
    return DemonstrationPage(total=total, limit=limit, offset=offset, items=items)


@router.get(
    "/demonstrations/export.jsonl",
    response_class=StreamingResponse,
    responses={200: {"content": {"application/x-ndjson": {}}, "description": "JSON Lines"}, **responses(422)},
)
def export_jsonl(request: Request, f: FilterDep) -> StreamingResponse:
    """The matching episodes in the demonstrations JSON Lines format (``docs/formats.md``)."""
    sessions = request.app.state.sessions

    def lines() -> Iterator[bytes]:
        with sessions.begin() as db:  # the stream outlives the request's own transaction
            batch: list[Demonstration] = []
            for d in data.iter_demonstrations(db, f):
                batch.append(d)
                if len(batch) >= 200:
                    yield dumps(batch).encode()
                    batch = []
            if batch:
                yield dumps(batch).encode()

    return StreamingResponse(
        lines(),
        media_type="application/x-ndjson",
        headers={"Content-Disposition": 'attachment; filename="demonstrations.jsonl"'},
    )


@router.get(
    "/demonstrations/export.npz",
    response_class=Response,
    responses={200: {"content": {"application/octet-stream": {}}, "description": "NumPy .npz"}, **responses(422)},
)
def export_npz(db: DbDep, f: FilterDep) -> Response:
    """The matching episodes as one NumPy ``.npz``: concatenated per-tick arrays and per-episode columns."""
    demos = list(data.iter_demonstrations(db, f))
    offsets = np.zeros(len(demos) + 1, dtype=np.int64)
    offsets[1:] = np.cumsum([d.length for d in demos])
    arrays: dict[str, Any] = {"offsets": offsets}  # savez_compressed(**arrays) is typed for its keyword flags
    for name in TRAJECTORY_FIELDS:
        dtype = np.int64 if name in data.INT_FIELDS else np.float64
        parts = [d.arrays[name] for d in demos]
        arrays[name] = np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype=dtype)
    arrays["episode_id"] = np.array([d.episode_id for d in demos], dtype=str)
    arrays["game_id"] = np.array([d.game_id for d in demos], dtype=str)
    arrays["player"] = np.array([d.player for d in demos], dtype=str)
    arrays["source"] = np.array([d.source for d in demos], dtype=str)
    arrays["success"] = np.array([d.success for d in demos], dtype=bool)
    arrays["complete"] = np.array([d.complete for d in demos], dtype=bool)
    arrays["episode_index"] = np.array([d.episode_index for d in demos], dtype=np.int64)
    arrays["seed"] = np.array([d.seed for d in demos], dtype=np.int64)
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    return Response(
        buf.getvalue(),
        media_type="application/octet-stream",
        headers={"Content-Disposition": 'attachment; filename="demonstrations.npz"'},
    )


@router.post(
    "/demonstrations/import",
    status_code=201,
    response_model=Imported,
    dependencies=[Researcher],
    responses=responses(401, 403, 409, 413, 422),
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {"application/x-ndjson": {"schema": {"type": "string"}}},
            "description": "demonstrations JSON Lines (docs/formats.md)",
        }
    },
)
async def import_jsonl(request: Request, db: DbDep) -> Imported:
    """Demonstrations JSON Lines in the body. The whole file is validated first: a bad line gets a 422 naming
    the line and field, and nothing of the file is stored."""
    limit = request.app.state.settings.max_import_bytes
    size = int(request.headers.get("content-length") or 0)
    if size > limit:
        raise ApiError(413, "too_large", f"imports are at most {limit} bytes")
    body = await request.body()
    if len(body) > limit:
        raise ApiError(413, "too_large", f"imports are at most {limit} bytes")
    return await run_in_threadpool(_import, db, body)


def _import(db: Session, body: bytes) -> Imported:
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ApiError(
            422, "invalid_demonstrations", f"the body is not UTF-8 ({exc.reason})", line=None, field=None
        ) from None
    try:
        demos = loads(text)
    except DemosFormatError as exc:
        raise ApiError(422, "invalid_demonstrations", str(exc), line=exc.line, field=exc.field) from None
    if not demos:
        raise ApiError(422, "invalid_demonstrations", "the file holds no demonstrations", line=None, field=None)
    _check_consistent(text, demos)
    taken = data.existing_game_ids(db, {d.game_id for d in demos})
    if taken:
        raise ApiError(409, "conflict", f"games already stored: {sorted(taken)[:5]}", game_ids=sorted(taken))
    n = data.import_demonstrations(db, demos)
    return Imported(imported=n, games=len({d.game_id for d in demos}))


def _check_consistent(text: str, demos: list[Demonstration]) -> None:
    """What one line cannot show: ids too long, duplicate episodes, a game's seed or physics changing."""
    numbers = [n for n, _ in iter_lines(text)]
    games: dict[str, Demonstration] = {}
    seen: set[tuple[str, int]] = set()
    for line, d in zip(numbers, demos, strict=True):
        if len(d.game_id) > MAX_ID_LENGTH or not d.game_id or "\x00" in d.game_id:
            raise ApiError(
                422,
                "invalid_demonstrations",
                f"line {line}, field 'game_id': 1 to {MAX_ID_LENGTH} characters, no NUL",
                line=line,
                field="game_id",
            )
        if len(d.player) > 64 or not d.player or "\x00" in d.player:
            raise ApiError(
                422,
                "invalid_demonstrations",
                f"line {line}, field 'player': 1 to 64 characters, no NUL",
                line=line,
                field="player",
            )
        for field, value in (("seed", d.seed), ("episode_index", d.episode_index)):
            if not -(2**63) <= value < 2**63:
                raise ApiError(
                    422,
                    "invalid_demonstrations",
                    f"line {line}, field {field!r}: outside the 64-bit integers the database stores",
                    line=line,
                    field=field,
                )
        key = (d.game_id, d.episode_index)
        if key in seen:
            raise ApiError(
                422,
                "invalid_demonstrations",
                f"line {line}, field 'episode_index': episode {d.episode_index} of game {d.game_id!r} appears twice",
                line=line,
                field="episode_index",
            )
        seen.add(key)
        first = games.setdefault(d.game_id, d)
        for field in ("seed", "physics", "source", "player"):
            if getattr(first, field) != getattr(d, field):
                raise ApiError(
                    422,
                    "invalid_demonstrations",
                    f"line {line}, field {field!r}: differs from an earlier line of game {d.game_id!r}",
                    line=line,
                    field=field,
                )


@router.get("/demonstrations/{episode_id}", response_model=DemonstrationOut, responses=responses(404))
def get_demonstration(episode_id: EpisodeId, db: DbDep) -> DemonstrationOut:
    """One episode with its game's seed and physics and its per-tick trajectory."""
    game_id, index = _parse_id(episode_id)
    row = data.get_demonstration(db, game_id, index)
    if row is None:
        raise ApiError(404, "not_found", f"no demonstration {episode_id!r}")
    e, g, player = row
    return DemonstrationOut.model_validate(
        _summary(e, g, player)
        | {
            "seed": g.seed,
            "physics": g.physics,
            "trajectory": {name: values.tolist() for name, values in data.arrays_of(e).items()},
        }
    )


@router.delete(
    "/demonstrations/{episode_id}",
    response_model=Deleted,
    dependencies=[Researcher],
    responses=responses(401, 403, 404),
)
def delete_demonstration(episode_id: EpisodeId, db: DbDep) -> Deleted:
    """Removes one stored episode (researcher only)."""
    game_id, index = _parse_id(episode_id)
    if not data.delete_demonstration(db, game_id, index):
        raise ApiError(404, "not_found", f"no demonstration {episode_id!r}")
    return Deleted(deleted=episode_id)


@router.get("/games/{game_id}", response_model=GameOut, responses=responses(404))
def get_game(game_id: GameId, db: DbDep) -> GameOut:
    """A game's seed, physics, input log and how it ended."""
    g = get_or_404(db, GameRecord, game_id, "game", shown=None)
    return GameOut.model_validate(
        {
            "game_id": g.id,
            "session_id": g.session_id,
            "source": g.source,
            "seed": g.seed,
            "physics": g.physics,
            "flap_ticks": g.flap_ticks,
            "n_ticks": g.n_ticks,
            "status": g.status,
            "end_reason": g.end_reason,
            "episodes": len(g.episodes),
            "started_at": _iso_text(g.started_at),
            "ended_at": _iso_text(g.ended_at),
            "meta": g.meta,
        }
    )
