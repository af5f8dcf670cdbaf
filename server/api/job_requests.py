"""What the job submissions share: ``Idempotency-Key`` handling and their documented responses.

A resubmission with the same ``Idempotency-Key`` returns the first job (200) if it is the same request (its
settings hash to the same digest), else 409.
"""

from __future__ import annotations

import hashlib
import json
from typing import Annotated, Any

from fastapi import Header
from fastapi.responses import JSONResponse
from pydantic import BaseModel
from sqlalchemy.orm import Session

from demoshape.server.api.job_documents import job_document
from demoshape.server.api.job_schemas import JobOut
from demoshape.server.errors import ApiError, responses
from demoshape.storage import jobs

IdempotencyKey = Annotated[str | None, Header(alias="Idempotency-Key", max_length=128)]


def submission_responses(*codes: int) -> dict[int | str, dict[str, Any]]:
    """A submission's responses: 202 + the new job, 200 + an earlier job with the same Idempotency-Key."""
    again = {"model": JobOut, "description": "the job an earlier request with this Idempotency-Key made"}
    return {200: again, **responses(*codes)}


def request_hash(kind: str, body: BaseModel) -> str:
    raw = json.dumps({"kind": kind, **body.model_dump(mode="json")}, sort_keys=True)
    return hashlib.sha256(raw.encode()).hexdigest()


def existing(db: Session, key: str | None, digest: str) -> JSONResponse | None:
    """The job an earlier request with this key made (as a 200 response), None if there is none."""
    if key is None:
        return None
    job = jobs.job_by_key(db, key)
    if job is None:
        return None
    if job.params.get("request_hash") != digest:
        raise ApiError(
            409, "idempotency_conflict", f"Idempotency-Key {key!r} was used for a different request (job {job.id})"
        )
    return JSONResponse(job_document(job), 200)
