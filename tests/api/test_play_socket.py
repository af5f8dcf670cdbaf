"""The play socket in this process: every frame of a game compared, exactly, with the game rebuilt from its seed.

The test's player is the demonstrator at full skill, deciding on each state as it arrives; whatever tick its flaps
land on, the server says so in ``f`` and the rebuilt game takes the same flaps, so the comparison never depends on
timing. Only the successes need the flaps in time, and at 60 ticks per second a flap has 16 ms to arrive.
"""

from __future__ import annotations

import time
from typing import Any

import pytest
from starlette.websockets import WebSocketDisconnect

from demoshape.core.demonstrator import Demonstrator, Skill, view_of
from demoshape.core.flappy import Course, Game, Physics
from tests.api.conftest import AUTH, TICK_RATE, TestClient, new_session, open_client, play_path, socket_error

PHYSICS = Physics(tick_rate=TICK_RATE)
TUBES_AHEAD = 3
W = 12
PERFECT = Skill(skill=1.0, miss=0.0, spurious=0.0)
HEX32 = set("0123456789abcdef")


def test_hello_names_the_session_physics_beacons_and_limits(client: TestClient) -> None:
    session = new_session(client, "alice")
    with client.websocket_connect(play_path(session)) as ws:
        assert ws.receive_json() == {
            "type": "hello",
            "session_id": session["session_id"],
            "player": "alice",
            "tick_rate": TICK_RATE,
            "physics": {
                "gravity": -0.1356,
                "flap_velocity": 2.5,
                "height": 200.0,
                "start_y": 100.0,
                "bird_radius": 2.0,
                "tube_spacing": 80,
                "tube_width": 20,
                "first_tube": 80,
                "window": 60.0,
                "window_middle_min": 50.0,
                "window_middle_max": 150.0,
                "tick_rate": TICK_RATE,
            },
            "beacons": [[51.0, -46.0], [3.0, -97.0], [65.0, 83.0], [49.0, 46.0], [1.0, 0.0]],
            "limits": {"max_message_bytes": 1024, "max_messages_per_second": 60.0},
            "protocol": 2,
            "window": W,
            "ahead": 2,
        }
        ws.send_text('{"type":"ping","id":7}')
        assert ws.receive_json() == {"type": "pong", "id": 7, "t": None}
        ws.send_text('{"type":"ping","id":"x","extra":[1]}')
        assert ws.receive_json() == {"type": "pong", "id": "x", "t": None}
        ws.send_text('{"type":"ping","id":9007199254740991}')
        assert ws.receive_json() == {"type": "pong", "id": 2**53 - 1, "t": None}
        for bad in ("[1]", "18446744073709551616", "123456789012345678901234567890", "1.5", "true"):
            ws.send_text(f'{{"type":"ping","id":{bad}}}')  # no JSON reader gives these back exactly: refused
            assert ws.receive_json() == socket_error(
                "bad_ping_id", "a ping id is a string or an integer within +-9007199254740991"
            )


