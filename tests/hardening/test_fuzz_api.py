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
from jsonschema import Draft202012Validator
from schemathesis.core.parameters import ParameterLocation
from schemathesis.specs.openapi.checks import negative_data_rejection, positive_data_acceptance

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


STATEFUL = {"/api/demonstrations/import", "/api/analyses", "/api/runs"}
"""Operations whose acceptance the schema cannot express: any string is a schema-valid import body or maze
layout, but only valid demonstrations or layouts are accepted; an analysis needs stored demonstrations to match
its filter, a run an analysis with enough of them. A rejected "valid" request there is no failure (a 5xx or an
undocumented response still is)."""


def _query_is_valid(case: Any) -> bool:
    """Whether the query schemathesis will send is valid after all: its component flags overestimate negation
    (a location is marked negative when the engine tried to negate it and fell back to a valid value)."""
    declared = {p["name"]: p for p in case.operation.definition.raw.get("parameters", []) if p["in"] == "query"}
    sent = {k: v for k, v in (case.query or {}).items() if v is not None}
    if not set(sent) <= set(declared) or any(p.get("required") and n not in sent for n, p in declared.items()):
        return False
    return all(Draft202012Validator(declared[k].get("schema", {})).is_valid(v) for k, v in sent.items())


def _excluded(case: Any, with_token: bool = False) -> list[Any]:
    out = [positive_data_acceptance] if case.path in STATEFUL else []
    if with_token and case.meta is not None:
        # a case made invalid only in its headers (a missing or wrong Authorization) is made valid again by the
        # token this test sends: its acceptance is right; the run without the token checks those cases
        negative = {loc for loc, info in case.meta.components.items() if info.mode.is_negative}
        if ParameterLocation.QUERY in negative and _query_is_valid(case):
            negative.discard(ParameterLocation.QUERY)
        if negative and negative <= {ParameterLocation.HEADER}:
            out.append(negative_data_rejection)
    return out


FUZZ = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))


@schema.parametrize()
@FUZZ
def test_every_operation_with_the_researcher_token(case: Any, live: LiveServer) -> None:
    CALLS["with token"] += 1
    case.call_and_validate(base_url=live.url, headers=live.researcher(), excluded_checks=_excluded(case, True),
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
