"""The play protocol on a real server: each bad input gets its documented error while other games tick."""

from __future__ import annotations

import asyncio
import signal
from collections.abc import Awaitable, Callable, Coroutine
from pathlib import Path
from typing import Any, TypeVar

import pytest
from websockets.asyncio.client import ClientConnection, connect
from websockets.exceptions import ConnectionClosed

from demoshape.core.flappy import Physics, replay
from demoshape.tools.play_client import recv
from tests.support.live import LiveServer, open_game, recv_json, recv_type

T = TypeVar("T")


def run(coro: Coroutine[Any, Any, T]) -> T:
    return asyncio.run(coro)


async def _with_witness(server: LiveServer, action: Callable[[ClientConnection], Awaitable[None]]) -> None:
    """Runs ``action`` on one socket while a second game plays; the second must keep ticking throughout."""
    witness, _ = await open_game(server.play_url(server.session("witness")))
    first = await recv_type(witness, "state")
    sock = await connect(server.play_url(server.session("victim")), compression=None)
    assert (await recv_json(sock))["type"] == "hello"
    await action(sock)
    await sock.close()
    later = await recv_type(witness, "state")
    assert later["t"] > first["t"]
    await witness.send('{"type":"end"}')
    await recv_type(witness, "over")
    await witness.close()


async def _error_code(sock: ClientConnection, raw: str | bytes) -> str:
    await sock.send(raw)
    msg = await recv_type(sock, "error")
    return msg["error"]["code"]


def test_a_game_ticks_stores_episodes_and_replays(server: LiveServer) -> None:
    async def main() -> None:
        session = server.session("alice")
        ws, game = await open_game(server.play_url(session))
        assert game["physics"] == Physics(tick_rate=300.0).to_dict()
        assert game["state"] == {"t": 0, "x": 0.0, "y": 100.0, "v": 0.0}
        states, stored, over = [], [], None
        while over is None:
            msg = await recv_json(ws)
            if msg["type"] == "state":
                states.append(msg)
                # flap whenever below the window's middle and falling: a crude but living player
                if msg["y"] < msg["m"] - 5 and msg["v"] < 0 and "over" not in msg:
                    await ws.send('{"type":"flap"}')
                if msg["t"] >= 400 and "over" not in msg:
                    await ws.send('{"type":"end"}')
            elif msg["type"] == "stored":
                stored.append(msg)
            elif msg["type"] == "over":
                over = msg
        while len(stored) < over["episodes"]:
            stored.append(await recv_type(ws, "stored"))
        await ws.close()
        ts = [s["t"] for s in states]
        assert ts == list(range(1, len(ts) + 1))  # one state per tick, none skipped
        flaps = [s["t"] - 1 for s in states if s["f"]]
        rebuilt = replay(game["seed"], Physics.from_dict(game["physics"]), flaps, n_ticks=ts[-1])
        assert [(s["y"], s["v"]) for s in states] == [
            (y, v) for e in rebuilt.episodes for y, v in zip(e.y[1:], e.v[1:], strict=True)
        ]
        with server.client() as c:
            g = c.get(f"/api/games/{game['game_id']}", headers=server.researcher()).json()
            assert g["flap_ticks"] == flaps and g["episodes"] == over["episodes"]
            r = c.get(f"/api/demonstrations/{stored[0]['episode_id']}", headers=server.researcher()).json()
            assert r["player"] == "alice" and r["source"] == "human"
            assert r["trajectory"]["y"] == rebuilt.episodes[0].y

    run(main())


def test_pause_resume_and_end_stores_the_episode_in_flight_as_incomplete(server: LiveServer) -> None:
    async def main() -> None:
        ws, _ = await open_game(server.play_url(server.session("pauser")))
        await ws.send('{"type":"flap"}')
        await recv_type(ws, "state")
        await ws.send('{"type":"pause"}')
        paused = await recv_type(ws, "paused")
        await asyncio.sleep(0.1)
        assert await _error_code(ws, '{"type":"flap"}') == "paused"
        await ws.send('{"type":"resume"}')
        resumed = await recv_type(ws, "resumed")
        assert resumed["t"] == paused["t"]  # no tick happened while paused
        nxt = await recv_type(ws, "state")
        assert nxt["t"] == paused["t"] + 1
        await ws.send('{"type":"end"}')
        over = await recv_type(ws, "over")
        assert over["reason"] == "ended"
        ack = await recv_type(ws, "stored")
        assert ack["complete"] is False and ack["success"] is False
        await ws.close()

    run(main())


