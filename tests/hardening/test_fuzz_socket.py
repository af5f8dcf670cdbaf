"""Hypothesis-generated WebSocket traffic against a live play socket, while a witness game keeps playing.

Four kinds of input: protocol messages (JSON of every shape, wrong types, huge numbers, deep nesting, every
``type``), hostile flap stamps in a running game (in the future, far in the past, out of order, duplicated, for
another game, mixed with pause/resume), arbitrary frames (random bytes as text or binary, fragments, reserved bits,
control frames), and raw bytes on the TCP stream after the upgrade. Every reply must be a documented message or
error code, every close a documented close code; after each example the server answers ``/api/health`` and the
witness game has kept ticking without a gap; a hostile game's stored episodes replay bit for bit.
"""

from __future__ import annotations

import asyncio
import json
import threading
import time
from collections import Counter
from collections.abc import Coroutine, Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from demoshape import protocol
from demoshape.core.flappy import Physics, replay
from demoshape.tools.play_client import open_raw
from demoshape.tools.wsclient import OP_BINARY, OP_CLOSE, OP_CONT, OP_PING, OP_TEXT, RawSocket, frame, open_socket
from tests.support.live import LiveServer

MESSAGE_TYPES = {"hello", "game", "state", "stored", "over", "paused", "resumed", "pong", "error"}
ERROR_CODES = set(protocol.OPEN_ERRORS) | {"message_too_big", "flood"}
CLOSE_CODES = {1000, 1001, 1002, 1007, 1009, 4426, 4429, None}
"""Documented close codes (1002: broken framing, 1007: text that is not UTF-8; None: the server dropped the
TCP connection of a client that broke the framing)."""
MAX_BYTES = 1024
STATS: Counter[str] = Counter()


class Loop:
    """One event loop in a thread: the witness game lives in it across all Hypothesis examples."""

    def __init__(self) -> None:
        self.loop = asyncio.new_event_loop()
        self.thread = threading.Thread(target=self.loop.run_forever, daemon=True)
        self.thread.start()

    def run(self, coro: Coroutine[Any, Any, Any], timeout: float = 60.0) -> Any:
        return asyncio.run_coroutine_threadsafe(coro, self.loop).result(timeout)

    def stop(self) -> None:
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)
        self.loop.close()


class Witness:
    """A game that plays (and restarts when it crashes) for the whole module; records when states arrive."""

    def __init__(self) -> None:
        self.last_state = time.monotonic()
        self.max_gap = 0.0
        self.states = 0
        self.sock: RawSocket | None = None

    def on_text(self, raw: bytes) -> None:
        msg = protocol.parse(raw)
        if self.sock is None:  # the hello, before open_socket returned
            return
        if msg["type"] == "state":
            now = time.monotonic()
            if self.states:
                self.max_gap = max(self.max_gap, now - self.last_state)
            self.last_state = now
            self.states += 1
            if msg["y"] < msg["m"] - 4 and msg["v"] < 0:
                self.sock.send_text(protocol.FLAP)
        elif msg["type"] == "over":
            self.sock.send_text(protocol.START)

    def reset_gap(self) -> None:
        self.last_state = time.monotonic()
        self.max_gap = 0.0


@pytest.fixture(scope="module")
def arena(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[LiveServer, str, Loop, Witness]]:
    live = LiveServer(
        tmp_path_factory.mktemp("fuzz-socket"),
        env={"DEMOSHAPE_TICK_RATE": "60", "DEMOSHAPE_MAX_MESSAGES_PER_SECOND": "200"},
    ).start()
    loop = Loop()
    witness = Witness()
    witness.sock = loop.run(open_raw(live.play_url(live.session("witness")), witness.on_text))
    witness.sock.send_text(protocol.START)
    url = live.play_url(live.session("fuzzer"))
    try:
        yield live, url, loop, witness
    finally:
        print(f"socket fuzz: {dict(STATS)}; witness states {witness.states}")
        loop.run(_close(witness.sock))
        loop.stop()
        live.stop()


