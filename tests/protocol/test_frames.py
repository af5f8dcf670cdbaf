"""demoshape.protocol: the frames are the exact text the server has always sent, every frame reads back as what
was put in, and the module's types and codes are those of ``docs/protocol.md``."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from demoshape import protocol as p

DOC = (Path(__file__).resolve().parents[2] / "docs" / "protocol.md").read_text()

GOLDEN = [
    (
        p.state_frame(12, 12.0, 99.86440000000002, -1.3877787807814457e-17, 0, 104.5, True),
        '{"type":"state","t":12,"x":12.0,"y":99.86440000000002,"v":-1.3877787807814457e-17,"k":0,"m":104.5,"f":1,"a":-1}',
    ),
    (
        p.state_frame(80, 80.0, 1e-05, 2.5, 1, 60.25, False, ep=(0, True), tube=(3, 340, 77.5), a=79),
        '{"type":"state","t":80,"x":80.0,"y":0.00001,"v":2.5,"k":1,"m":60.25,"f":0,"a":79,"ep":[0,true],'
        '"tube":[3,340,77.5]}',
    ),
    (
        p.state_frame(81, 81.0, 0.0, -3.0, 1, 60.25, False, ep=(1, False), over=True, a=7),
        '{"type":"state","t":81,"x":81.0,"y":0.0,"v":-3.0,"k":1,"m":60.25,"f":0,"a":7,"ep":[1,false],"over":"crashed"}',
    ),
    (
        p.game_frame("g1", 2**62, {"a": 1}, 30.0, [[0, 100, 75.5]], 0, 0.0, 100.0, 0.0),
        '{"type":"game","game_id":"g1","seed":4611686018427387904,"physics":{"a":1},"tick_rate":30.0,'
        '"tubes":[[0,100,75.5]],"state":{"t":0,"x":0.0,"y":100.0,"v":0.0},"window":12}',
    ),
    (
        p.hello_frame("s", "ann", 30.0, {"g": -0.1}, [[1.0, 2.0]], 1024, 60.0),
        '{"type":"hello","session_id":"s","player":"ann","tick_rate":30.0,"physics":{"g":-0.1},"beacons":[[1.0,2.0]],'
        '"limits":{"max_message_bytes":1024,"max_messages_per_second":60.0},"protocol":2,"window":12,"ahead":2}',
    ),
    (
        p.stored_frame("g", "g:0", 0, True, False, 12),
        '{"type":"stored","game_id":"g","episode_id":"g:0","index":0,"success":true,"complete":false,"length":12}',
    ),
    (
        p.over_frame("g", "ended", 5, 1, 0),
        '{"type":"over","game_id":"g","reason":"ended","ticks":5,"episodes":1,"successes":0}',
    ),
    (p.paused_frame(True, "g", 3), '{"type":"paused","game_id":"g","t":3}'),
    (p.paused_frame(False, "g", 3), '{"type":"resumed","game_id":"g","t":3}'),
    (p.pong_frame(7, None), '{"type":"pong","id":7,"t":null}'),
    (p.pong_frame("a", 3), '{"type":"pong","id":"a","t":3}'),
    (p.pong_frame(2**53 - 1, 3), '{"type":"pong","id":9007199254740991,"t":3}'),
    (
        p.error_frame("no_game", "send start first"),
        '{"type":"error","error":{"code":"no_game","message":"send start first"}}',
    ),
    (p.ping(7), '{"type":"ping","id":7}'),
    (p.ping(), '{"type":"ping"}'),
    (p.FLAP, '{"type":"flap"}'),
    (p.flap(12), '{"type":"flap","t":12}'),
    (p.flap(0, "g1"), '{"type":"flap","t":0,"game_id":"g1"}'),
    (p.stats("g1", mispredictions=2), '{"type":"stats","game_id":"g1","mispredictions":2}'),
    (p.START, '{"type":"start"}'),
]


@pytest.mark.parametrize(("built", "wire"), GOLDEN)
def test_frames_are_the_text_the_server_sends(built: str, wire: str) -> None:
    assert built == wire


FINITE = st.floats(allow_nan=False, allow_infinity=False)


@given(
    st.integers(0, 10**6),
    FINITE,
    FINITE,
    FINITE,
    st.integers(0, 10**5),
    FINITE,
    st.booleans(),
    st.none() | st.tuples(st.integers(0, 10**5), st.booleans()),
    st.none() | st.tuples(st.integers(0, 10**5), st.integers(0, 10**7), FINITE),
    st.booleans(),
    st.integers(-1, 10**6),
)
def test_a_state_reads_back_exactly(
    t: int,
    x: float,
    y: float,
    v: float,
    k: int,
    m: float,
    f: bool,
    ep: tuple[int, bool] | None,
    tube: tuple[int, int, float] | None,
    over: bool,
    a: int,
) -> None:
    raw = p.state_frame(t, x, y, v, k, m, f, ep, tube, over, a)
    msg = p.parse(raw.encode())
    assert p.is_state(raw) and p.is_state(raw.encode())
    assert msg == json.loads(raw)  # the stdlib reads the same: the text is plain JSON
    assert list(msg)[:9] == ["type", "t", "x", "y", "v", "k", "m", "f", "a"]
    assert (msg["t"], msg["x"], msg["y"], msg["v"], msg["k"], msg["m"], msg["f"]) == (t, x, y, v, k, m, int(f))
    assert msg["a"] == a
    assert msg.get("ep") == (None if ep is None else list(ep))
    assert msg.get("tube") == (None if tube is None else list(tube))
    assert msg.get("over") == ("crashed" if over else None)


@pytest.mark.parametrize(
    ("raw", "code"),
    [
        ("{not json", p.BAD_JSON),
        (b"\xff\xfe", p.BAD_JSON),
        ('["flap"]', p.BAD_MESSAGE),
        ('{"kind":"flap"}', p.BAD_MESSAGE),
        ('{"type":7}', p.BAD_MESSAGE),
    ],
)
def test_parse_refuses_what_is_no_message(raw: str | bytes, code: str) -> None:
    with pytest.raises(p.ProtocolError) as info:
        p.parse(raw)
    assert info.value.code == code
    assert json.loads(info.value.frame())["error"]["code"] == code


def test_parse_keeps_unknown_types_and_fields() -> None:
    assert p.parse('{"type":"teleport","y":150}') == {"type": "teleport", "y": 150}
    assert not p.is_state(p.over_frame("g", "ended", 5, 1, 0))


def _table(heading: str) -> list[list[str]]:
    """The rows of the first table under ``heading`` in docs/protocol.md, cells stripped."""
    section = DOC.split(heading, 1)[1]
    rows = []
    for line in section.splitlines()[1:]:
        if line.startswith("#"):
            break
        if line.startswith("|") and not set(line) <= set("|- "):
            rows.append([c.strip() for c in line.strip("|").split("|")])
    return rows[1:]  # without the header


def _codes(cell: str) -> list[str]:
    return re.findall(r"`([^`]+)`", cell)


def test_the_module_says_what_docs_protocol_md_says() -> None:
    assert [_codes(r[0])[0] for r in _table("## Client -> server messages")] == list(p.CLIENT_TYPES)
    server = [c for r in _table("## Server -> client messages") for c in _codes(r[0])]
    assert server == list(p.SERVER_TYPES)
    assert [_codes(r[0])[0] for r in _table("## Errors that keep the socket open")] == list(p.OPEN_ERRORS)
    closes: dict[int, list[str]] = {}
    for row in _table("## Close codes"):
        closes.setdefault(int(row[0]), []).extend(_codes(row[1]))
    assert {c: tuple(e) for c, e in closes.items() if e} == p.CLOSE_CODES
    named = {v for k, v in vars(p).items() if k.startswith("CLOSE_") and isinstance(v, int)}
    assert named == set(closes)
    over = DOC.split("`reason`:", 1)[1].split("\n")[0]
    assert [c for c in _codes(over) if c in p.OVER_REASONS] == list(p.OVER_REASONS)
    assert all(f"`{r}`" in over for r in p.OVER_REASONS)


def test_a_stored_end_reason_is_an_over_reason_or_imported() -> None:
    """Storage does not import the protocol, so its enum repeats the reasons: this keeps the two equal."""
    from demoshape.storage.models import EndReason

    assert {r.value for r in EndReason} == {r.value for r in p.OverReason} | {"imported"}


@pytest.mark.parametrize("ident", [None, "", "x" * 40, 0, -1, 2**53 - 1, -(2**53 - 1)])
def test_a_ping_id_that_reads_back_exactly_is_echoed(ident: int | str | None) -> None:
    raw = p.ping(ident)
    assert p.ping_id(p.parse(raw)) == ident
    assert json.loads(p.pong_frame(p.ping_id(p.parse(raw)), 4)) == {"type": "pong", "id": ident, "t": 4}


@pytest.mark.parametrize(
    "raw",
    [
        '{"type":"ping","id":9007199254740992}',
        '{"type":"ping","id":1.5}',
        '{"type":"ping","id":true}',
        '{"type":"ping","id":[1]}',
        '{"type":"ping","id":123456789012345678901234567890}',
    ],
)
def test_a_ping_id_no_reader_gives_back_exactly_is_refused(raw: str) -> None:
    with pytest.raises(p.ProtocolError) as info:
        p.ping_id(p.parse(raw))
    assert info.value.code == p.BAD_PING_ID


@given(st.integers(0, p.MAX_STAMP), st.none() | st.text(max_size=40))
def test_a_flap_reads_back_its_stamp(t: int, game_id: str | None) -> None:
    assert p.flap_stamp(
        p.parse(p.flap(t, game_id) if game_id is None else json.dumps({"type": "flap", "t": t, "game_id": game_id}))
    ) == (t, game_id)


@pytest.mark.parametrize(
    "raw",
    [
        '{"type":"flap","t":-1}',
        '{"type":"flap","t":1.0}',
        '{"type":"flap","t":"3"}',
        '{"type":"flap","t":true}',
        '{"type":"flap","t":2147483648}',
        '{"type":"flap","t":3,"game_id":7}',
    ],
)
def test_a_flap_with_a_stamp_that_is_no_tick_is_refused(raw: str) -> None:
    with pytest.raises(p.ProtocolError) as info:
        p.flap_stamp(p.parse(raw))
    assert info.value.code == p.BAD_FLAP