class Mirror:
    """The game the server should be playing, rebuilt here from the ``game`` frame and the flaps it reports."""

    def __init__(self, frame: dict[str, Any]) -> None:
        self.game_id: str = frame["game_id"]
        self.game = Game(frame["seed"], Physics.from_dict(frame["physics"]))
        self.ended: list[Any] = []
        """Finished episodes not yet final: an ``ep`` comes W ticks after the episode's end."""
        self.a = -1

    def state_frame(self, flap: bool, stamp: int | None = None) -> dict[str, Any]:
        """The ``state`` frame ``docs/protocol.md`` promises after one more tick with this flap bit."""
        if stamp is not None:
            self.a = stamp
        g = self.game
        res = g.tick(flap)
        s = res.state
        frame: dict[str, Any] = {
            "type": "state",
            "t": s.t,
            "x": s.x,
            "y": s.y,
            "v": s.v,
            "k": g.tube,
            "m": g.course.window_middle(g.tube),
            "f": int(flap),
            "a": self.a,
        }
        if res.finished is not None:
            self.ended.append(res.finished)
            if not res.game_over:
                k = g.tube + TUBES_AHEAD - 1
                frame["tube"] = [k, g.course.right_edge(k), g.course.window_middle(k)]
        if self.ended and self.ended[0].t[-1] + W <= s.t:
            e = self.ended.pop(0)
            frame["ep"] = [e.index, e.success]
        if res.game_over:
            frame["over"] = "crashed"
        return frame

    def over_frame(self, reason: str) -> dict[str, Any]:
        episodes = self.game.episodes
        return {
            "type": "over",
            "game_id": self.game_id,
            "reason": reason,
            "ticks": self.game.state.t,
            "episodes": len(episodes),
            "successes": sum(e.success for e in episodes),
        }

    def stored_frames(self) -> list[dict[str, Any]]:
        return [
            {
                "type": "stored",
                "game_id": self.game_id,
                "episode_id": f"{self.game_id}:{e.index}",
                "index": e.index,
                "success": e.success,
                "complete": e.complete,
                "length": e.length,
            }
            for e in self.game.episodes
        ]


def _game_frame_of(frame: dict[str, Any]) -> dict[str, Any]:
    """What the ``game`` frame must hold for its own seed."""
    course = Course(frame["seed"], PHYSICS)
    return {
        "type": "game",
        "game_id": frame["game_id"],
        "seed": frame["seed"],
        "physics": PHYSICS.to_dict(),
        "tick_rate": TICK_RATE,
        "tubes": [[k, course.right_edge(k), course.window_middle(k)] for k in range(TUBES_AHEAD)],
        "state": {"t": 0, "x": 0.0, "y": 100.0, "v": 0.0},
        "window": W,
    }


def test_a_game_played_frame_by_frame_equals_its_replay_and_is_stored(client: TestClient) -> None:
    session = new_session(client, "player-one")
    with client.websocket_connect(play_path(session)) as ws:
        assert ws.receive_json()["type"] == "hello"
        ws.send_text('{"type":"start"}')
        game = ws.receive_json()
        assert set(game["game_id"]) <= HEX32 and len(game["game_id"]) == 32
        assert isinstance(game["seed"], int) and 0 <= game["seed"] < 2**63
        assert game == _game_frame_of(game)
        mirror = Mirror(game)
        player = Demonstrator(3, PERFECT, PHYSICS)
        states: list[dict[str, Any]] = []
        stored: list[dict[str, Any]] = []
        ended = False
        # unstamped flaps (applied on the server's next tick, whatever it is): the mirror follows the "f" it is
        # told, so a machine too slow to answer before the next tick cannot make the test fail
        if player.decide(view_of(mirror.game)):
            ws.send_text('{"type":"flap"}')
        while True:
            msg = ws.receive_json()
            if msg["type"] == "stored":
                stored.append(msg)
                continue
            if msg["type"] == "over":
                break
            assert msg["type"] == "state", msg
            assert msg == mirror.state_frame(bool(msg["f"]))
            states.append(msg)
            successes = sum(e.success for e in mirror.game.episodes)
            if not ended and (successes >= 2 or mirror.game.state.t >= 600):
                ws.send_text('{"type":"end"}')  # states already on their way still arrive before the over
                ended = True
            elif not ended and not mirror.game.over and player.decide(view_of(mirror.game)):
                ws.send_text('{"type":"flap"}')
        reason = "ended" if ended else "crashed"
        if ended:
            mirror.game.abandon()  # the server stores the episode in flight as incomplete
        assert msg == mirror.over_frame(reason)
        while len(stored) < len(mirror.game.episodes):
            stored.append(ws.receive_json())
        assert sorted(stored, key=lambda m: m["index"]) == mirror.stored_frames()

    flapped = [s for s in states if s["f"] == 1]
    passed = [s for s in states if s.get("ep", [None, False])[1]]
    assert flapped and len(passed) >= 1, "the perfect demonstrator passes tubes"
    assert passed[0]["ep"] == [0, True] and passed[0]["t"] == 80 + W  # final W ticks after the pass
    assert next(s["tube"][0] for s in states if "tube" in s) == TUBES_AHEAD
    assert next(s["t"] for s in states if "tube" in s) == 80  # a tube comes into view at once
    assert [s["t"] for s in states] == list(range(1, len(states) + 1))  # one state per tick, none skipped

    gid = mirror.game_id
    g = client.get(f"/api/games/{gid}", headers=AUTH).json()
    assert g == {
        "game_id": gid,
        "session_id": session["session_id"],
        "source": "human",
        "seed": game["seed"],
        "physics": PHYSICS.to_dict(),
        "flap_ticks": mirror.game.flap_ticks,
        "n_ticks": mirror.game.state.t,
        "status": "ended",
        "end_reason": "ended",
        "episodes": len(mirror.game.episodes),
        "started_at": g["started_at"],
        "ended_at": g["ended_at"],
        "meta": {"protocol": 2, "window": W, "late_flaps": 0, "rewinds": 0},
    }
    first = mirror.game.episodes[0]
    d = client.get(f"/api/demonstrations/{gid}:0", headers=AUTH).json()
    assert d["trajectory"] == first.arrays()
    assert (d["player"], d["success"], d["complete"], d["length"]) == ("player-one", True, True, first.length)
    last = client.get(f"/api/demonstrations/{gid}:{len(mirror.game.episodes) - 1}", headers=AUTH).json()
    assert (last["success"], last["complete"]) == (False, False)