async def _close(sock: RawSocket) -> None:
    sock.abort()
    await asyncio.sleep(0.01)


async def _exchange(url: str, frames: list[bytes], expect_open: bool) -> tuple[list[dict[str, Any]], int | None]:
    """Sends ``frames`` on a fresh socket, then a marker ping; returns the replies and the close code (if any)."""
    got: list[bytes] = []
    sock = await open_socket(url, got.append)
    try:
        return await _talk(sock, got, frames, expect_open)
    finally:
        sock.abort()
        await asyncio.sleep(0)


async def _talk(
    sock: RawSocket, got: list[bytes], frames: list[bytes], expect_open: bool
) -> tuple[list[dict[str, Any]], int | None]:
    for f in frames:
        sock.send_raw(f)
    marker = f"marker-{time.monotonic_ns()}"
    sock.send_raw(frame(json.dumps({"type": "ping", "id": marker}).encode()))
    loop = asyncio.get_running_loop()
    end = loop.time() + (10 if expect_open else 0.5)  # a broken stream may rightly wait for bytes that never come
    while loop.time() < end and not sock.closed.done():
        if any(marker.encode() in m for m in got):
            break
        await asyncio.sleep(0.005)
    code = None
    if sock.closed.done():
        code = sock.closed.result()
    elif expect_open:
        assert any(marker.encode() in m for m in got), "no pong for the marker: the socket hung"
    sock.send_raw(frame(b'{"type":"end"}'))
    sock.close()
    return [protocol.parse(m) for m in got], code


def _check(replies: list[dict[str, Any]], code: int | None, closed_ok: bool, echo: bool = False) -> None:
    for msg in replies:
        assert msg.get("type") in MESSAGE_TYPES, msg
        if msg["type"] == "error":
            assert msg["error"]["code"] in ERROR_CODES, msg
            assert isinstance(msg["error"]["message"], str)
    if code is not None or closed_ok:
        assert echo or code in CLOSE_CODES, code  # echo: the server answered the client's own close frame
        STATS[f"closed {code}"] += code is not None
    else:
        assert code is None


def _after(arena: tuple[LiveServer, str, Loop, Witness]) -> None:
    live, _, _, witness = arena
    assert httpx.get(f"{live.url}/api/health", timeout=10).status_code == 200
    gap = max(witness.max_gap, time.monotonic() - witness.last_state)
    assert gap < 1.0, f"the witness game stalled for {gap:.2f} s"


# --- strategies -------------------------------------------------------------------------------------------

TYPES = st.sampled_from(
    [
        "start",
        "flap",
        "pause",
        "resume",
        "end",
        "ping",
        "stats",
        "hello",
        "state",
        "",
        "FLAP",
        "start\x00",
        "\u202e",
        "x" * 300,
    ]
)
HUGE = st.sampled_from([2**63, -(2**63) - 1, 10**400, 1e308, -1e308, 0.1 + 0.2]).map(str) | st.sampled_from(
    ["1e999999", "-1e999999", "1" * 900, "NaN", "Infinity", "-0"]
)
JSON = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=20),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4),
    max_leaves=12,
)


