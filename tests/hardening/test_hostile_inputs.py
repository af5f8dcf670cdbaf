"""Hand-picked hostile inputs for every string the API takes, on both backends: never a 5xx.

Schemathesis draws at random; these are the inputs that broke the server before (NUL characters, which
PostgreSQL cannot store, deep JSON, numbers past 64 bits), tried on every parameter."""

from __future__ import annotations

import json

import httpx
import pytest

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import dumps, from_game
from tests.support.live import LiveServer

HOSTILE = [
    "%00",
    "a%00b",
    "%ED%A0%80",
    "%F0%9F%90%A6" * 50,
    "x" * 5000,
    "%27%3B--",
    "..%2F..%2Fetc%2Fpasswd",
    "1e999",
    "99999999999999999999999999",
    "-1",
    "%3Cscript%3E",
]
QUERY = ["player", "success", "source", "since", "until", "min_length", "game_id", "study", "limit", "offset"]
LISTS = ["/api/demonstrations", "/api/demonstrations/export.jsonl", "/api/demonstrations/export.npz"]


def _ok(r: httpx.Response, what: str) -> None:
    assert r.status_code < 500, f"{what}: {r.status_code} {r.text[:300]}"
    if r.status_code >= 400:
        assert set(r.json()) == {"error"}, what


def test_hostile_query_values_and_paths(live: LiveServer) -> None:
    tried = 0
    with live.client() as c:
        for value in HOSTILE:
            for path in LISTS:
                for name in QUERY:
                    _ok(c.get(f"{path}?{name}={value}"), f"{path}?{name}={value}")
                    tried += 1
            for path in (
                f"/api/games/{value}",
                f"/api/demonstrations/{value}",
                f"/api/demonstrations/{value}:1",
                f"/api/demonstrations/game-ann:{value}",
            ):
                _ok(c.get(path), path)
                _ok(c.delete(path, headers=live.researcher()), "DELETE " + path)
                tried += 2
    assert tried == len(HOSTILE) * (len(LISTS) * len(QUERY) + 8)


@pytest.mark.parametrize(
    "body",
    [
        '{"player": "a\\u0000b"}',
        '{"player": "\\ud800"}',
        '{"player": "\\u0007bell"}',
        '{"player": "   "}',
        '{"player": 12}',
        '{"player": "x", "source": "robot"}',
        "[" * 100_000,
        '{"player": ' * 5000 + '"x"' + "}" * 5000,
        '{"player": "x", "n": 1' + "0" * 5000 + "}",
        "\xff\xfe",
        "",
    ],
)
def test_hostile_session_bodies(live: LiveServer, body: str) -> None:
    with live.client() as c:
        r = c.post(
            "/api/sessions", content=body.encode("utf-8", "surrogatepass"), headers={"Content-Type": "application/json"}
        )
        _ok(r, body[:40])
        assert r.status_code in (400, 422), r.text


def test_hostile_imports(live: LiveServer) -> None:
    base = json.loads(dumps(from_game(play(3, 4, max_ticks=200), "g", "p", "human")).splitlines()[0])
    bodies = []
    for field, value in [
        ("player", "a\x00b"),
        ("game_id", "g\x00"),
        ("player", "x" * 70),
        ("seed", 2**70),
        ("seed", -(2**70)),
        ("episode_index", 10**30),
        ("physics", {"gravity": 1e309}),
        ("physics", []),
        ("success", "yes"),
        ("game_id", ""),
    ]:
        bodies.append(json.dumps({**base, field: value}))
    bodies += ["[" * 50_000, '{"a":' * 3000 + "1" + "}" * 3000, "\x00\x01", "null", "[]", "{}"]
    with live.client() as c:
        for body in bodies:
            r = c.post(
                "/api/demonstrations/import", content=body.encode("utf-8", "surrogatepass"), headers=live.researcher()
            )
            _ok(r, body[:60])
            assert r.status_code == 422, (body[:60], r.text)


def test_hostile_study_links_and_joins(live: LiveServer) -> None:
    """Every string a study participant sends: the slug of the link, the panel ids, the participant token."""
    body = {
        "slug": "hostile",
        "name": "hostile",
        "consent_text": "text",
        "rule": {"min_successes": 1},
        "completion": {"code": "C"},
    }
    with live.client() as c:
        r = c.post("/api/studies", json=body, headers=live.researcher())
        assert r.status_code in (201, 409), r.text  # 409: the module's other test run made it already
        for value in HOSTILE:
            for path in (f"/study/{value}", f"/api/studies/{value}/public", f"/api/studies/{value}"):
                r = c.get(path, headers=live.researcher())
                assert r.status_code < 500, (path, r.status_code)
            for field in ("participant", "study", "session"):
                text = httpx.QueryParams({"v": value}).get("v") or value
                join = {"panel": {field: text}, "consent_version": 1}
                _ok(c.post("/api/studies/hostile/participants", json=join), f"join {field}={value}")
            _ok(c.post(f"/api/studies/{value}/participants", json={"consent_version": 1}), f"join {value}")
            _ok(c.get("/api/studies/hostile/participants/me", headers={"Authorization": f"Bearer {value}"}), "me")
        for raw in ('{"panel": {"participant": "a\\u0000b"}, "consent_version": 1}', '{"consent_version": 1e999}'):
            _ok(
                c.post("/api/studies/hostile/participants", content=raw, headers={"Content-Type": "application/json"}),
                raw,
            )
