"""The play protocol of ``docs/protocol.md`` in one place: message types, error and close codes, the frames.

The server (:mod:`demoshape.server.play`) builds what it sends with the ``*_frame`` builders; every client
(:mod:`demoshape.tools.play_client`, the tests) sends the client messages below and reads with :func:`parse`.
A frame is the JSON text of one WebSocket message. The builders return exactly the bytes the server has always
sent: ``state``, the one frame sent per game per tick, is formatted by hand (a third of the cost of
``orjson.dumps`` of a dict, same text); the others go through ``orjson``.

Version 2 (``VERSION``): every ``flap`` carries the tick the player pressed it at (``t``), the server applies it at
that tick when it lies within ``FLAP_WINDOW`` ticks behind the game's clock (``docs/protocol.md``, "Timing"), and a
socket must ask for the version (``?v=2``); an unversioned (v1) socket is refused with ``unsupported_version``.

This module is a layer of its own (stdlib + orjson): it knows frames, not games, sockets or the database.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Any

import orjson

# --- message types ------------------------------------------------------------------------------------------

VERSION = 2
"""The protocol version this server speaks; a socket asks for it with ``?v=2`` in its address."""

FLAP_WINDOW = 12
"""W: how many ticks behind the game's clock a stamped flap is still applied at its stamp (re-simulating the
ticks since). 12 ticks = 400 ms at 30 Hz covers a round trip of 2 x 150 ms + jitter, with the page's clock
following the states' arrival (so a flap reaches the server about one round trip after its stamp)."""
FLAP_AHEAD = 2
"""How many ticks ahead of the game's clock a stamp may be (a client clock a little fast): applied when the
clock gets there. Further ahead: ``flap_in_future``."""
END_AHEAD = 4
"""How many ticks a stamped ``end`` may run a game on: a predicting page draws up to 2 ticks ahead of its clock,
which may itself be a little ahead of the game's; the game runs on to the drawn tick so that it is stored."""

CLIENT_TYPES = ("start", "flap", "pause", "resume", "end", "ping", "stats")
"""What a client may send (``docs/protocol.md``, "Client -> server messages")."""
SERVER_TYPES = ("hello", "game", "state", "stored", "over", "paused", "resumed", "pong", "error")
"""What the server sends (``docs/protocol.md``, "Server -> client messages")."""


class OverReason(StrEnum):
    """The ``reason`` of an ``over`` (and of a stored game's ``end_reason``)."""

    CRASHED = "crashed"
    ENDED = "ended"
    """The player sent ``end``."""
    TICK_LIMIT = "tick_limit"
    PAUSE_TIMEOUT = "pause_timeout"
    DISCONNECTED = "disconnected"
    SERVER_STOPPED = "server_stopped"
    STORAGE_ERROR = "storage_error"


OVER_REASONS = tuple(OverReason)

# --- error codes (``{"type":"error","error":{"code":...}}``) -------------------------------------------------

BAD_JSON = "bad_json"
BAD_MESSAGE = "bad_message"
UNKNOWN_TYPE = "unknown_type"
NO_GAME = "no_game"
GAME_IN_PROGRESS = "game_in_progress"
PAUSED = "paused"
STORAGE_UNAVAILABLE = "storage_unavailable"
MESSAGE_TOO_BIG = "message_too_big"
FLOOD = "flood"
MISSING_TOKEN = "missing_token"
INVALID_TOKEN = "invalid_token"
WRONG_SESSION = "wrong_session"
FORBIDDEN_ORIGIN = "forbidden_origin"
UNSUPPORTED_VERSION = "unsupported_version"
FLAP_IGNORED = "flap_ignored"
"""Harmless: a flap no running game can take (it crossed the crash or the game's end on the wire)."""
BAD_FLAP = "bad_flap"
FLAP_IN_FUTURE = "flap_in_future"
FLAP_OUT_OF_ORDER = "flap_out_of_order"
WRONG_GAME = "wrong_game"
BAD_PING_ID = "bad_ping_id"

OPEN_ERRORS = (
    BAD_JSON,
    BAD_MESSAGE,
    UNKNOWN_TYPE,
    NO_GAME,
    GAME_IN_PROGRESS,
    PAUSED,
    STORAGE_UNAVAILABLE,
    FLAP_IGNORED,
    BAD_FLAP,
    FLAP_IN_FUTURE,
    FLAP_OUT_OF_ORDER,
    WRONG_GAME,
    BAD_PING_ID,
)
"""Errors after which the socket stays open."""

# --- close codes --------------------------------------------------------------------------------------------

