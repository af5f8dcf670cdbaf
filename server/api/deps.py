"""Typed dependencies shared by the routes, and the lookup-or-404 they all answer unknown ids with.

Transactions are framed in two ways only. A request gets its session from :data:`DbDep`: one transaction that
commits when the route returns (before the response is sent, so a failed commit is an error response, and a
client that got its 201 finds the row) and rolls back when it raises. Work outside a request (the writer
thread, the job worker, a streamed export, start-up) opens ``with maker.begin() as db:`` per unit of work. Data
functions in ``storage`` never commit.
"""

from __future__ import annotations

import secrets
from collections.abc import Iterator
from typing import Annotated, Any, TypeVar

from fastapi import Depends, Request
from fastapi.security import HTTPBearer
from sqlalchemy.orm import Session

from demoshape.server.errors import ApiError
from demoshape.server.play.hub import Hub
from demoshape.server.settings import Settings
from demoshape.storage.db import get_row

M = TypeVar("M")
SHOWN = 40
"""Characters of an unknown id a 404 message repeats by default (job, analysis and run ids are 32 long)."""


def get_db(request: Request) -> Iterator[Session]:
    """The request's transaction: committed when the route returns, rolled back when it raises."""
    with request.app.state.sessions.begin() as db:
        yield db


def get_hub(request: Request) -> Hub:
    return request.app.state.hub


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


_bearer = HTTPBearer(auto_error=False, scheme_name="researcher", description="the researcher token")
"""Only declares the scheme in OpenAPI; :func:`require_researcher` reads and checks the header itself."""


def require_researcher(request: Request, _declared: Annotated[object, Depends(_bearer)] = None) -> None:
    """Researcher actions need ``Authorization: Bearer <token>`` with the server's researcher token."""
    header = request.headers.get("authorization")
    if not header:
        raise ApiError(
            401,
            "missing_token",
            "this action needs Authorization: Bearer <researcher token>",
            headers={"WWW-Authenticate": "Bearer"},
        )
    scheme, _, token = header.partition(" ")
    expected: str = request.app.state.researcher_token
    if scheme.lower() != "bearer" or not secrets.compare_digest(token.strip().encode(), expected.encode()):
        raise ApiError(403, "invalid_token", "the bearer token is not the researcher token")


DbDep = Annotated[Session, Depends(get_db, scope="function")]
"""``scope="function"``: the commit happens before the response is sent, not after."""
HubDep = Annotated[Hub, Depends(get_hub)]
SettingsDep = Annotated[Settings, Depends(get_settings)]
Researcher = Depends(require_researcher)


def get_or_404(db: Session, model: type[M], key: str, what: str, shown: int | None = SHOWN) -> M:
    """The ``model`` row whose primary key is ``key``, or the 404 ``not_found`` error naming ``what`` and the
    first ``shown`` characters of the key (None: all of it)."""
    row = get_row(db, model, key)
    if row is None:
        raise ApiError(404, "not_found", f"no {what} {key[:shown]!r}")
    return row


def _query_names(dependant: Any) -> set[str]:
    names = {p.alias for p in dependant.query_params}
    for sub in dependant.dependencies:
        names |= _query_names(sub)
    return names


def reject_unknown_query(request: Request) -> None:
    """A query parameter the route does not declare is an error, not silently ignored: a misspelt filter
    (``?sucess=true``) would otherwise return everything, and the OpenAPI schema promises no others."""
    route = request.scope.get("route")
    dependant = getattr(route, "dependant", None)
    if dependant is None:
        return
    known = _query_names(dependant)
    unknown = sorted({k for k in request.query_params if k not in known})
    if unknown:
        shown = ", ".join(repr(k[:40]) for k in unknown[:5])
        raise ApiError(
            422,
            "unknown_parameter",
            f"unknown query parameter {shown}; this operation takes {', '.join(sorted(known)) or 'none'}",
        )


StrictQuery = Depends(reject_unknown_query)
