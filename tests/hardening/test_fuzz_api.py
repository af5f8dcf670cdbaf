"""Schemathesis against the app's own OpenAPI schema, on a live server of each backend.

Every operation is generated from the schema (valid and invalid inputs), once with the researcher token and once
without it. Every response must be documented (status, content type, body schema, ``Allow`` on 405), no
response may be a 5xx, and researcher operations must refuse the request without the token.
"""

from __future__ import annotations

import json
from collections import Counter
from typing import Any

import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.specs.openapi.checks import positive_data_acceptance

from server.app import create_app
from server.settings import Settings
from tests.support.live import LiveServer

EXAMPLES = 60
"""Hypothesis examples per operation and run (12 operations x 2 auth modes x 2 backends)."""

schema = schemathesis.openapi.from_dict(create_app(Settings()).openapi())
CALLS: Counter[str] = Counter()


@schemathesis.serializer("application/x-ndjson")
def _ndjson(_ctx: Any, value: Any) -> bytes:
    return value.encode() if isinstance(value, str) else (json.dumps(value) + "\n").encode()


def _excluded(case: Any) -> list[Any]:
    # Any string is a schema-valid import body, but only valid JSON Lines demonstrations are accepted: the
    # schema cannot say so, so a rejected "valid" body is no failure (a 5xx or a bad response still is).
    return [positive_data_acceptance] if case.path == "/api/demonstrations/import" else []


FUZZ = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))


@schema.parametrize()
@FUZZ
def test_every_operation_with_the_researcher_token(case: Any, live: LiveServer) -> None:
    CALLS["with token"] += 1
    case.call_and_validate(base_url=live.url, headers=live.researcher(), excluded_checks=_excluded(case),
                           timeout=30)


@schema.parametrize()
@FUZZ
def test_every_operation_without_a_token(case: Any, live: LiveServer) -> None:
    CALLS["without token"] += 1
    headers = {k: v for k, v in (case.headers or {}).items() if k.lower() != "authorization"}
    case.headers = headers
    response = case.call_and_validate(base_url=live.url, excluded_checks=_excluded(case), timeout=30)
    if case.operation.definition.raw.get("security") and response.status_code < 400:
        raise AssertionError(f"{case.method} {case.path} answered {response.status_code} without a token")


def test_the_fuzzers_ran() -> None:
    """Runs after the fuzz tests of this module (pytest keeps file order): both modes generated cases."""
    print(f"schemathesis calls: {dict(CALLS)}")
    assert CALLS["with token"] > 0 and CALLS["without token"] > 0