CLOSE_NORMAL = 1000
CLOSE_GOING_AWAY = 1001
CLOSE_PROTOCOL_ERROR = 1002
CLOSE_NOT_UTF8 = 1007
CLOSE_MESSAGE_TOO_BIG = 1009
CLOSE_DROPPED = 1006
"""Never sent (1006 means "no close frame"): what a client that stopped reading sees when the server drops it."""
CLOSE_TRY_AGAIN = 1013
CLOSE_UNAUTHORIZED = 4401
CLOSE_FORBIDDEN = 4403
CLOSE_UPGRADE_REQUIRED = 4426
CLOSE_FLOOD = 4429

CLOSE_CODES = {
    CLOSE_MESSAGE_TOO_BIG: (MESSAGE_TOO_BIG,),
    CLOSE_TRY_AGAIN: (STORAGE_UNAVAILABLE,),
    CLOSE_UNAUTHORIZED: (MISSING_TOKEN, INVALID_TOKEN),
    CLOSE_FORBIDDEN: (WRONG_SESSION, FORBIDDEN_ORIGIN),
    CLOSE_UPGRADE_REQUIRED: (UNSUPPORTED_VERSION,),
    CLOSE_FLOOD: (FLOOD,),
}
"""Close code -> the error codes sent just before it (the codes the WebSocket layer closes with send none)."""

# --- what clients send --------------------------------------------------------------------------------------

START = '{"type":"start"}'
FLAP = '{"type":"flap"}'
"""An unstamped flap: applied on the game's next tick (what v1 clients meant)."""
PAUSE = '{"type":"pause"}'
RESUME = '{"type":"resume"}'
END = '{"type":"end"}'


def ping(ident: int | str | None = None) -> str:
    return _j({"type": "ping"} if ident is None else {"type": "ping", "id": ident})


def flap(t: int, game_id: str | None = None) -> str:
    """A flap pressed at tick ``t`` (the ``t`` of the newest state the player saw)."""
    if game_id is None:
        return f'{{"type":"flap","t":{int(t)}}}'
    return f'{{"type":"flap","t":{int(t)},"game_id":"{game_id}"}}'


STATS_FIELDS = ("mispredictions", "corrections", "flaps")
"""What a predicting client reports of its game (``stats``): kept in the stored game's metadata."""
STATS_MAX = 10**9


def stats(game_id: str, **counts: int) -> str:
    return _j({"type": "stats", "game_id": game_id, **counts})


MAX_PING_ID = 2**53 - 1
"""Integer ping ids are echoed exactly within +-(2**53 - 1) (exact in every JSON reader, the browser's too)."""


# --- what the server sends ----------------------------------------------------------------------------------


def _j(obj: Any) -> str:
    return orjson.dumps(obj).decode()


def hello_frame(
    session_id: str,
    player: str,
    tick_rate: float,
    physics: dict[str, Any],
    beacons: list[list[float]],
    max_message_bytes: int,
    max_messages_per_second: float,
) -> str:
    limits = {"max_message_bytes": max_message_bytes, "max_messages_per_second": max_messages_per_second}
    return _j(
        {
            "type": "hello",
            "session_id": session_id,
            "player": player,
            "tick_rate": tick_rate,
            "physics": physics,
            "beacons": beacons,
            "limits": limits,
            "protocol": VERSION,
            "window": FLAP_WINDOW,
            "ahead": FLAP_AHEAD,
        }
    )


def game_frame(
    game_id: str,
    seed: int,
    physics: dict[str, Any],
    tick_rate: float,
    tubes: list[list[Any]],
    t: int,
    x: float,
    y: float,
    v: float,
) -> str:
    return _j(
        {
            "type": "game",
            "game_id": game_id,
            "seed": seed,
            "physics": physics,
            "tick_rate": tick_rate,
            "tubes": tubes,
            "state": {"t": t, "x": x, "y": y, "v": v},
            "window": FLAP_WINDOW,
        }
    )


def state_payload(
    t: int,
    x: float,
    y: float,
    v: float,
    k: int,
    m: float,
    f: bool,
    ep: tuple[int, bool] | None = None,
    tube: tuple[int, float, float] | None = None,
    over: bool = False,
    a: int = -1,
) -> bytes:
    """The state after tick ``t``, as the UTF-8 bytes of its frame (what the ticker writes, once per game per
    tick): ``a`` the stamp of the newest flap received (-1: none), ``ep`` when an episode became final on this
    tick, ``tube`` for a tube come into view, ``over`` on the state in which the bird crashed (final once
    ``over`` arrives). orjson writes each float as the shortest text that reads back as the same double."""
    msg: dict[str, Any] = {"type": "state", "t": t, "x": x, "y": y, "v": v, "k": k, "m": m, "f": int(f), "a": a}
    if ep is not None:
        msg["ep"] = ep
    if tube is not None:
        msg["tube"] = tube
    if over:
        msg["over"] = "crashed"
    return orjson.dumps(msg)


