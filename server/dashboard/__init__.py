"""The dashboards' server side: plotly.js from the installed package, and figures as Plotly JSON.

The pages under ``/dashboard/`` (``web/dashboard/``) are static HTML and ES modules; every figure they draw is
built by :mod:`demoshape.presentation.figures` from the stored documents (``figure_routes``) and returned as
``{"data", "layout"}`` for ``Plotly.react``; ``lists`` has the small lists the pages fill their controls with.
Everything under ``/api/figures`` and ``/api/dashboard`` needs the researcher token.
"""

from __future__ import annotations

from fastapi import APIRouter

from demoshape.server.api.deps import Researcher
from demoshape.server.dashboard import figure_routes, lists, replay
from demoshape.server.dashboard.static import router
from demoshape.server.errors import responses

api = APIRouter(prefix="/api", tags=["dashboard"], dependencies=[Researcher], responses=responses(401, 403, 404))
"""Figures and the small lists the dashboard pages need."""
api.include_router(lists.router)
api.include_router(figure_routes.router)
api.include_router(replay.router)

__all__ = ["api", "router"]
