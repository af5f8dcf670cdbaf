"""``/dashboard/plotly.min.js``: the plotly.js the installed plotly package ships, so the pages need no CDN."""

from __future__ import annotations

from pathlib import Path

import plotly
from fastapi import APIRouter
from fastapi.responses import FileResponse

from demoshape.server.errors import ApiError

PLOTLY_JS = Path(plotly.__file__).resolve().parent / "package_data" / "plotly.min.js"

router = APIRouter()
"""Include it before the static mount at ``/``."""


@router.get("/dashboard/plotly.min.js", include_in_schema=False)
def plotly_js() -> FileResponse:
    if not PLOTLY_JS.is_file():
        raise ApiError(404, "not_found", f"plotly.js is not installed with the plotly package ({PLOTLY_JS})")
    return FileResponse(PLOTLY_JS, media_type="text/javascript", headers={"Cache-Control": "public, max-age=86400"})
