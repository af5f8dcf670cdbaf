"""Sessions, health, and the exact error bodies of the REST API, in this process."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from tests.api.conftest import AUTH, TICK_RATE, TestClient, error, new_session, open_client


def test_a_session_is_created_with_its_token_and_play_path(client: TestClient) -> None:
    r = client.post("/api/sessions", json={"player": "  ann  "})
    assert r.status_code == 201
    body = r.json()
    sid = body["session_id"]
    assert len(sid) == 32 and set(sid) <= set("0123456789abcdef")
    assert isinstance(body["token"], str) and len(body["token"]) >= 40
    assert body == {
        "session_id": sid,
        "token": body["token"],
        "player": "ann",  # stripped
        "source": "human",
        "play_path": f"/api/play?v=2&session={sid}&token=<token>",
        "tick_rate": TICK_RATE,
    }
    bot = new_session(client, "the-bot", "bot")
    assert (bot["player"], bot["source"]) == ("the-bot", "bot")
    assert bot["token"] != body["token"]


def test_health_and_stats(client: TestClient) -> None:
    h = client.get("/api/health").json()
    assert {k: h[k] for k in ("status", "database", "tick_rate", "writes_failed")} == {
        "status": "ok",
        "database": "sqlite",
        "tick_rate": TICK_RATE,
        "writes_failed": 0,
    }
    assert set(h["tick_ms"]) == {"p50", "p99", "max"}
    stats = client.get("/api/stats").json()
    assert set(stats) == {
        "players",
        "sessions",
        "games",
        "episodes",
        "successful_episodes",
        "success_rate",
        "by_source",
    }
    assert client.get("/api/health").headers["x-content-type-options"] == "nosniff"


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("not json", "body.0: JSON decode error"),
        ({}, "body.player: Field required"),
        ({"player": ""}, "body.player: String should have at least 1 character"),
        ({"player": "   "}, "body.player: the name is blank"),
        ({"player": "x" * 65}, "body.player: String should have at most 64 characters"),
        ({"player": "x", "source": "robot"}, "body.source: Input should be 'human' or 'bot'"),
    ],
)
def test_a_bad_session_request_is_422_with_the_field_named(client: TestClient, body: Any, message: str) -> None:
    kwargs: dict[str, Any] = {"content": body} if isinstance(body, str) else {"json": body}
    r = client.post("/api/sessions", headers={"content-type": "application/json"}, **kwargs)
    assert (r.status_code, r.json()) == (422, error("invalid_request", message))


@pytest.mark.parametrize(
    ("method", "path", "status", "body"),
    [
        ("GET", "/api/nowhere", 404, error("not_found", "Not Found")),
        ("PUT", "/api/stats", 405, error("method_not_allowed", "Method Not Allowed")),
        (
            "GET",
            "/api/demonstrations/garbage",
            404,
            error("not_found", "no demonstration 'garbage' (ids look like <game_id>:<index>)"),
        ),
        ("GET", "/api/demonstrations/nogame:1", 404, error("not_found", "no demonstration 'nogame:1'")),
        ("GET", "/api/games/nogame", 404, error("not_found", "no game 'nogame'")),
        (
            "GET",
            "/api/demonstrations?limit=0",
            422,
            error("invalid_request", "query.limit: Input should be greater than or equal to 1"),
        ),
        (
            "GET",
            "/api/demonstrations?success=maybe",
            422,
            error("invalid_request", "query.success: Input should be a valid boolean, unable to interpret input"),
        ),
        (
            "GET",
            "/api/demonstrations?since=yesterday",
            422,
            error(
                "invalid_request",
                "query.since: Value error, expected an ISO 8601 date or date-time, e.g. 2026-01-31T12:00:00Z",
            ),
        ),
        (
            "GET",
            "/api/demonstrations?sucess=true",
            422,
            error(
                "unknown_parameter",
                "unknown query parameter 'sucess'; this operation takes excluded, game_id, include_excluded, limit, "
                "min_length, offset, player, quality, session, since, source, study, success, until",
            ),
        ),
        (
            "GET",
            "/api/demonstrations?player=a%00b",
            422,
            error("invalid_request", "NUL characters are not allowed in paths or queries"),
        ),
    ],
)
def test_errors_are_json_with_a_code(client: TestClient, method: str, path: str, status: int, body: Any) -> None:
    r = client.request(method, path, headers=AUTH)  # the demonstrations and games need a token (people's data)
    assert (r.status_code, r.json()) == (status, body)
    assert r.headers["content-type"] == "application/json"
    assert r.headers["x-content-type-options"] == "nosniff"


def test_a_405_names_the_allowed_methods(client: TestClient) -> None:
    r = client.put("/api/stats")
    assert r.status_code == 405 and r.headers["allow"] == "GET"


MISSING = error("missing_token", "this action needs Authorization: Bearer <researcher token>")
WRONG = error("invalid_token", "the bearer token is not the researcher token")


@pytest.mark.parametrize(
    ("method", "path"),
    [
        ("DELETE", "/api/demonstrations/nogame:0"),
        ("POST", "/api/demonstrations/import"),
        ("GET", "/api/jobs"),
        ("POST", "/api/runs"),
        ("POST", "/api/analyses"),
        ("GET", "/api/runs/x"),
    ],
)
def test_researcher_actions_need_the_researcher_token(client: TestClient, method: str, path: str) -> None:
    r = client.request(method, path)
    assert (r.status_code, r.json(), r.headers["www-authenticate"]) == (401, MISSING, "Bearer")
    r = client.request(method, path, headers={"Authorization": "Bearer wrong"})
    assert (r.status_code, r.json()) == (403, WRONG)
    player = new_session(client, "sneaky")
    r = client.request(method, path, headers={"Authorization": f"Bearer {player['token']}"})
    assert (r.status_code, r.json()) == (403, WRONG)
    r = client.request(method, path, headers={"Authorization": AUTH["Authorization"].replace("Bearer", "Basic")})
    assert (r.status_code, r.json()) == (403, WRONG)


def test_sessions_per_address_are_limited(tmp_path: Path) -> None:
    with open_client(tmp_path, sessions_per_minute=3) as c:
        codes = [c.post("/api/sessions", json={"player": "p"}).status_code for _ in range(5)]
        assert codes == [201, 201, 201, 429, 429]
        r = c.post("/api/sessions", json={"player": "p"})
        assert r.json() == error("rate_limited", "at most 3 new sessions per minute from one address")
        assert 0 < int(r.headers["retry-after"]) <= 61


def test_the_game_page_and_the_dashboards_are_served(client: TestClient) -> None:
    page = client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "demoshape" in page.text
    assert client.get("/dashboard/").status_code == 200
    assert "/api/sessions" in client.get("/openapi.json").json()["paths"]
    r = client.get("/__init__.py", follow_redirects=False)
    assert r.status_code != 200


def test_package_files_are_not_pages(client: TestClient) -> None:
    r = client.get("/__init__.py")
    assert r.status_code == 404 and r.json() == error("not_found", "Not Found")