def test_a_game_without_flaps_crashes_into_one_stored_episode(client: TestClient) -> None:
    with client.websocket_connect(play_path(new_session(client))) as ws:
        ws.receive_json()
        ws.send_text('{"type":"start"}')
        mirror = Mirror(ws.receive_json())
        frames = []
        while (msg := ws.receive_json())["type"] != "over":
            frames.append(msg)
        states = [m for m in frames if m["type"] == "state"]
        assert states == [mirror.state_frame(False) for _ in states]
        # the crash is the last state; no ep (the episode is final only W ticks later, when over comes)
        assert states[-1]["over"] == "crashed" and "tube" not in states[-1] and "ep" not in states[-1]
        assert msg == mirror.over_frame("crashed")
        stored = [m for m in frames if m["type"] == "stored"] or [ws.receive_json()]
        assert stored == mirror.stored_frames()
        assert stored[0]["complete"] is True and stored[0]["success"] is False
        ws.send_text('{"type":"flap","t":999}')  # a flap that crossed the over on the wire: harmless
        assert ws.receive_json() == socket_error("flap_ignored", "no game is running: the flap was ignored")


def test_pause_stops_the_clock_and_end_stores_the_episode_in_flight(client: TestClient) -> None:
    with client.websocket_connect(play_path(new_session(client))) as ws:
        ws.receive_json()
        ws.send_text('{"type":"start"}')
        mirror = Mirror(ws.receive_json())
        ws.send_text('{"type":"flap"}')
        ws.send_text('{"type":"pause"}')
        while (msg := ws.receive_json())["type"] == "state":
            assert msg == mirror.state_frame(bool(msg["f"]))
        t = mirror.game.state.t
        assert msg == {"type": "paused", "game_id": mirror.game_id, "t": t}
        ws.send_text('{"type":"flap"}')
        assert ws.receive_json() == socket_error("paused", "the game is paused; send resume first")
        ws.send_text('{"type":"ping","id":1}')
        assert ws.receive_json() == {"type": "pong", "id": 1, "t": t}  # no tick while paused
        ws.send_text('{"type":"start"}')
        assert ws.receive_json() == socket_error("game_in_progress", "end the game in progress first")
        ws.send_text('{"type":"resume"}')
        assert ws.receive_json() == {"type": "resumed", "game_id": mirror.game_id, "t": t}
        assert ws.receive_json() == mirror.state_frame(False)
        ws.send_text('{"type":"end"}')
        while (msg := ws.receive_json())["type"] == "state":
            assert msg == mirror.state_frame(bool(msg["f"]))
        mirror.game.abandon()
        assert msg == mirror.over_frame("ended")
        assert ws.receive_json() == {**mirror.stored_frames()[0], "complete": False, "success": False}


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        ('["flap"]', socket_error("bad_message", 'expected an object with a string "type"')),
        ('{"kind":"flap"}', socket_error("bad_message", 'expected an object with a string "type"')),
        ('{"type":3}', socket_error("bad_message", 'expected an object with a string "type"')),
        (
            '{"type":"teleport","y":150}',
            socket_error(
                "unknown_type",
                "unknown message type 'teleport'; expected one of start, flap, pause, resume, end, ping, stats",
            ),
        ),
        ('{"type":"flap"}', socket_error("flap_ignored", "no game is running: the flap was ignored")),
        (
            '{"type":"flap","t":-1}',
            socket_error("bad_flap", 'a flap\'s "t" is the tick it was pressed at, an integer in 0..2147483647'),
        ),
        ('{"type":"pause"}', socket_error("no_game", "pause needs a game in progress")),
        ('{"type":"resume"}', socket_error("no_game", "resume needs a game in progress")),
        ('{"type":"end"}', socket_error("no_game", "end needs a game in progress")),
        (b'{"type":"end"}', socket_error("no_game", "end needs a game in progress")),
    ],
)
def test_a_bad_message_gets_its_error_and_the_socket_stays_open(
    client: TestClient, raw: str | bytes, expected: dict[str, Any]
) -> None:
    with client.websocket_connect(play_path(new_session(client))) as ws:
        ws.receive_json()
        ws.send_bytes(raw) if isinstance(raw, bytes) else ws.send_text(raw)
        assert ws.receive_json() == expected
        ws.send_text('{"type":"ping","id":2}')
        assert ws.receive_json() == {"type": "pong", "id": 2, "t": None}


