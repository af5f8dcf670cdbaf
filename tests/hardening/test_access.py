"""The access review, as tests: researcher operations, player tokens, the socket's Origin, token hygiene in
comparisons and logs, player text in JSON, and CORS."""

from __future__ import annotations

import asyncio
import inspect
import os
import subprocess
import sys
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import httpx
import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed

from demoshape.server.api import deps
from demoshape.server.app import create_app
from demoshape.server.play import origin_allowed
from demoshape.server.settings import Settings
from demoshape.tools.devserver import free_port, wait_healthy
from tests.support.live import FAST, LiveServer, recv_json, recv_type

OPENAPI = create_app(Settings()).openapi()
RESEARCHER_OPS = [
    (method.upper(), path)
    for path, item in OPENAPI["paths"].items()
    for method, op in item.items()
    if op.get("security")
]
"""Every operation the schema marks as needing the researcher token."""


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = LiveServer(tmp_path_factory.mktemp("access")).start()
    yield live
    live.stop()


def _call(
    c: httpx.Client, method: str, path: str, headers: Mapping[str, str] | Mapping[bytes, bytes]
) -> httpx.Response:
    path = path.replace("{episode_id}", "game-x:0").replace("{game_id}", "game-x")
    body = b'{"not": "demonstrations"}\n' if method == "POST" else None
    return c.request(method, path, headers=headers, content=body)


def test_the_schema_marks_the_researcher_operations() -> None:
    assert set(RESEARCHER_OPS) >= {
        ("POST", "/api/demonstrations/import"),
        ("DELETE", "/api/demonstrations/{episode_id}"),
    }


def test_every_researcher_operation_refuses_missing_wrong_and_player_tokens(server: LiveServer) -> None:
    player = server.session("mallory")["token"]
    wrong = [
        {},
        {"Authorization": ""},
        {"Authorization": "Bearer"},
        {"Authorization": f"Bearer {server.token[:-1]}"},
        {"Authorization": f"Bearer {server.token}x"},
        {"Authorization": f"Basic {server.token}"},
        {"Authorization": server.token},
        {"Authorization": f"Bearer {server.token.upper()}"},
        {"Authorization": f"Bearer {player}"},
        {"Authorization": "Bearer \u00e9\u00e9"},
        {"Authorization": f"Bearer  {server.token}-"},
        {"X-Researcher-Token": server.token},
    ]
    with server.client() as c:
        for method, path in RESEARCHER_OPS:
            for headers in wrong:
                r = _call(c, method, path, {k.encode(): v.encode() for k, v in headers.items()})
                assert r.status_code in (401, 403), (method, path, headers, r.status_code)
                assert r.json()["error"]["code"] in ("missing_token", "invalid_token")
            ok = _call(c, method, path, server.researcher())
            assert ok.status_code not in (401, 403), (method, path)


def test_a_player_token_opens_only_its_own_session(server: LiveServer) -> None:
    a, b = server.session("alice"), server.session("bob")

    async def refused(url: str) -> tuple[str, int]:
        async with connect(url, compression=None) as ws:
            msg = await recv_json(ws)
            with pytest.raises(ConnectionClosed) as closed:
                await ws.recv()
            assert closed.value.rcvd is not None
            return msg["error"]["code"], closed.value.rcvd.code

    async def main() -> None:
        base = server.ws_url
        assert await refused(f"{base}?session={a['session_id']}&token={b['token']}") == ("wrong_session", 4403)
        assert await refused(f"{base}?session={b['session_id']}&token={a['token']}") == ("wrong_session", 4403)
        assert await refused(f"{base}?session={a['session_id']}") == ("missing_token", 4401)
        assert await refused(f"{base}?session={a['session_id']}&token={a['session_id']}") == ("invalid_token", 4401)
        assert await refused(f"{base}?token={server.token}") == ("invalid_token", 4401)  # not a player token
        async with connect(server.play_url(a), compression=None) as ws:
            assert (await recv_json(ws))["session_id"] == a["session_id"]

    asyncio.run(main())


