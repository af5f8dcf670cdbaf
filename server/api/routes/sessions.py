"""``POST /api/sessions``: a player's session and the token that opens its play sockets."""

from __future__ import annotations

import secrets
import time
import unicodedata
import uuid
from collections import defaultdict, deque

from fastapi import APIRouter, Request
from pydantic import BaseModel, Field, field_validator

from demoshape.server.api.deps import DbDep, HubDep, SettingsDep
from demoshape.server.api.types import Source
from demoshape.server.errors import ApiError, responses
from demoshape.server.play import SessionInfo, hash_token
from demoshape.server.settings import Settings
from demoshape.storage import data

router = APIRouter(tags=["sessions"])


class SessionIn(BaseModel):
    player: str = Field(
        min_length=1,
        max_length=64,
        pattern=r"^[^\x00-\x1f\x7f-\x9f]*$",
        description="The name the player typed (no control characters)",
    )
    source: Source = Field("human", description="bot for the scripted demonstrator")

    @field_validator("player")
    @classmethod
    def _printable(cls, value: str) -> str:
        if any(unicodedata.category(c) == "Cs" for c in value):  # a lone surrogate: no database can store it
            raise ValueError("the name may not hold unpaired surrogates")
        return value


class SessionOut(BaseModel):
    session_id: str
    token: str = Field(description="Opens /api/play?v=2&session=<id>&token=<token>; shown only once")
    player: str
    source: str
    play_path: str
    tick_rate: float


class _RateLimiter:
    """At most ``limit`` events per address in any 60-second window."""

    def __init__(self) -> None:
        self._seen: dict[str, deque[float]] = defaultdict(deque)

    def allow(self, address: str, limit: int) -> float | None:
        now = time.monotonic()
        q = self._seen[address]
        while q and now - q[0] >= 60.0:
            q.popleft()
        if len(q) >= limit:
            return 60.0 - (now - q[0])
        q.append(now)
        return None


def limit_new_sessions(request: Request, settings: Settings) -> str:
    """``DEMOSHAPE_SESSIONS_PER_MINUTE`` per client address, for every route that makes a play session: 429 with
    ``Retry-After`` beyond it; the address otherwise."""
    address = request.client.host if request.client else "unknown"
    wait = request.app.state.session_limiter.allow(address, settings.sessions_per_minute)
    if wait is not None:
        raise ApiError(
            429,
            "rate_limited",
            f"at most {settings.sessions_per_minute} new sessions per minute from one address",
            headers={"Retry-After": str(int(wait) + 1)},
        )
    return address


@router.post("/sessions", status_code=201, response_model=SessionOut, responses=responses(400, 422, 429))
def create_session(body: SessionIn, request: Request, db: DbDep, hub: HubDep, settings: SettingsDep) -> SessionOut:
    address = limit_new_sessions(request, settings)
    name = body.player.strip()
    if not name:
        raise ApiError(422, "invalid_request", "body.player: the name is blank")
    token = secrets.token_urlsafe(32)
    session_id = uuid.uuid4().hex
    h = hash_token(token)
    row = data.create_session(
        db, session_id=session_id, player_name=name, source=body.source, token_hash=h, client_address=address
    )
    # the token is known only to this response, which is sent after the commit: nothing can use it sooner
    hub.remember(SessionInfo(id=session_id, player_id=row.player_id, player=name, source=body.source, token_hash=h))
    return SessionOut(
        session_id=session_id,
        token=token,
        player=name,
        source=body.source,
        play_path=f"/api/play?v=2&session={session_id}&token=<token>",
        tick_rate=settings.tick_rate,
    )


def new_limiter() -> _RateLimiter:
    return _RateLimiter()