@pytest.mark.parametrize("raw", ["{not json", b"\xff\xfe", ""])
def test_a_frame_that_is_not_json_gets_bad_json(client: TestClient, raw: str | bytes) -> None:
    with client.websocket_connect(play_path(new_session(client))) as ws:
        ws.receive_json()
        ws.send_bytes(raw) if isinstance(raw, bytes) else ws.send_text(raw)
        msg = ws.receive_json()
        assert msg == socket_error("bad_json", msg["error"]["message"])
        assert msg["error"]["message"].startswith("not valid JSON: ")


def _refused(ws: Any) -> tuple[dict[str, Any], int]:
    """The error frame a refused socket gets, and the close code that follows it."""
    frame = ws.receive_json()
    with pytest.raises(WebSocketDisconnect) as closed:
        ws.receive_json()
    return frame, closed.value.code


def test_sockets_without_a_valid_token_are_refused(client: TestClient) -> None:
    mine, theirs = new_session(client, "mine"), new_session(client, "theirs")
    cases = [
        ("/api/play", socket_error("missing_token", "connect with ?session=<id>&token=<token>"), 4401),
        (
            f"/api/play?session={mine['session_id']}&token=nonsense",
            socket_error("invalid_token", "the token belongs to no session"),
            4401,
        ),
        (
            f"/api/play?session={theirs['session_id']}&token={mine['token']}",
            socket_error("wrong_session", f"the token belongs to another session than {theirs['session_id']!r}"),
            4403,
        ),
    ]
    for path, frame, code in cases:
        with client.websocket_connect(path) as ws:
            assert _refused(ws) == (frame, code), path
    with client.websocket_connect(f"/api/play?v=2&token={mine['token']}") as ws:  # the session is optional
        assert ws.receive_json()["session_id"] == mine["session_id"]


