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
    except protocol.ProtocolError as exc:
        return exc.frame()
    kind = msg["type"]
    lg = conn.game
    if kind == "flap":
        if lg is None:
            return protocol.error_frame(protocol.NO_GAME, "send start first")
        if lg.paused:
            return protocol.error_frame(protocol.PAUSED, "the game is paused; send resume first")
        lg.want_flap = True
        return None
    if kind == "start":
        if lg is not None:
            return protocol.error_frame(protocol.GAME_IN_PROGRESS, "end the game in progress first")
        return hub.game_message(hub.new_game(conn))
    if kind == "ping":
        return protocol.pong_frame(msg.get("id"), None if lg is None else lg.game.state.t)
    if kind in ("pause", "resume", "end"):
        if lg is None:
            return protocol.error_frame(protocol.NO_GAME, f"{kind} needs a game in progress")
        if kind == "end":
            return hub.end_game(lg, OverReason.ENDED)
        lg.paused = kind == "pause"
        lg.paused_at = time.monotonic()
        lg.want_flap = False
        return protocol.paused_frame(lg.paused, lg.game_id, lg.game.state.t)
    return protocol.error_frame(protocol.UNKNOWN_TYPE, f"unknown message type {kind[:40]!r}; expected one of {_TYPES}")
