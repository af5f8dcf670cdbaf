"""Demonstrations (stored episodes): list, one with its trajectory, export, import, delete; and games.

Over 350 lines since issue 12 added the label filters and who may read (``access``): the import's whole-file
checks (``_check_consistent``) are the part to move out next.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from datetime import datetime
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Path, Query, Request, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import StreamingResponse
from pydantic import BeforeValidator
from sqlalchemy.orm import Session

from demoshape.core.demos_format import Demonstration, DemosFormatError, dumps, iter_lines, loads
from demoshape.core.replay_check import NotReplayable
from demoshape.datasets.npz_format import to_npz
from demoshape.server.api.access import Reader, ReaderDep
from demoshape.server.api.deps import DbDep, Researcher, get_or_404
from demoshape.server.api.routes.demonstration_models import (
    Deleted,
    DemonstrationOut,
    DemonstrationPage,
    DemonstrationSummary,
    GameOut,
    Imported,
    LabelState,
    QualityFilter,
)
from demoshape.server.api.types import MAX_INT, MAX_PAGE, NO_NUL, Offset, Source, Text
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data, labels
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
    study: Annotated[str | None, Query(pattern=NO_NUL, max_length=200, description="a study's slug")] = None,
    session: Annotated[str | None, Query(pattern=NO_NUL, max_length=64, description="a session id")] = None,
    include_excluded: Annotated[bool, Query(description="list the excluded episodes too")] = False,
    excluded: Annotated[bool | None, Query(description="only the excluded (true) or included (false)")] = None,
    quality: Annotated[
        QualityFilter | None, Query(description="only this effective quality; none: without one")
    ] = None,
) -> data.DemoFilter:
    return data.DemoFilter(
        player=player,
        success=success,
        source=source,
        since=since,
        until=until,
        min_length=min_length,
        game_id=game_id,
        study=study,
        session_id=session,
        include_excluded=include_excluded,
        excluded=excluded,
        quality=quality,
    )


FilterDep = Annotated[data.DemoFilter, Depends(_filter)]


def _readable(f: data.DemoFilter, who: Reader) -> data.DemoFilter:
    """A player reads all of their own session's episodes, whatever a researcher labelled them."""
    who.check_session(f.session_id)
    if who.researcher:
        return f
    return dataclasses.replace(f, include_excluded=True, excluded=None, quality=None)


def _label(found: labels.Effective | None) -> LabelState:
    if found is None:
        return LabelState(excluded=False, quality=None, reason="", source=None)
    return LabelState(excluded=found.excluded, quality=found.quality, reason=found.reason, source=found.source)


def refuse_empty(db: Session, f: data.DemoFilter) -> None:
    """An export of nothing is a mistake in the filter: 404 ``no_demonstrations`` rather than an empty file."""
    if data.count_demonstrations(db, f) == 0:
        raise ApiError(404, "no_demonstrations", "the filter matches no demonstration: nothing to export")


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


READ = responses(401, 403, 422)
"""What a read of people's data can answer besides its 200."""


@router.get("/demonstrations", response_model=DemonstrationPage, responses=READ)
def list_demonstrations(
    db: DbDep,
    f: FilterDep,
    who: ReaderDep,
    limit: Annotated[int, Query(ge=1, le=MAX_PAGE)] = 50,
    offset: Offset = 0,
) -> DemonstrationPage:
    """Stored episodes matching the filters, oldest first, one page at a time (excluded ones only with
    ``include_excluded`` or ``excluded=true``). Researcher token, or a session token with ``session=``."""
    f = _readable(f, who)
    total = data.count_demonstrations(db, f)
    rows = data.list_demonstrations(db, f, limit=limit, offset=offset)
    found = labels.effective(db, [(g.id, e.index) for e, g, _ in rows]) if who.researcher else {}
    items = []
    for e, g, name in rows:
        label = _label(found.get((g.id, e.index))) if who.researcher else None
        items.append(DemonstrationSummary.model_validate(_summary(e, g, name) | {"label": label}))
    return DemonstrationPage(total=total, limit=limit, offset=offset, items=items)


@router.get(
    "/demonstrations/export.jsonl",
    response_class=StreamingResponse,
    responses={
        200: {"content": {"application/x-ndjson": {"schema": {"type": "string"}}}, "description": "JSON Lines"},
        **READ,
        **responses(404),
    },
)
def export_jsonl(request: Request, db: DbDep, f: FilterDep, who: ReaderDep) -> StreamingResponse:
    """The matching episodes in the demonstrations JSON Lines format (``docs/formats.md``); the access and
    filters of the list; a filter that matches nothing gets a 404 ``no_demonstrations``."""
    f = _readable(f, who)
    refuse_empty(db, f)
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
    responses={
        200: {
            "content": {"application/octet-stream": {"schema": {"type": "string", "format": "binary"}}},
            "description": "NumPy .npz",
        },
        **READ,
        **responses(404),
    },
)
def export_npz(db: DbDep, f: FilterDep, who: ReaderDep) -> Response:
    """The matching episodes as one NumPy ``.npz``: concatenated per-tick arrays and per-episode columns
    (``physics`` as JSON text among them, so that ``demoshape import --format npz`` can replay each game)."""
    f = _readable(f, who)
    refuse_empty(db, f)
    body = to_npz(list(data.iter_demonstrations(db, f)))
    return Response(
        body,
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
            "content": {"application/x-ndjson": {"schema": {"type": "string", "format": "binary"}}},
            "description": "demonstrations JSON Lines (docs/formats.md)",
        }
    },
)
async def import_jsonl(request: Request, db: DbDep) -> Imported:
    """Demonstrations JSON Lines in the body. The whole file is validated first: a bad line gets a 422 naming
    the line and field, a game that does not replay from its seed, physics and inputs a 422 ``does_not_replay``
    naming the game, episode, step and field; in either case nothing of the file is stored."""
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
    try:
        n = data.import_demonstrations(db, demos)
    except NotReplayable as exc:
        raise ApiError(422, "does_not_replay", str(exc), **exc.divergence.details()) from None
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


@router.get("/demonstrations/{episode_id}", response_model=DemonstrationOut, responses=responses(401, 403, 404))
def get_demonstration(episode_id: EpisodeId, db: DbDep, who: ReaderDep) -> DemonstrationOut:
    """One episode with its game's seed and physics and its per-tick trajectory (a session token: its own)."""
    game_id, index = _parse_id(episode_id)
    row = data.get_demonstration(db, game_id, index)
    if row is None:
        raise ApiError(404, "not_found", f"no demonstration {episode_id!r}")
    e, g, player = row
    who.check_owner(g.session_id)
    label = _label(labels.effective(db, [(g.id, e.index)]).get((g.id, e.index))) if who.researcher else None
    return DemonstrationOut.model_validate(
        _summary(e, g, player)
        | {
            "label": label,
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


@router.get("/games/{game_id}", response_model=GameOut, responses=responses(401, 403, 404))
def get_game(game_id: GameId, db: DbDep, who: ReaderDep) -> GameOut:
    """A game's seed, physics, input log and how it ended (a session token: its own)."""
    g = get_or_404(db, GameRecord, game_id, "game", shown=None)
    who.check_owner(g.session_id)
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