@st.composite
def messages(draw: st.DrawFn) -> bytes:
    kind = draw(st.integers(0, 5))
    if kind == 0:  # a well-formed message of any type with junk fields
        body = {"type": draw(TYPES), **draw(st.dictionaries(st.text(max_size=6), JSON, max_size=3))}
        if draw(st.booleans()):
            body["id"] = draw(JSON)
        return json.dumps(body).encode()
    if kind == 1:  # the type of the wrong kind
        return json.dumps({"type": draw(JSON.filter(lambda v: not isinstance(v, str)))}).encode()
    if kind == 2:  # not an object at all
        return json.dumps(draw(JSON)).encode()
    if kind == 3:  # huge numbers where an id or the type goes
        where = draw(st.sampled_from(["id", "type", "t"]))
        what = draw(st.sampled_from(["ping", "flap", "stats"]))
        return f'{{"type":"{what}","{where}":{draw(HUGE)}}}'.encode()
    if kind == 4:  # deep nesting
        depth = draw(st.integers(100, 5000))
        opener, closer = draw(st.sampled_from([("[", "]"), ('{"a":', "}")]))
        return (opener * depth + "1" + closer * depth).encode()[: draw(st.integers(MAX_BYTES - 10, 2 * MAX_BYTES))]
    return draw(st.text(max_size=200)).encode()  # any text


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.lists(messages(), min_size=1, max_size=5), st.booleans())
def test_protocol_messages_get_documented_answers(
    arena: tuple[LiveServer, str, Loop, Witness], payloads: list[bytes], binary: bool
) -> None:
    _, url, loop, witness = arena
    witness.reset_gap()
    frames = [frame(p, OP_BINARY if binary else OP_TEXT) for p in payloads]
    too_big = any(len(p) > MAX_BYTES for p in payloads)
    STATS["message frames"] += len(frames)
    replies, code = loop.run(_exchange(url, frames, expect_open=not too_big))
    _check(replies, code, closed_ok=too_big)
    if too_big:  # None: the kernel reset the connection (the server closed with our later frames unread)
        assert code in (1009, None)
    else:
        pongs = [m for m in replies if m["type"] == "pong"]
        assert pongs and pongs[-1]["id"].startswith("marker-")
    _after(arena)


STAMP = (
    st.integers(-30, 30).map(lambda d: ("rel", d))  # around the newest state the client saw
    | st.sampled_from([-1, 2**31, 2**63, 10**30]).map(lambda v: ("abs", v))
    | st.sampled_from(['"5"', "1.5", "true", "null", "[3]", "{}"]).map(lambda v: ("raw", v))
)
ACTION = st.one_of(
    st.tuples(st.just("flap"), STAMP, st.sampled_from(["own", "none", "other", "junk"])),
    st.tuples(st.sampled_from(["pause", "resume", "start", "ping", "stats"]), st.none(), st.none()),
)