async def _origin_result(url: str, origin: str | None) -> str:
    headers = {} if origin is None else {"Origin": origin}
    async with connect(url, compression=None, additional_headers=headers) as ws:
        msg = await recv_json(ws)
        if msg["type"] == "error":
            with pytest.raises(ConnectionClosed) as closed:
                await ws.recv()
            assert closed.value.rcvd is not None and closed.value.rcvd.code == 4403
            return msg["error"]["code"]
        return msg["type"]


def test_the_socket_takes_pages_from_the_same_host_only_by_default(server: LiveServer) -> None:
    url = server.play_url(server.session("origin"))

    async def main() -> None:
        assert await _origin_result(url, None) == "hello"  # not a browser
        assert await _origin_result(url, f"http://127.0.0.1:{server.port}") == "hello"
        for evil in (
            "http://evil.example",
            f"http://127.0.0.1:{server.port + 1}",
            "null",
            f"http://127.0.0.1:{server.port}.evil.example",
            "file://",
        ):
            assert await _origin_result(url, evil) == "forbidden_origin", evil

    asyncio.run(main())


def test_the_socket_origin_list_is_configurable(tmp_path: Path) -> None:
    live = LiveServer(tmp_path, env={"DEMOSHAPE_ALLOWED_ORIGINS": "https://play.example.org, http://lab:8080/"})
    live.start()
    try:
        url = live.play_url(live.session("configured"))

        async def main() -> None:
            assert await _origin_result(url, "https://play.example.org") == "hello"
            assert await _origin_result(url, "http://LAB:8080") == "hello"
            assert await _origin_result(url, f"http://127.0.0.1:{live.port}") == "forbidden_origin"
            assert await _origin_result(url, "https://play.example.org.evil") == "forbidden_origin"

        asyncio.run(main())
    finally:
        live.stop()


def test_origin_rules() -> None:
    assert origin_allowed("http://h:1", "h:1", None)
    assert not origin_allowed("http://h:1", None, None)
    assert origin_allowed("http://anything", "h:1", ["*"])
    assert not origin_allowed("http://h:1", "h:1", ["http://other"])


def test_tokens_are_compared_in_constant_time(monkeypatch: pytest.MonkeyPatch) -> None:
    """The researcher token goes through ``secrets.compare_digest``; player tokens are only ever hashed (SHA-256)
    and looked up by their hash, so no comparison of the secret itself depends on where it differs."""
    calls: list[tuple[bytes, bytes]] = []
    real = deps.secrets.compare_digest

    def spy(a: bytes, b: bytes) -> bool:
        calls.append((a, b))
        return real(a, b)

    monkeypatch.setattr(deps.secrets, "compare_digest", spy)

    from types import SimpleNamespace

    request = SimpleNamespace(
        headers={"authorization": "Bearer guess"},
        app=SimpleNamespace(state=SimpleNamespace(researcher_token="the-real-token")),
    )
    with pytest.raises(Exception, match="researcher token"):
        deps.require_researcher(request)  # type: ignore[arg-type]  # a stand-in with only what it reads
    assert calls == [(b"guess", b"the-real-token")]
    from demoshape.server import play

    assert "compare_digest" not in inspect.getsource(play.Hub.session_for)
    assert "hash_token(token)" in inspect.getsource(play.Hub.session_for)


