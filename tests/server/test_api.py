"""The REST API: demonstrations, export/import, access, limits, and the shape of every error."""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import dumps, from_game, loads
from tests.support.live import LiveServer


@pytest.fixture(scope="module")
def filled(server: LiveServer) -> Iterator[LiveServer]:
    """The module's server with two imported demonstrator games (players ann and bob)."""
    text = dumps(
        from_game(play(11, 12, max_ticks=3000), "game-ann", "ann", "human")
        + from_game(play(15, 16, max_ticks=3000), "game-bob", "bob", "bot")
    )
    with server.client() as c:
        r = c.post("/api/demonstrations/import", content=text, headers=server.researcher())
        assert r.status_code == 201, r.text
    yield server


def _is_error(body: dict[str, object], code: str) -> None:
    assert set(body) == {"error"}
    err = body["error"]
    assert isinstance(err, dict) and err["code"] == code
    assert isinstance(err["message"], str) and err["message"]


def test_health_openapi_docs_and_web(server: LiveServer) -> None:
    with server.client() as c:
        h = c.get("/api/health").json()
        assert h["status"] == "ok" and h["database"] == "sqlite"
        assert "/api/sessions" in c.get("/openapi.json").json()["paths"]
        assert c.get("/docs").status_code == 200
        assert "demoshape" in c.get("/").text


def test_list_filter_paginate(filled: LiveServer) -> None:
    with filled.client() as c:
        everything = c.get("/api/demonstrations", params={"limit": 500}, headers=filled.researcher()).json()
        ann = c.get("/api/demonstrations", params={"player": "ann", "limit": 500}, headers=filled.researcher()).json()
        bots = c.get(
            "/api/demonstrations", params={"source": "bot", "success": "true"}, headers=filled.researcher()
        ).json()
        assert ann["total"] > 0 and all(i["player"] == "ann" for i in ann["items"])
        assert bots["total"] > 0 and all(i["source"] == "bot" and i["success"] for i in bots["items"])
        page = c.get("/api/demonstrations", params={"limit": 2, "offset": 1}, headers=filled.researcher()).json()
        assert [i["episode_id"] for i in page["items"]] == [i["episode_id"] for i in everything["items"][1:3]]
        long = c.get("/api/demonstrations", params={"min_length": 81}, headers=filled.researcher()).json()
        assert long["total"] == sum(i["length"] >= 81 for i in everything["items"])
        future = c.get(
            "/api/demonstrations", params={"since": "2999-01-01T00:00:00"}, headers=filled.researcher()
        ).json()
        assert future["total"] == 0
        bad = c.get("/api/demonstrations", params={"limit": 0}, headers=filled.researcher())
        assert bad.status_code == 422
        _is_error(bad.json(), "invalid_request")


def test_one_demonstration_with_its_trajectory(filled: LiveServer) -> None:
    game = play(11, 12, max_ticks=3000)
    with filled.client() as c:
        d = c.get("/api/demonstrations/game-ann:1", headers=filled.researcher()).json()
        assert d["trajectory"]["y"] == game.episodes[1].y and d["seed"] == 11
        missing = c.get("/api/demonstrations/game-ann:999", headers=filled.researcher())
        assert missing.status_code == 404
        _is_error(missing.json(), "not_found")
        _is_error(c.get("/api/demonstrations/garbage", headers=filled.researcher()).json(), "not_found")


def test_export_jsonl_round_trips_and_npz(filled: LiveServer) -> None:
    with filled.client() as c:
        text = c.get("/api/demonstrations/export.jsonl", params={"player": "ann"}, headers=filled.researcher()).text
        demos = loads(text)
        want = from_game(play(11, 12, max_ticks=3000), "game-ann", "ann", "human")
        assert dumps(demos) == dumps(want)
        raw = c.get("/api/demonstrations/export.npz", params={"player": "ann"}, headers=filled.researcher()).content
        npz = np.load(io.BytesIO(raw))
        assert list(npz["episode_id"]) == [d.episode_id for d in want]
        off = npz["offsets"]
        assert np.array_equal(npz["y"][off[1] : off[2]], want[1].arrays["y"])


