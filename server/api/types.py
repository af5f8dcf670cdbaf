"""Annotated types the routes share: one definition of an id, a text filter and the bounds they all use.

Path and query parameters are declared with these, so that every operation refuses the same inputs (a NUL,
a number past the database's integers) with the same 422 and shows the same constraints in OpenAPI.
"""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import Path, Query

MAX_INT = 2**31 - 1
"""Largest offset or length a query may name (the database's integers overflow further out)."""
MAX_PAGE = 500
"""Most items one page of a list holds."""

NO_NUL = r"^[^\x00]*$"
"""Text parameters never hold NUL (PostgreSQL cannot store it; see ``server.app._ApiGuard``)."""

Id = Annotated[str, Path(pattern=NO_NUL, max_length=200)]
"""A job's, analysis's or run's id in a path (longer ids are refused; ids over 32 characters are never found)."""
Text = Annotated[str | None, Query(pattern=NO_NUL)]
"""An optional text filter."""
Offset = Annotated[int, Query(ge=0, le=MAX_INT)]
"""Items of a list to skip."""
Source = Literal["human", "bot"]
"""Who played: a person, or the scripted demonstrator."""
Number = int | float
"""A number of a response that is passed through as stored: an int stays an int, a float a float."""
