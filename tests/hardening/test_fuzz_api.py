"""Schemathesis against the app's own OpenAPI schema, on a live server of each backend.

Every operation is generated from the schema (valid and invalid inputs), once with the researcher token and once
without it. Every response must be documented (status, content type, body schema, ``Allow`` on 405), no
response may be a 5xx, and researcher operations must refuse the request without the token.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
from collections import Counter
from typing import Any
from urllib.parse import parse_qsl, urlsplit

import schemathesis
from hypothesis import HealthCheck, settings
from jsonschema import Draft202012Validator
from schemathesis.core.parameters import ParameterLocation
from schemathesis.specs.openapi.checks import negative_data_rejection, positive_data_acceptance

from demoshape.server.app import create_app
from demoshape.server.settings import Settings
from tests.support.live import LiveServer

EXAMPLES = 60
"""Hypothesis examples per operation and run (every operation of the schema x 2 auth modes x 2 backends)."""

OPENAPI = create_app(Settings()).openapi()
schema = schemathesis.openapi.from_dict(OPENAPI)
CALLS: Counter[str] = Counter()


@schemathesis.serializer("application/x-ndjson")
def _ndjson(_ctx: Any, value: Any) -> bytes:
    if isinstance(value, bytes):  # the import's body is declared binary (the typed client sends a file)
        return value
    return value.encode() if isinstance(value, str) else (json.dumps(value) + "\n").encode()


STATEFUL = {
    "/api/demonstrations/import",
    "/api/analyses",
    "/api/runs",
    "/api/sweeps",
    "/api/studies",
    "/api/studies/{slug}/participants",
}
"""Operations whose acceptance the schema cannot express: any string is a schema-valid import body or maze
layout, but only valid demonstrations or layouts are accepted; an analysis needs stored demonstrations to match
its filter, a run an analysis with enough of them, a sweep setting names the schema leaves open; a study needs a
rule with at least one part and a completion code or URL (cross-field rules), a join the panel id its study
requires (``missing_panel_id``, ``invalid_panel_id``: docs/studies.md). A rejected
"valid" request there is no failure (a 5xx or an undocumented response still is)."""
STATEFUL |= {"/api/demonstrations/export.parquet"}
"""A Parquet export needs stored demonstrations matching its filter (an empty selection is a 404)."""


def _as_received(text: str) -> list[Any]:
    """What a query string value can mean to the server: the text, or the number or boolean it spells."""
    out: list[Any] = [text]
    if re.fullmatch(r"[+-]?\d+", text):
        out.append(int(text))
    with contextlib.suppress(ValueError):
        out.append(float(text))
    if text.lower() in ("true", "false", "1", "0", "yes", "no", "on", "off"):
        out.append(text.lower() in ("true", "1", "yes", "on"))
    return out


def _sent_query_is_valid(case: Any, url: str) -> bool:
    """Whether the query that went over the wire is valid after all. Schemathesis marks a location negative when
    it tried to negate it, even where the value it sends serialises to a valid one (an empty list as ``player=``,
    an extra property with no name): judge what was sent, not what was meant."""
    declared = {p["name"]: p for p in case.operation.definition.raw.get("parameters", []) if p["in"] == "query"}
    sent = parse_qsl(urlsplit(url).query, keep_blank_values=True)
    names = [k for k, _ in sent]
    if not set(names) <= set(declared) or len(names) != len(set(names)):
        return False
    if any(p.get("required") and n not in names for n, p in declared.items()):
        return False
    return all(
        any(_validator(declared[k].get("schema", {})).is_valid(v) for v in _as_received(text)) for k, text in sent
    )


def _validator(param_schema: dict[str, Any]) -> Draft202012Validator:
    """A validator of one parameter's schema whose ``#/components/...`` references (an enum such as a job status)
    resolve against the app's OpenAPI document."""
    return Draft202012Validator({**param_schema, "components": OPENAPI.get("components", {})})


def _excluded(case: Any, sent_url: str | None = None) -> list[Any]:
    out = [positive_data_acceptance] if case.path in STATEFUL else []
    if sent_url is not None and case.meta is not None:
        # a case made invalid only in its headers (a missing or wrong Authorization) is made valid again by the
        # token this test sends: its acceptance is right; the run without the token checks those cases
        negative = {loc for loc, info in case.meta.components.items() if info.mode.is_negative}
        if ParameterLocation.QUERY in negative and _sent_query_is_valid(case, sent_url):
            negative.discard(ParameterLocation.QUERY)
        if negative and negative <= {ParameterLocation.HEADER}:
            out.append(negative_data_rejection)
    return out


FUZZ = settings(
    max_examples=EXAMPLES,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    derandomize=not os.environ.get("DEMOSHAPE_FUZZ_RANDOM"),
)
"""The same examples on every run (CI must not turn red by chance); ``DEMOSHAPE_FUZZ_RANDOM=1`` explores anew."""


@schema.parametrize()
@FUZZ
def test_every_operation_with_the_researcher_token(case: Any, live: LiveServer) -> None:
    CALLS["with token"] += 1
    response = case.call(base_url=live.url, headers=live.researcher(), timeout=30)
    case.validate_response(response, excluded_checks=_excluded(case, response.request.url), headers=live.researcher())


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