def test_a_page_from_another_origin_is_refused_and_the_same_host_allowed(client: TestClient) -> None:
    session = new_session(client)
    with client.websocket_connect(play_path(session), headers={"origin": "https://evil.example"}) as ws:
        frame = socket_error("forbidden_origin", "pages from this origin may not play here (DEMOSHAPE_ALLOWED_ORIGINS)")
        assert _refused(ws) == (frame, 4403)
    with client.websocket_connect(play_path(session), headers={"origin": "http://testserver"}) as ws:
        assert ws.receive_json()["type"] == "hello"


def test_an_oversized_frame_closes_with_1009(client: TestClient) -> None:
    with client.websocket_connect(play_path(new_session(client))) as ws:
        ws.receive_json()
        raw = '{"type":"flap","pad":"' + "x" * 5000 + '"}'
        ws.send_text(raw)
        frame = socket_error("message_too_big", f"messages are at most 1024 bytes, got {len(raw)}")
        assert _refused(ws) == (frame, 1009)


def test_a_flood_closes_with_4429(tmp_path: Any) -> None:
    with open_client(tmp_path, max_messages_per_second=5) as c, c.websocket_connect(play_path(new_session(c))) as ws:
        assert ws.receive_json()["limits"] == {"max_message_bytes": 1024, "max_messages_per_second": 5.0}
        for i in range(20):
            ws.send_text(f'{{"type":"ping","id":{i}}}')
        pongs = []
        while (msg := ws.receive_json())["type"] == "pong":
            pongs.append(msg["id"])
        assert pongs == list(range(len(pongs))) and 5 <= len(pongs) < 20  # the burst, and not much more
        assert msg == socket_error("flood", "more than 5 messages per second")
        with pytest.raises(WebSocketDisconnect) as closed:
            ws.receive_json()
        assert closed.value.code == 4429


def test_pausing_again_does_not_restart_the_pause_timer(tmp_path: Any) -> None:
    """The pause timeout counts from the first pause: a client that sends pause again and again cannot keep a
    paused game alive (it used to restart the timer)."""
    with open_client(tmp_path, pause_timeout=0.5) as c, c.websocket_connect(play_path(new_session(c))) as ws:
        ws.receive_json()
        ws.send_text('{"type":"start"}')
        game = ws.receive_json()
        ws.send_text('{"type":"pause"}')
        while (msg := ws.receive_json())["type"] == "state":
            pass
        assert msg["type"] == "paused"
        start = time.monotonic()
        over = None
        while over is None and time.monotonic() - start < 6.0:
            time.sleep(0.2)
            ws.send_text('{"type":"pause"}')  # again: answered paused, the timer keeps running
            while (msg := ws.receive_json())["type"] not in ("paused", "over"):
                pass
            if msg["type"] == "over":
                over = msg
        assert over is not None, "a paused game was kept alive by pausing again"
        assert over["game_id"] == game["game_id"] and over["reason"] == "pause_timeout"
        assert time.monotonic() - start < 3.0  # the timeout (0.5 s) plus the once-a-second housekeeping


@pytest.mark.parametrize("version", ["", "&v=1", "&v=3", "&v=two"])
def test_a_socket_of_another_protocol_version_is_refused(client: TestClient, version: str) -> None:
    """A v1 client (no ``v``) is told clearly, after the token checks, instead of playing a mismatched game."""
    s = new_session(client)
    with client.websocket_connect(f"/api/play?session={s['session_id']}&token={s['token']}{version}") as ws:
        frame, code = _refused(ws)
    assert code == 4426
    assert frame == socket_error(
        "unsupported_version",
        "this server speaks play protocol v2: connect with ?v=2 and stamp every flap with its tick (docs/protocol.md)",
    )