def test_import_with_a_bad_line_stores_nothing(filled: LiveServer) -> None:
    good = dumps(from_game(play(21, 22, max_ticks=3000), "game-new", "carl", "human")).splitlines()
    bad = json.loads(good[1])
    bad["flap"][3] = 2
    lines = [good[0], json.dumps(bad), *good[2:]]
    with filled.client() as c:
        before = c.get("/api/stats").json()["episodes"]
        r = c.post("/api/demonstrations/import", content="\n".join(lines), headers=filled.researcher())
        assert r.status_code == 422
        _is_error(r.json(), "invalid_demonstrations")
        assert r.json()["error"]["line"] == 2 and r.json()["error"]["field"] == "flap"
        r = c.post("/api/demonstrations/import", content="{oops\n", headers=filled.researcher())
        assert r.status_code == 422 and r.json()["error"]["line"] == 1
        assert c.get("/api/stats").json()["episodes"] == before
        assert c.get("/api/games/game-new", headers=filled.researcher()).status_code == 404
        clash = good[0].replace("game-new", "game-ann")
        again = c.post("/api/demonstrations/import", content=clash, headers=filled.researcher())
        assert again.status_code == 409
        _is_error(again.json(), "conflict")


def test_researcher_actions_need_the_token(filled: LiveServer) -> None:
    with filled.client() as c:
        r = c.delete("/api/demonstrations/game-bob:0")
        assert r.status_code == 401
        _is_error(r.json(), "missing_token")
        r = c.delete("/api/demonstrations/game-bob:0", headers={"Authorization": "Bearer wrong"})
        assert r.status_code == 403
        _is_error(r.json(), "invalid_token")
        player = filled.session("sneaky")
        as_player = {"Authorization": f"Bearer {player['token']}"}
        r = c.post("/api/demonstrations/import", content="{}", headers=as_player)
        assert r.status_code == 403
        r = c.delete("/api/demonstrations/game-bob:0", headers=filled.researcher())
        assert r.status_code == 200 and r.json() == {"deleted": "game-bob:0"}
        assert c.get("/api/demonstrations/game-bob:0", headers=filled.researcher()).status_code == 404


def test_stats(filled: LiveServer) -> None:
    with filled.client() as c:
        s = c.get("/api/stats").json()
        assert s["episodes"] >= 1 and 0 <= s["success_rate"] <= 1
        assert set(s["by_source"]) <= {"human", "bot"}


@pytest.mark.parametrize(
    ("method", "path", "body", "status", "code"),
    [
        ("POST", "/api/sessions", "not json", 422, "invalid_request"),
        ("POST", "/api/sessions", {"player": ""}, 422, "invalid_request"),
        ("POST", "/api/sessions", {"player": "   "}, 422, "invalid_request"),
        ("POST", "/api/sessions", {"player": "x", "source": "robot"}, 422, "invalid_request"),
        ("POST", "/api/sessions", {"player": "x" * 65}, 422, "invalid_request"),
        ("GET", "/api/nowhere", None, 404, "not_found"),
        ("PUT", "/api/stats", None, 405, "method_not_allowed"),
        ("GET", "/api/demonstrations?success=maybe", None, 422, "invalid_request"),
        ("GET", "/api/demonstrations?since=yesterday", None, 422, "invalid_request"),
    ],
)
def test_errors_are_json_with_a_code(
    server: LiveServer, method: str, path: str, body: object, status: int, code: str
) -> None:
    with server.client() as c:
        kwargs = {"content": body} if isinstance(body, str) else {"json": body} if body is not None else {}
        headers = {"content-type": "application/json", **server.researcher()}  # people's data needs the token
        r = c.request(method, path, headers=headers, **kwargs)
        assert r.status_code == status, r.text
        _is_error(r.json(), code)


def test_sessions_per_address_are_limited(tmp_path: Path) -> None:
    live = LiveServer(tmp_path, env={"DEMOSHAPE_SESSIONS_PER_MINUTE": "3"}).start()
    try:
        with live.client() as c:
            codes = [c.post("/api/sessions", json={"player": "p"}).status_code for _ in range(5)]
            assert codes == [201, 201, 201, 429, 429]
            r = c.post("/api/sessions", json={"player": "p"})
            _is_error(r.json(), "rate_limited")
            assert int(r.headers["retry-after"]) > 0
    finally:
        live.stop()


def test_generated_researcher_token_is_stored_and_printed_once(tmp_path: Path) -> None:
    live = LiveServer(tmp_path, env={"DEMOSHAPE_RESEARCHER_TOKEN": ""})
    live.env.pop("DEMOSHAPE_RESEARCHER_TOKEN")
    for _ in range(2):
        live.start()
        live.stop()
    token = (tmp_path / "researcher_token").read_text().strip()
    log = (tmp_path / "server.log").read_text()
    assert log.count(token) == 1
    live.start()
    try:
        with live.client() as c:
            r = c.delete("/api/demonstrations/x:0", headers={"Authorization": f"Bearer {token}"})
            assert r.status_code == 404
    finally:
        live.stop()