def test_no_token_ever_reaches_the_logs(tmp_path: Path) -> None:
    """A server at log level debug, hit with right and wrong researcher tokens and player sockets: none of the
    tokens appears in anything it printed."""
    port = free_port()
    token = "researcher-" + os.urandom(12).hex()
    env = {
        **os.environ,
        **FAST,
        "DEMOSHAPE_DATA_DIR": str(tmp_path),
        "DEMOSHAPE_RESEARCHER_TOKEN": token,
        "DEMOSHAPE_LOG_LEVEL": "debug",
    }
    log = tmp_path / "server.log"
    with log.open("wb") as out:
        proc = subprocess.Popen(
            [sys.executable, "-m", "demoshape.cli", "serve", "--port", str(port)],
            env=env,
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    url = f"http://127.0.0.1:{port}"
    secrets_seen: list[str] = [token]
    try:
        wait_healthy(url, proc)
        with httpx.Client(base_url=url, timeout=30) as c:
            s = c.post("/api/sessions", json={"player": "logged"}).json()
            other = c.post("/api/sessions", json={"player": "other"}).json()
            secrets_seen += [s["token"], other["token"]]
            wrong = "wrong-" + os.urandom(12).hex()
            secrets_seen.append(wrong)
            for header in (f"Bearer {wrong}", f"Bearer {token}", f"Bearer {s['token']}", wrong):
                c.delete("/api/demonstrations/g:0", headers={"Authorization": header})
                c.post("/api/demonstrations/import", headers={"Authorization": header}, content=b"{}")
            c.get(f"/api/demonstrations?token={s['token']}")

        async def sockets() -> None:
            ws_base = f"ws://127.0.0.1:{port}/api/play"
            for q in (
                f"session={s['session_id']}&token={s['token']}",
                f"session={s['session_id']}&token={other['token']}",
                f"session={s['session_id']}&token={wrong}",
            ):
                async with connect(f"{ws_base}?{q}", compression=None) as ws:
                    first = await recv_json(ws)
                    if first["type"] == "hello":
                        await ws.send('{"type":"start"}')
                        await recv_type(ws, "state")
                        await ws.send('{"type":"end"}')
                        await recv_type(ws, "over")
                    else:
                        with pytest.raises(ConnectionClosed):
                            await ws.recv()

        asyncio.run(sockets())
    finally:
        proc.terminate()
        proc.wait(30)
    text = log.read_text()
    assert "WebSocket /api/play" in text  # the log level did let the socket lines through
    assert "[redacted]" in text
    for secret in secrets_seen:
        assert secret not in text, "a token reached the log"


def test_player_text_comes_back_as_json_only(server: LiveServer) -> None:
    name = '<script>alert("x")</script><img src=x onerror=alert(1)>'
    s = server.session(name)
    assert s["player"] == name

    async def main() -> dict[str, Any]:
        async with connect(server.play_url(s), compression=None) as ws:
            return await recv_json(ws)

    assert asyncio.run(main())["player"] == name
    with server.client() as c:
        for path in ("/api/stats", "/api/demonstrations?player=" + name, "/api/health", "/api/games/<b>"):
            r = c.get(path)
            assert r.headers["content-type"].startswith("application/json"), path
            assert r.headers["x-content-type-options"] == "nosniff", path


def test_cors_is_closed_unless_configured(server: LiveServer, tmp_path: Path) -> None:
    preflight = {
        "Origin": "https://evil.example",
        "Access-Control-Request-Method": "DELETE",
        "Access-Control-Request-Headers": "authorization",
    }
    with server.client() as c:
        for path in ("/api/demonstrations", "/api/sessions", "/api/demonstrations/g:0"):
            r = c.options(path, headers=preflight)
            assert not any(h.startswith("access-control-") for h in r.headers), (path, r.headers)
            r = c.get("/api/stats", headers={"Origin": "https://evil.example"})
            assert "access-control-allow-origin" not in r.headers
    live = LiveServer(tmp_path, env={"DEMOSHAPE_CORS_ORIGINS": "https://lab.example"}).start()
    try:
        with live.client() as c:
            r = c.options(
                "/api/demonstrations",
                headers={**preflight, "Origin": "https://lab.example", "Access-Control-Request-Method": "GET"},
            )
            assert r.status_code == 200 and r.headers["access-control-allow-origin"] == "https://lab.example"
            r = c.get("/api/stats", headers={"Origin": "https://lab.example"})
            assert r.headers["access-control-allow-origin"] == "https://lab.example"
            r = c.get("/api/stats", headers={"Origin": "https://evil.example"})
            assert "access-control-allow-origin" not in r.headers
    finally:
        live.stop()


# --- studies (issue 12): researcher operations, participant tokens, the bad-input list ----------------------


def _study(c: httpx.Client, server: LiveServer, slug: str, **changes: Any) -> None:
    body = {
        "slug": slug,
        "name": slug,
        "consent_text": "We record your play.",
        "rule": {"min_successes": 1},
        "completion": {"code": "DONE"},
    } | changes
    r = c.post("/api/studies", json=body, headers=server.researcher())
    assert r.status_code == 201, r.text


def _join(c: httpx.Client, slug: str, pid: str | None, version: int = 1) -> httpx.Response:
    panel = {} if pid is None else {"participant": pid}
    return c.post(f"/api/studies/{slug}/participants", json={"panel": panel, "consent_version": version})


def test_study_management_needs_the_researcher_token_and_joining_does_not() -> None:
    managed = {(m, p) for m, p in RESEARCHER_OPS if p.startswith("/api/studies")}
    assert managed == {
        ("POST", "/api/studies"),
        ("GET", "/api/studies"),
        ("GET", "/api/studies/{slug}"),
        ("PATCH", "/api/studies/{slug}"),
        ("POST", "/api/studies/{slug}/consent"),
        ("GET", "/api/studies/{slug}/consent"),
        ("GET", "/api/studies/{slug}/participants"),
    }
    public = {(m.upper(), p) for p, item in OPENAPI["paths"].items() for m in item if p.startswith("/api/studies")}
    assert public - managed == {
        ("GET", "/api/studies/{slug}/public"),
        ("POST", "/api/studies/{slug}/participants"),
        ("GET", "/api/studies/{slug}/participants/me"),
        ("POST", "/api/studies/{slug}/participants/me/session"),
        ("POST", "/api/studies/{slug}/participants/me/complete"),
    }


def test_a_participant_token_opens_only_its_own_participant(server: LiveServer) -> None:
    with server.client() as c:
        _study(c, server, "access-a")
        _study(c, server, "access-b")
        a = _join(c, "access-a", "pidA1234").json()
        b = _join(c, "access-b", "pidB1234").json()
        mine = {"Authorization": f"Bearer {a['token']}"}
        for method, path in sorted(RESEARCHER_OPS):
            r = _call(c, method, path.replace("{slug}", "access-a"), mine)
            assert (r.status_code, r.json()["error"]["code"]) == (403, "invalid_token"), (method, path)
        wrong = [
            {"Authorization": f"Bearer {b['token']}"},  # another study's participant
            {"Authorization": f"Bearer {server.token}"},  # the researcher is no participant
            {"Authorization": f"Bearer {a['session']['token']}"},  # a play token is no participant token
            {"Authorization": f"Basic {a['token']}"},
            {"Authorization": f"Bearer {a['token']}x"},
        ]
        for rest in ("", "/session", "/complete"):
            method = "GET" if rest == "" else "POST"
            url = f"/api/studies/access-a/participants/me{rest}"
            assert c.request(method, url).json()["error"]["code"] == "missing_token"
            for headers in wrong:
                r = c.request(method, url, headers=headers)
                assert (r.status_code, r.json()["error"]["code"]) == (403, "invalid_participant_token"), headers
        forged = c.post("/api/studies/access-a/participants/me/complete", headers=mine)
        assert (forged.status_code, forged.json()["error"]["code"]) == (409, "rule_not_met")
        assert "completion" not in c.get("/api/studies/access-a/public").json()


def test_bad_study_links_get_documented_errors(server: LiveServer) -> None:
    with server.client() as c:
        _study(c, server, "access-cap", participant_cap=1)
        _study(c, server, "access-closed", open=False)
        assert _join(c, "access-cap", "first111").status_code == 201
        assert (
            c.post("/api/studies/access-cap/consent", json={"text": "v2"}, headers=server.researcher()).status_code
            == 201
        )
        cases = [
            ("access-cap", None, 2, 422, "missing_panel_id"),
            ("access-cap", "has space", 2, 422, "invalid_panel_id"),
            ("access-cap", "x" * 65, 2, 422, "invalid_panel_id"),
            ("access-cap", "second22", 1, 409, "consent_not_current"),  # version 1 exists, but is not current
            ("access-cap", "second22", 9, 409, "consent_not_current"),  # version 9 never existed
            ("access-cap", "second22", 2, 409, "study_full"),
            ("access-closed", "third333", 1, 409, "study_closed"),
            ("no-such-study", "fourth44", 1, 404, "not_found"),
        ]
        for slug, pid, version, status, code in cases:
            r = _join(c, slug, pid, version)
            assert (r.status_code, r.json()["error"]["code"]) == (status, code), (slug, pid, version, r.text)
        assert c.get("/study/no-such-study").status_code == 404
        assert c.get("/study/access-closed").status_code == 200  # the page says it is closed
