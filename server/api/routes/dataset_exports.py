"""Dataset downloads that need the ``gym`` extra: the selected demonstrations as a zipped Minari dataset.

Included before the demonstrations router, whose ``/demonstrations/{episode_id}`` would otherwise take the path.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, Query
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import FileResponse
from sqlalchemy.orm import Session
from starlette.background import BackgroundTask

from demoshape.server.api.deps import DbDep, Researcher
from demoshape.server.api.routes.demonstrations import FilterDep, refuse_empty
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data

router = APIRouter(tags=["demonstrations"])

DATASET_ID = Annotated[
    str,
    Query(
        pattern=r"^([A-Za-z0-9_-]{2,}/){0,3}[A-Za-z0-9_-]+-v\d{1,6}$",
        max_length=200,
        description="Minari dataset id, (namespace/)name-vN",
    ),
]


@router.get(
    "/demonstrations/export.minari",
    response_class=FileResponse,
    dependencies=[Researcher],
    responses={
        200: {
            "content": {"application/zip": {"schema": {"type": "string", "format": "binary"}}},
            "description": "a Minari dataset folder, zipped",
        },
        **responses(401, 403, 404, 409, 422, 501),
    },
)
async def export_minari(
    db: DbDep, f: FilterDep, dataset_id: DATASET_ID = "demoshape/FlappyBeacon/demonstrations-v0"
) -> FileResponse:
    """The games of the matching demonstrations as a Minari dataset of ``demoshape/FlappyBeacon-v0`` episodes
    (docs/gymnasium-minari.md), zipped: unzip into ``MINARI_DATASETS_PATH`` and ``minari.load_dataset(dataset_id)``.
    404 ``no_demonstrations`` when the filter matches nothing, 409 ``not_exportable`` for a game that cannot be
    one environment episode (stored in part, other physics), 501 ``extra_missing`` without the ``gym`` extra.
    Researcher only: a dataset holds every player's play, and building one replays every game."""
    refuse_empty(db, f)
    return await run_in_threadpool(_export, db, f, dataset_id)


def _export(db: Session, f: data.DemoFilter, dataset_id: str) -> FileResponse:
    try:
        from demoshape.datasets import minari_format
    except ImportError as exc:
        raise ApiError(
            501,
            "extra_missing",
            f"the Minari export needs the gym extra (pip install 'demoshape[gym]'): {exc}",
        ) from None
    work = Path(tempfile.mkdtemp(prefix="demoshape-minari-"))
    try:
        try:
            minari_format.export_minari(db, f, work / "datasets", dataset_id=dataset_id)
        except minari_format.DatasetError as exc:
            raise ApiError(409, "not_exportable", str(exc), **exc.details) from None
        archive = minari_format.zip_dataset(work / "datasets", work / "dataset")
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    name = dataset_id.replace("/", "_") + ".zip"
    return FileResponse(
        archive,
        media_type="application/zip",
        filename=name,
        background=BackgroundTask(shutil.rmtree, work, ignore_errors=True),
    )