async def _hostile_game(url: str, actions: list[Any], pauses: list[float]) -> tuple[list[dict[str, Any]], str]:
    """A game that gets ``actions`` as it ticks; returns every reply and the game's id, once it is over."""
    got: list[dict[str, Any]] = []
    sock = await open_socket(url, lambda raw: got.append(protocol.parse(raw)))
    try:
        sock.send_text(protocol.START)
        loop = asyncio.get_running_loop()
        end = loop.time() + 10
        while loop.time() < end and not any(m["type"] == "state" for m in got):
            await asyncio.sleep(0.005)
        game_id = next(m["game_id"] for m in got if m["type"] == "game")
        for (kind, stamp, whose), pause in zip(actions, pauses, strict=False):
            if kind != "flap":
                sock.send_text(protocol.ping(1) if kind == "ping" else json.dumps({"type": kind, "game_id": game_id}))
            else:
                seen = max((m["t"] for m in got if m["type"] == "state"), default=0)
                how, value = stamp
                t = seen + value if how == "rel" else value
                gid = {
                    "own": f',"game_id":"{game_id}"',
                    "none": "",
                    "other": ',"game_id":"other"',
                    "junk": ',"game_id":7',
                }
                sock.send_text(f'{{"type":"flap","t":{t}{gid[whose]}}}')
            await asyncio.sleep(pause)
        marker = f"marker-{time.monotonic_ns()}"
        sock.send_text(json.dumps({"type": "ping", "id": marker}))
        sock.send_text(protocol.RESUME)
        sock.send_text(protocol.END)
        end = loop.time() + 10
        while loop.time() < end and not sock.closed.done():
            if any(m["type"] == "over" and m["game_id"] == game_id for m in got) and any(
                m["type"] == "pong" and m["id"] == marker for m in got
            ):
                break
            await asyncio.sleep(0.005)
        assert not sock.closed.done(), f"closed with {sock.closed.result()}"
        assert any(m["type"] == "pong" and m["id"] == marker for m in got), "no pong: the socket hung"
        sock.close()
        return got, game_id
    finally:
        sock.abort()
        await asyncio.sleep(0)


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.lists(ACTION, min_size=1, max_size=12), st.lists(st.sampled_from([0.0, 0.0, 0.01, 0.03, 0.1]), max_size=12))
def test_hostile_flap_stamps_never_crash_rewrite_or_stall_a_game(
    arena: tuple[LiveServer, str, Loop, Witness], actions: list[Any], pauses: list[float]
) -> None:
    """Flaps stamped anywhere, for any game, in any order, between pauses and resumes: documented answers only,
    the game ends when asked, and every episode it stored replays bit for bit from its seed and flap ticks."""
    live, url, loop, witness = arena
    witness.reset_gap()
    STATS["hostile stamps"] += sum(a[0] == "flap" for a in actions)
    replies, game_id = loop.run(_hostile_game(url, actions, pauses + [0.0] * len(actions)))
    _check(replies, None, closed_ok=False)
    with httpx.Client(base_url=live.url, timeout=10) as c:
        g = c.get(f"/api/games/{game_id}", headers=live.researcher()).json()
        assert g["status"] in ("ended", "over")
        flaps = g["flap_ticks"]
        assert flaps == sorted(set(flaps)) and all(0 <= f < g["n_ticks"] for f in flaps)
        rebuilt = replay(g["seed"], Physics.from_dict(g["physics"]), flaps, n_ticks=g["n_ticks"])
        stored = [m for m in replies if m["type"] == "stored" and m["game_id"] == game_id]
        assert len(rebuilt.episodes) == g["episodes"] >= len(stored)
        for e in rebuilt.episodes:
            d = c.get(f"/api/demonstrations/{game_id}:{e.index}", headers=live.researcher()).json()
            assert d["trajectory"] == e.arrays()
    _after(arena)


@st.composite
def frames(draw: st.DrawFn) -> bytes:
    payload = draw(st.binary(max_size=300))
    opcode = draw(st.sampled_from([OP_TEXT, OP_BINARY, OP_CONT, OP_PING, OP_CLOSE, 0x3, 0x7, 0xB, 0xF]))
    fin = draw(st.booleans())
    rsv = draw(st.sampled_from([0, 0, 0, 1, 4, 7]))
    if opcode == OP_CLOSE:
        payload = payload[:2] if draw(st.booleans()) else payload
    return frame(payload, opcode, fin=fin, rsv=rsv)


@settings(max_examples=120, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.lists(frames(), min_size=1, max_size=4))
def test_arbitrary_frames_close_with_documented_codes(
    arena: tuple[LiveServer, str, Loop, Witness], raw_frames: list[bytes]
) -> None:
    _, url, loop, witness = arena
    witness.reset_gap()
    STATS["arbitrary frames"] += len(raw_frames)
    replies, code = loop.run(_exchange(url, raw_frames, expect_open=False))
    _check(replies, code, closed_ok=True, echo=any(f[0] & 0x0F == OP_CLOSE for f in raw_frames))
    _after(arena)


@settings(max_examples=80, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.binary(min_size=1, max_size=2000))
def test_raw_bytes_after_the_upgrade(arena: tuple[LiveServer, str, Loop, Witness], junk: bytes) -> None:
    _, url, loop, witness = arena
    witness.reset_gap()
    STATS["raw byte streams"] += 1
    STATS["raw bytes"] += len(junk)
    replies, code = loop.run(_exchange(url, [junk], expect_open=False))
    _check(replies, code, closed_ok=True)
    _after(arena)


def test_the_witness_played_throughout(arena: tuple[LiveServer, str, Loop, Witness], tmp_path: Path) -> None:
    live, _, _, witness = arena
    assert witness.states > 1000
    log = (live.data_dir / "server.log").read_text()
    assert "tick failed" not in log
