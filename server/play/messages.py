"""What a client's message does: each inbound frame, parsed by :func:`demoshape.protocol.parse`, is checked
against the socket's game (``no_game``, ``paused``, ``game_in_progress``...) and applied to it; the answer, if
any, is one frame for the same socket. Nothing here awaits: the reading task sends the answer.
"""

from __future__ import annotations

import time

from demoshape import protocol
from demoshape.protocol import OverReason
from demoshape.server.play.hub import Connection, Hub

_TYPES = ", ".join(protocol.CLIENT_TYPES)


def handle(hub: Hub, conn: Connection, raw: str | bytes) -> str | None:
    """Applies one client frame; returns the frame to answer with (None: no answer, e.g. a ``flap``)."""
    try:
        msg = protocol.parse(raw)
        kind = msg["type"]
        if kind == "flap":
            return _flap(conn, *protocol.flap_stamp(msg))
        if kind == "ping":
            ident = protocol.ping_id(msg)
            return protocol.pong_frame(ident, None if conn.game is None else conn.game.now)
        if kind == "stats":
            counts = protocol.stats_counts(msg)
            lg = conn.game
            if lg is not None and msg.get("game_id") == lg.game_id:
                lg.client_stats.update(counts)
            return None
    except protocol.ProtocolError as exc:
        return exc.frame()
    lg = conn.game
    if kind == "start":
        if lg is not None:
            return protocol.error_frame(protocol.GAME_IN_PROGRESS, "end the game in progress first")
        return hub.game_message(hub.new_game(conn))
    if kind in ("pause", "resume", "end"):
        if lg is None:
            return protocol.error_frame(protocol.NO_GAME, f"{kind} needs a game in progress")
        if kind == "end":
            try:
                stamp, _ = protocol.flap_stamp(msg)
            except protocol.ProtocolError as exc:
                return exc.frame()
            if stamp is not None and not lg.paused and lg.end_at(stamp):
                return None  # the game goes on to the tick the player saw, then ends (its over comes then)
            return hub.end_game(lg, OverReason.ENDED)
        pause = kind == "pause"
        if pause and not lg.paused:
            lg.paused_at = time.monotonic()  # the timeout counts from the first pause: pausing again keeps it
            lg.want_flap = False
            lg.planned.clear()
        lg.paused = pause
        return protocol.paused_frame(lg.paused, lg.game_id, lg.now)
    return protocol.error_frame(protocol.UNKNOWN_TYPE, f"unknown message type {kind[:40]!r}; expected one of {_TYPES}")


def _flap(conn: Connection, stamp: int | None, game_id: str | None) -> str | None:
    lg = conn.game
    if lg is None:  # a normal race: the flap crossed the crash (or the end) on the wire
        return protocol.error_frame(protocol.FLAP_IGNORED, "no game is running: the flap was ignored")
    if game_id is not None and game_id != lg.game_id:
        return protocol.error_frame(protocol.WRONG_GAME, "the flap names another game than this socket's")
    if lg.paused:
        return protocol.error_frame(protocol.PAUSED, "the game is paused; send resume first")
    code = lg.flap(stamp)
    if code is None:
        return None
    return protocol.error_frame(code, _FLAP_WORDS[code].format(now=lg.now))


_FLAP_WORDS = {
    protocol.FLAP_IGNORED: "the game is over (not yet final): the flap was ignored",
    protocol.FLAP_IN_FUTURE: f"the flap's tick is more than {protocol.FLAP_AHEAD} ticks ahead of the game's clock "
    "({now}): ignored",
    protocol.FLAP_OUT_OF_ORDER: "the flap's tick is before the previous flap's: ignored",
}
