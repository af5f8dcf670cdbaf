"""Who may read people's data: the researcher, or a player reading their own session.

The demonstrations list, exports, one demonstration and one game hold what players did (and their names), so
they need a token: ``Authorization: Bearer <researcher token>`` reads everything; ``Authorization: Bearer
<session token>`` (the token ``POST /api/sessions`` returned) reads only the episodes and games of that session,
and a list or export must then name it (``?session=<session id>``). Anything else is 401 ``missing_token`` or
403 ``invalid_token`` / ``wrong_session``. The actor of a researcher's change is ``researcher``, or
``researcher:<name>`` with a valid ``X-Demoshape-Actor: <name>`` header.
"""

from __future__ import annotations

import secrets
from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Header, Request
from fastapi.security import HTTPBearer

from demoshape.server.api.deps import DbDep
from demoshape.server.errors import ApiError
from demoshape.server.play import hash_token
from demoshape.storage import data

_researcher_bearer = HTTPBearer(auto_error=False, scheme_name="researcher", description="the researcher token")
_session_bearer = HTTPBearer(
    auto_error=False, scheme_name="session", description="a player's session token: their own session only"
)
"""Only declares the scheme in OpenAPI (either this or the researcher's); :func:`reader` checks the header."""


@dataclass(frozen=True)
class Reader:
    """Who is reading: the researcher (``session_id`` None) or the player of one session."""

    session_id: str | None

    @property
    def researcher(self) -> bool:
        return self.session_id is None

    def check_session(self, asked: str | None) -> None:
        """A player's list or export must name their own session."""
        if self.session_id is not None and asked != self.session_id:
            raise ApiError(
                403,
                "wrong_session",
                "a session token reads only its own session: add session=<its session id>",
            )

    def check_owner(self, owner: str | None) -> None:
        """A player may read a game or episode only of their own session."""
        if self.session_id is not None and owner != self.session_id:
            raise ApiError(403, "wrong_session", "a session token reads only its own session's games and episodes")


def reader(
    request: Request,
    db: DbDep,
    _researcher: Annotated[object, Depends(_researcher_bearer)] = None,
    _session: Annotated[object, Depends(_session_bearer)] = None,
) -> Reader:
    header = request.headers.get("authorization")
    if not header:
        raise ApiError(
            401,
            "missing_token",
            "people's data needs Authorization: Bearer <researcher token> (or a player's session token)",
            headers={"WWW-Authenticate": "Bearer"},
        )
    scheme, _, token = header.partition(" ")
    token = token.strip()
    expected: str = request.app.state.researcher_token
    if scheme.lower() == "bearer" and secrets.compare_digest(token.encode(), expected.encode()):
        return Reader(None)
    if scheme.lower() == "bearer" and token:
        row = data.session_by_token_hash(db, hash_token(token))
        if row is not None:
            return Reader(row.id)
    raise ApiError(403, "invalid_token", "the bearer token is neither the researcher token nor a session token")


ReaderDep = Annotated[Reader, Depends(reader)]

ACTOR = r"^[A-Za-z0-9._@+-][A-Za-z0-9._@+ -]{0,62}$"
"""An ``X-Demoshape-Actor``: 1-63 letters, digits, ``. _ @ + -`` and inner spaces (else 422 ``invalid_request``)."""


def actor(
    x_demoshape_actor: Annotated[
        str | None, Header(max_length=63, pattern=ACTOR, description="who is acting, for the audit log")
    ] = None,
) -> str:
    """``researcher``, or ``researcher:<name>`` from the ``X-Demoshape-Actor`` header."""
    if x_demoshape_actor is None:
        return "researcher"
    return f"researcher:{x_demoshape_actor.strip()}"


ActorDep = Annotated[str, Depends(actor)]
