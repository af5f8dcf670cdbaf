"""Protocol v2 on a real server at the real 30 Hz: a flap is applied at the tick it was stamped with when it lies
within the window (the game is re-simulated from there), a late flap can undo a crash that is not final yet, a
flap beyond the window follows the documented rule, and hostile stamps are refused without harm. Every stored
game still replays bit for bit from its seed and flap ticks."""

from __future__ import annotations

import asyncio
from collections.abc import Iterator
from typing import Any

import pytest
from websockets.asyncio.client import ClientConnection

from demoshape import protocol
from demoshape.core.flappy import Game, Physics, replay
from tests.support.live import LiveServer, open_game, recv_json, recv_type

W = protocol.FLAP_WINDOW


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = LiveServer(tmp_path_factory.mktemp("v2"), env={"DEMOSHAPE_TICK_RATE": "30"}).start()
    yield live
    live.stop()


async def _state(ws: ClientConnection, at_least: int) -> dict[str, Any]:
    """The first state with ``t >= at_least``."""
    while True:
        msg = await recv_json(ws)
        if msg["type"] == "state" and msg["t"] >= at_least:
            return msg


async def _end(ws: ClientConnection) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """Ends the game; its ``over`` and the states that came before it."""
    await ws.send(protocol.END)
    states = []
    while (msg := await recv_json(ws))["type"] != "over":
        if msg["type"] == "state":
            states.append(msg)
    return msg, states


def _stored_replays(server: LiveServer, game: dict[str, Any]) -> dict[str, Any]:
    """The stored game, after checking that every stored episode is its replay's, bit for bit."""
    with server.client() as c:
        g = c.get(f"/api/games/{game['game_id']}", headers=server.researcher()).json()
        rebuilt = replay(g["seed"], Physics.from_dict(g["physics"]), g["flap_ticks"], n_ticks=g["n_ticks"])
        assert g["episodes"] == len(rebuilt.episodes)
        for e in rebuilt.episodes:
            d = c.get(f"/api/demonstrations/{game['game_id']}:{e.index}", headers=server.researcher()).json()
            assert d["trajectory"] == e.arrays()
    return g


def test_a_flap_stamped_k_ticks_late_lands_at_its_stamp_and_the_game_replays(server: LiveServer) -> None:
    async def main() -> tuple[dict[str, Any], dict[str, Any], list[dict[str, Any]]]:
        ws, game = await open_game(server.play_url(server.session("late")))
        stamp, k = 10, 5
        await _state(ws, stamp + k)  # the flap "travels" k ticks: it reaches the server late
        await ws.send(protocol.flap(stamp, game["game_id"]))
        after = await _state(ws, 0)
        while after["a"] != stamp:
            after = await _state(ws, 0)
        await _state(ws, after["t"] + 3)
        over, _ = await _end(ws)
        await recv_type(ws, "stored")
        await ws.close()
        return game, after, [over]

    game, after, _ = asyncio.run(main())
    # the first state that acknowledges the flap is the game with the flap at its stamp
    mirror = Game(game["seed"], Physics.from_dict(game["physics"]))
    while mirror.state.t < after["t"]:
        mirror.tick(mirror.state.t == 10)
    assert (after["x"], after["y"], after["v"]) == (mirror.state.x, mirror.state.y, mirror.state.v)
    g = _stored_replays(server, game)
    assert g["flap_ticks"] == [10]
    assert g["meta"]["rewinds"] == 1 and g["meta"]["late_flaps"] == 0 and g["meta"]["window"] == W


def test_a_flap_stamped_beyond_the_window_is_applied_at_the_current_tick(server: LiveServer) -> None:
    async def main() -> tuple[dict[str, Any], int]:
        ws, game = await open_game(server.play_url(server.session("too-late")))
        seen = await _state(ws, 5 + W + 3)
        await ws.send(protocol.flap(5))
        await _state(ws, seen["t"] + 5)
        await _end(ws)
        await recv_type(ws, "stored")
        await ws.close()
        return game, seen["t"]

    game, seen = asyncio.run(main())
    g = _stored_replays(server, game)
    assert len(g["flap_ticks"]) == 1 and g["flap_ticks"][0] >= seen  # never at its stamp: that is final
    assert g["meta"]["late_flaps"] == 1 and g["meta"]["rewinds"] == 0


def test_a_late_flap_undoes_a_crash_that_is_not_final(server: LiveServer) -> None:
    async def main() -> tuple[dict[str, Any], int, list[dict[str, Any]], dict[str, Any]]:
        ws, game = await open_game(server.play_url(server.session("saved")))
        crash = await recv_json(ws)
        while crash.get("over") != "crashed":  # no flap: the bird falls to the floor
            crash = await recv_json(ws)
        await ws.send(protocol.flap(crash["t"] - 3))  # pressed just before the crash, arriving just after
        later = await _state(ws, crash["t"] + 5)  # the game goes on: the crash was never final
        over, _ = await _end(ws)
        await recv_type(ws, "stored")
        await ws.close()
        return game, crash["t"], [later], over

    game, crashed_at, later, over = asyncio.run(main())
    assert "over" not in later[0]
    assert over["reason"] == "ended"
    g = _stored_replays(server, game)
    assert g["flap_ticks"] == [crashed_at - 3] and g["n_ticks"] > crashed_at + 4


