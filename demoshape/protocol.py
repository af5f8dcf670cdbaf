"""The play protocol of ``docs/protocol.md`` in one place: message types, error and close codes, the frames.

The server (:mod:`demoshape.server.play`) builds what it sends with the ``*_frame`` builders; every client
(:mod:`demoshape.tools.play_client`, the tests) sends the client messages below and reads with :func:`parse`.
A frame is the JSON text of one WebSocket message. The builders return exactly the bytes the server has always
sent: ``state``, the one frame sent per game per tick, is formatted by hand (a third of the cost of
``orjson.dumps`` of a dict, same text); the others go through ``orjson``.

This module is a layer of its own (stdlib + orjson): it knows frames, not games, sockets or the database.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Any

import orjson

# --- message types ------------------------------------------------------------------------------------------

CLIENT_TYPES = ("start", "flap", "pause", "resume", "end", "ping")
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

OPEN_ERRORS = (BAD_JSON, BAD_MESSAGE, UNKNOWN_TYPE, NO_GAME, GAME_IN_PROGRESS, PAUSED, STORAGE_UNAVAILABLE)
"""Errors after which the socket stays open."""

# --- close codes --------------------------------------------------------------------------------------------

CLOSE_NORMAL = 1000
CLOSE_GOING_AWAY = 1001
CLOSE_PROTOCOL_ERROR = 1002
CLOSE_NOT_UTF8 = 1007
CLOSE_MESSAGE_TOO_BIG = 1009
CLOSE_TRY_AGAIN = 1013
CLOSE_UNAUTHORIZED = 4401
CLOSE_FORBIDDEN = 4403
CLOSE_FLOOD = 4429

CLOSE_CODES = {
    CLOSE_MESSAGE_TOO_BIG: (MESSAGE_TOO_BIG,),
    CLOSE_TRY_AGAIN: (STORAGE_UNAVAILABLE,),
    CLOSE_UNAUTHORIZED: (MISSING_TOKEN, INVALID_TOKEN),
    CLOSE_FORBIDDEN: (WRONG_SESSION, FORBIDDEN_ORIGIN),
    CLOSE_FLOOD: (FLOOD,),
}
"""Close code -> the error codes sent just before it (the codes the WebSocket layer closes with send none)."""

# --- what clients send --------------------------------------------------------------------------------------

START = '{"type":"start"}'
FLAP = '{"type":"flap"}'
PAUSE = '{"type":"pause"}'
RESUME = '{"type":"resume"}'
END = '{"type":"end"}'


def ping(ident: int | str | None = None) -> str:
    return _j({"type": "ping"} if ident is None else {"type": "ping", "id": ident})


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
        }
    )


def state_frame(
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
) -> str:
    """The state after tick ``t``: ``ep`` when an episode ended on it, ``tube`` for a tube come into view,
    ``over`` on the last state of a crashed game. Floats are written as ``repr`` (what orjson writes too)."""
    extra = ""
    if ep is not None:
        extra = f',"ep":[{ep[0]},{"true" if ep[1] else "false"}]'
    if tube is not None:
        extra += f',"tube":[{tube[0]},{tube[1]},{tube[2]!r}]'
    if over:
        extra += ',"over":"crashed"'
    return f'{{"type":"state","t":{t},"x":{x!r},"y":{y!r},"v":{v!r},"k":{k},"m":{m!r},"f":{int(f)}{extra}}}'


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


def pong_frame(ident: Any, t: int | None) -> str:
    """The answer to a ``ping``: its ``id`` when that is an int or a string, else null."""
    return _j({"type": "pong", "id": ident if isinstance(ident, int | str) else None, "t": t})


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