@pytest.mark.parametrize(
    ("raw", "code"),
    [
        ("{not json", "bad_json"),
        ('["flap"]', "bad_message"),
        ('{"kind":"flap"}', "bad_message"),
        ('{"type":"teleport","y":150}', "unknown_type"),
        ('{"type":"flap"}', "flap_ignored"),
        ('{"type":"pause"}', "no_game"),
        ('{"type":"ping","id":18446744073709551616}', "bad_ping_id"),
        (b"\xff\xfe", "bad_json"),
    ],
)
def test_bad_messages_get_an_error_and_the_socket_stays_open(server: LiveServer, raw: str | bytes, code: str) -> None:
    async def action(sock: ClientConnection) -> None:
        assert await _error_code(sock, raw) == code
        await sock.send('{"type":"ping","id":7}')
        assert (await recv_type(sock, "pong"))["id"] == 7

    run(_with_witness(server, action))


def test_start_twice_is_refused(server: LiveServer) -> None:
    async def action(sock: ClientConnection) -> None:
        await sock.send('{"type":"start"}')
        await recv_type(sock, "game")
        assert await _error_code(sock, '{"type":"start"}') == "game_in_progress"

    run(_with_witness(server, action))


async def _closed_with(sock: ClientConnection) -> tuple[int | None, list[dict[str, Any]]]:
    seen = []
    try:
        while True:
            seen.append(await recv(sock, 10))
    except ConnectionClosed as exc:
        return (exc.rcvd.code if exc.rcvd else None), seen


def test_oversized_frame_gets_message_too_big_then_1009(server: LiveServer) -> None:
    async def action(sock: ClientConnection) -> None:
        raw = '{"type":"flap","pad":"' + "x" * 5000 + '"}'
        await sock.send(raw)
        code, seen = await _closed_with(sock)
        assert code == 1009
        assert seen == [
            {
                "type": "error",
                "error": {"code": "message_too_big", "message": f"messages are at most 1024 bytes, got {len(raw)}"},
            }
        ]

    run(_with_witness(server, action))


def test_flood_closes_with_4429(server: LiveServer) -> None:
    async def action(sock: ClientConnection) -> None:
        await sock.send('{"type":"start"}')
        for _ in range(1500):
            try:
                await sock.send('{"type":"flap"}')
            except ConnectionClosed:
                break
        code, seen = await _closed_with(sock)
        assert code == 4429
        assert [m["error"]["code"] for m in seen if m["type"] == "error"][-1] == "flood"

    run(_with_witness(server, action))


@pytest.mark.parametrize(
    ("query", "close", "code"),
    [
        ("", 4401, "missing_token"),
        ("?token=nonsense", 4401, "invalid_token"),
        ("OTHER", 4403, "wrong_session"),
        ("V1", 4426, "unsupported_version"),
    ],
)
def test_sockets_without_a_valid_token_are_refused(server: LiveServer, query: str, close: int, code: str) -> None:
    async def action(_: ClientConnection) -> None:
        if query == "V1":  # a v1 client: a valid session, no version
            mine = server.session("old")
            url = f"{server.ws_url}?session={mine['session_id']}&token={mine['token']}"
        elif query == "OTHER":
            mine, theirs = server.session("mine"), server.session("theirs")
            url = f"{server.ws_url}?session={theirs['session_id']}&token={mine['token']}"
        else:
            url = server.ws_url + query
        sock = await connect(url, compression=None)
        got, seen = await _closed_with(sock)
        assert got == close
        assert seen == [{"type": "error", "error": {"code": code, "message": seen[0]["error"]["message"]}}]

    run(_with_witness(server, action))


def test_sigterm_ends_live_games_as_server_stopped_and_closes_with_1001(tmp_path: Path) -> None:
    """On SIGTERM the player is told (``over`` with ``server_stopped``), the socket closes with the documented
    going-away (1001, not uvicorn's own 1012), and the stored game says ``server_stopped``, not ``disconnected``."""
    live = LiveServer(tmp_path).start()

    async def main() -> tuple[str, int | None, list[dict[str, Any]]]:
        ws, game = await open_game(live.play_url(live.session("stopped")))
        await recv_type(ws, "state")
        assert live.proc is not None
        live.proc.send_signal(signal.SIGTERM)
        code, seen = await _closed_with(ws)
        return game["game_id"], code, seen

    try:
        game_id, code, seen = run(main())
    finally:
        live.stop()
    overs = [m for m in seen if m["type"] == "over"]
    assert [o["reason"] for o in overs] == ["server_stopped"]
    assert overs[0]["game_id"] == game_id
    assert code == 1001
    live.start()
    try:
        g = live.get(f"/api/games/{game_id}")
        assert (g["status"], g["end_reason"]) == ("ended", "server_stopped")
        assert g["episodes"] == 1  # the episode in flight, stored as incomplete
    finally:
        live.stop()