def test_a_crash_is_final_after_the_window_and_then_over(server: LiveServer) -> None:
    async def main() -> tuple[dict[str, Any], dict[str, Any], list[str]]:
        ws, game = await open_game(server.play_url(server.session("crash")))
        loop = asyncio.get_running_loop()
        crash = await recv_json(ws)
        while crash.get("over") != "crashed":
            crash = await recv_json(ws)
        seen_at = loop.time()
        await ws.send(protocol.flap(crash["t"]))  # at the crash itself: nothing to undo
        codes = []
        while (msg := await recv_json(ws))["type"] != "over":
            assert msg["type"] != "state"  # no state follows a crash that stays
            if msg["type"] == "error":
                codes.append(msg["error"]["code"])
        assert loop.time() - seen_at > 0.6 * W / 30  # over came once the crash was W ticks old
        await ws.send(protocol.flap(crash["t"] + 20))
        codes.append((await recv_type(ws, "error"))["error"]["code"])
        await ws.close()
        return game, msg, codes

    game, over, codes = asyncio.run(main())
    assert over["reason"] == "crashed" and over["episodes"] == 1
    assert codes == ["flap_ignored", "flap_ignored"]  # harmless races, both
    assert _stored_replays(server, game)["flap_ticks"] == []


def test_hostile_stamps_get_their_errors_and_the_game_goes_on(server: LiveServer) -> None:
    async def main() -> list[str]:
        ws, game = await open_game(server.play_url(server.session("hostile")))
        st = await _state(ws, 20)
        codes = []
        for raw in [
            protocol.flap(st["t"] + 50),  # far in the future
            protocol.flap(st["t"] - 2, "not-this-game"),  # for another game
            protocol.flap(st["t"] - 1),  # fine: late, within the window
            protocol.flap(st["t"] - 1),  # a duplicate: ignored, no answer
            protocol.flap(st["t"] - 4),  # out of order
            '{"type":"flap","t":-5}',
            '{"type":"flap","t":"soon"}',
        ]:
            await ws.send(raw)
        await ws.send(protocol.ping(1))
        while (msg := await recv_json(ws))["type"] != "pong":
            if msg["type"] == "error":
                codes.append(msg["error"]["code"])
        nxt = await _state(ws, msg["t"] + 2)  # still ticking
        assert nxt["a"] == st["t"] - 1
        await _end(ws)
        await recv_type(ws, "stored")
        await ws.close()
        with server.client() as c:
            assert c.get(f"/api/games/{game['game_id']}", headers=server.researcher()).json()["flap_ticks"] == [
                st["t"] - 1
            ]
        _stored_replays(server, game)
        return codes

    assert asyncio.run(main()) == ["flap_in_future", "wrong_game", "flap_out_of_order", "bad_flap", "bad_flap"]


def test_client_stats_go_into_the_stored_metadata(server: LiveServer) -> None:
    async def main() -> str:
        ws, game = await open_game(server.play_url(server.session("stats")))
        await ws.send(protocol.stats(game["game_id"], mispredictions=2, corrections=3, flaps=7))
        await ws.send(protocol.stats("another", mispredictions=99))  # not this game: ignored
        await _state(ws, 3)
        await _end(ws)
        await recv_type(ws, "stored")
        await ws.close()
        return str(game["game_id"])

    game_id = asyncio.run(main())
    with server.client() as c:
        meta = c.get(f"/api/games/{game_id}", headers=server.researcher()).json()["meta"]
    assert meta["client"] == {"mispredictions": 2, "corrections": 3, "flaps": 7}


def test_a_stamped_end_runs_the_game_on_to_the_tick_the_player_saw(server: LiveServer) -> None:
    """A predicting page draws up to 2 ticks ahead of the server's clock; its ``end`` names the tick it drew, so
    the game runs on to that tick (never further than 2 ahead) and all that was drawn is stored."""

    async def main() -> tuple[dict[str, Any], dict[str, Any], int]:
        ws, game = await open_game(server.play_url(server.session("ender")))
        st = await _state(ws, 5)
        await ws.send(f'{{"type":"end","t":{st["t"] + 2}}}')
        while (msg := await recv_json(ws))["type"] != "over":
            pass
        await recv_type(ws, "stored")
        await ws.close()
        return game, msg, st["t"]

    game, over, seen = asyncio.run(main())
    assert over["reason"] == "ended" and over["ticks"] >= seen + 2
    g = _stored_replays(server, game)
    assert g["n_ticks"] == over["ticks"]