def state_frame(*args: Any, **kwargs: Any) -> str:
    """:func:`state_payload` (same arguments) as text."""
    return state_payload(*args, **kwargs).decode()


def stored_frame(game_id: str, episode_id: str, index: int, success: bool, complete: bool, length: int) -> str:
    return _j(
        {
            "type": "stored",
            "game_id": game_id,
            "episode_id": episode_id,
            "index": index,
            "success": success,
            "complete": complete,
            "length": length,
        }
    )


def over_frame(game_id: str, reason: str, ticks: int, episodes: int, successes: int) -> str:
    return _j(
        {
            "type": "over",
            "game_id": game_id,
            "reason": reason,
            "ticks": ticks,
            "episodes": episodes,
            "successes": successes,
        }
    )


def paused_frame(paused: bool, game_id: str, t: int) -> str:
    """``paused`` (or ``resumed``, with ``paused`` False)."""
    return _j({"type": "paused" if paused else "resumed", "game_id": game_id, "t": t})


def pong_frame(ident: int | str | None, t: int | None) -> str:
    """The answer to a ``ping``: its ``id`` (see :func:`ping_id`), exactly."""
    return _j({"type": "pong", "id": ident, "t": t})


def ping_id(msg: dict[str, Any]) -> int | str | None:
    """A ping's ``id``: absent, a string, or an integer within :data:`MAX_PING_ID`. Raises
    :class:`ProtocolError` (``bad_ping_id``) for anything else (a float, a bool, a bigger integer: JSON readers
    would not give it back exactly)."""
    ident = msg.get("id")
    if ident is None or isinstance(ident, str):
        return ident
    if isinstance(ident, int) and not isinstance(ident, bool) and -MAX_PING_ID <= ident <= MAX_PING_ID:
        return ident
    raise ProtocolError(BAD_PING_ID, f"a ping id is a string or an integer within +-{MAX_PING_ID}")


def error_frame(code: str, message: str) -> str:
    return _j({"type": "error", "error": {"code": code, "message": message}})


# --- reading ------------------------------------------------------------------------------------------------


class ProtocolError(Exception):
    """A frame that is no protocol message; ``code`` is the error code the server answers it with."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message

    def frame(self) -> str:
        return error_frame(self.code, self.message)


def parse(raw: str | bytes) -> dict[str, Any]:
    """One message of either side: a JSON object with a string ``type`` (unknown fields kept, unknown types
    too: what a type means is the reader's business). Raises :class:`ProtocolError` (``bad_json``,
    ``bad_message``) otherwise."""
    try:
        msg = orjson.loads(raw)
    except orjson.JSONDecodeError as exc:
        raise ProtocolError(BAD_JSON, f"not valid JSON: {exc}") from None
    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
        raise ProtocolError(BAD_MESSAGE, 'expected an object with a string "type"')
    return msg


def is_state(raw: bytes | str) -> bool:
    """Whether a server frame is a ``state`` (the common case), from its first bytes, without parsing it."""
    head = raw[9:14]
    return head == (b"state" if isinstance(raw, bytes) else "state")


def episode_id(game_id: str, index: int) -> str:
    """The id of a game's episode, as ``stored`` and the API name it."""
    return f"{game_id}:{index}"


MAX_STAMP = 2**31 - 1
"""No game reaches this tick (the tick limit is far below); larger stamps are ``bad_flap``."""


def flap_stamp(msg: dict[str, Any]) -> tuple[int | None, str | None]:
    """A flap's ``t`` (None: unstamped) and ``game_id`` (None: not given). Raises :class:`ProtocolError`
    (``bad_flap``) when ``t`` is no integer in ``0 .. MAX_STAMP`` or ``game_id`` no string."""
    t = msg.get("t")
    game_id = msg.get("game_id")
    if t is not None and (not isinstance(t, int) or isinstance(t, bool) or not 0 <= t <= MAX_STAMP):
        raise ProtocolError(BAD_FLAP, f'a flap\'s "t" is the tick it was pressed at, an integer in 0..{MAX_STAMP}')
    if game_id is not None and not isinstance(game_id, str):
        raise ProtocolError(BAD_FLAP, 'a flap\'s "game_id" is a string')
    return t, game_id


def stats_counts(msg: dict[str, Any]) -> dict[str, int]:
    """The counts of a ``stats`` message (:data:`STATS_FIELDS`; others ignored). Raises :class:`ProtocolError`
    (``bad_message``) when one is no integer in ``0 .. STATS_MAX``."""
    out: dict[str, int] = {}
    for name in STATS_FIELDS:
        value = msg.get(name)
        if value is None:
            continue
        if not isinstance(value, int) or isinstance(value, bool) or not 0 <= value <= STATS_MAX:
            raise ProtocolError(BAD_MESSAGE, f'"{name}" is an integer in 0..{STATS_MAX}')
        out[name] = value
    return out
