"""``GET /api/demonstrations/export.parquet``: the Parquet dataset (``docs/formats.md``) as one zip, streamed.

The dataset is written to a temporary folder in batches (memory stays flat whatever the selection's size), zipped
there without recompression (Parquet files are already compressed), streamed from disk and removed afterwards.
Declared before the demonstrations router so that ``{episode_id}`` does not claim the path.
"""

from __future__ import annotations

import importlib.util
import shutil
import tempfile
import zipfile
from pathlib import Path

from fastapi import APIRouter
from fastapi.responses import FileResponse
from starlette.background import BackgroundTask

from demoshape.server.api.deps import DbDep, Researcher
from demoshape.server.api.routes.demonstrations import FilterDep
from demoshape.server.errors import ApiError, responses
from demoshape.storage import data

router = APIRouter(tags=["demonstrations"])

BATCH = 500
"""Episodes per read and per row group."""


@router.get(
    "/demonstrations/export.parquet",
    response_class=FileResponse,
    dependencies=[Researcher],
    responses={
        200: {
            "content": {"application/zip": {"schema": {"type": "string", "format": "binary"}}},
            "description": "the Parquet dataset's folder, zipped",
        },
        **responses(401, 403, 404, 422, 501),
    },
)
def export_parquet(db: DbDep, f: FilterDep) -> FileResponse:
    """The matching episodes as a LeRobot-v3-style Parquet dataset (``meta/info.json``, ``meta/episodes/``,
    ``data/``), zipped. 404 ``no_demonstrations`` when the filter matches nothing (as the other exports);
    501 ``extra_missing`` when the server was installed without pyarrow (``pip install 'demoshape[parquet]'``)."""
    if importlib.util.find_spec("pyarrow") is None:
        raise ApiError(
            501, "extra_missing", "the Parquet export needs the parquet extra (pip install 'demoshape[parquet]')"
        )
    from demoshape.datasets import parquet_format

    if data.count_demonstrations(db, f) == 0:
        raise ApiError(404, "no_demonstrations", "the filter matches no demonstration: nothing to export")
    tmp = Path(tempfile.mkdtemp(prefix="demoshape-parquet-"))
    try:
        folder = tmp / "demonstrations"
        parquet_format.write_parquet(
            folder, data.iter_episode_batches(db, f, BATCH), filter_used=parquet_format.filter_document(f)
        )
        archive = tmp / "demonstrations-parquet.zip"
        with zipfile.ZipFile(archive, "w", compression=zipfile.ZIP_STORED) as z:
            for path in sorted(p for p in folder.rglob("*") if p.is_file()):
                z.write(path, path.relative_to(tmp).as_posix())
        shutil.rmtree(folder)
    except parquet_format.EmptySelection:  # deleted between the count and the read
        shutil.rmtree(tmp, ignore_errors=True)
        raise ApiError(404, "no_demonstrations", "the filter matches no demonstration: nothing to export") from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return FileResponse(
        archive,
        media_type="application/zip",
        filename="demonstrations-parquet.zip",
        background=BackgroundTask(shutil.rmtree, tmp, ignore_errors=True),
    )
