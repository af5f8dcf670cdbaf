"""One live game under input-stamped authority (``docs/protocol.md``, "Timing"): the game's own clock, flaps
applied at the tick they were stamped with, and the window behind which nothing can change any more.

The game's clock (``now``) counts the ticks the server has run for it (not while paused). The simulation
(:class:`~demoshape.core.flappy.Game`) is at ``now`` too, unless the bird crashed (then it stays at the crash).
A flap stamped ``s`` means "flap on the tick that leaves state ``s``":

- ``s == now``: applied on the next tick (what every flap was in v1);
- ``now - W <= s < now`` (late, within the window): the game is rewound to ``s`` and re-simulated to ``now``
  with the flap: only the few ticks since ``s``, and only when such a flap arrives (never per tick);
- ``s < now - W`` (too old): applied on the next tick instead, and counted (``late_flaps``);
- ``now < s <= now + AHEAD``: applied when the clock gets there; further ahead: ``flap_in_future``;
- ``s`` equal to the previous stamp: a duplicate, ignored; smaller: ``flap_out_of_order``, ignored.

Since a late flap can undo an episode's end or a crash, an episode is final (stored, never rewritten) once it
ended ``W`` ticks ago; the game is over once its crash is final. Rewinding needs no snapshots: the episodes not
yet final hold every state since ``now - W``, so the game is cut back to ``s`` from their arrays.
"""

from __future__ import annotations

from bisect import bisect_left
from collections import deque
from typing import TYPE_CHECKING, Any

from demoshape import protocol
from demoshape.core.flappy import BirdState, Episode, Game

if TYPE_CHECKING:
    from demoshape.server.play.hub import Connection

WINDOW = protocol.FLAP_WINDOW
AHEAD = protocol.FLAP_AHEAD


class LiveGame:
    """A game on the server: the simulation, its clock, the episodes not yet final, and the flaps to come."""

    __slots__ = (
        "client_stats",
        "conn",
        "episodes",
        "game",
        "game_id",
        "group",
        "last_stamp",
        "late_flaps",
        "now",
        "paused",
        "paused_at",
        "pending",
        "planned",
        "revealed",
        "rewinds",
        "stop_at",
        "stop_reason",
        "successes",
        "tube_due",
        "want_flap",
    )

    def __init__(self, conn: Connection, game: Game, game_id: str, revealed: int, stop_at: int = 2**62) -> None:
        self.conn = conn
        self.game = game
        self.game_id = game_id
        self.group = 0
        """The ticker's group this game is in (:meth:`Hub.run`)."""
        self.now = 0
        self.want_flap = False
        """A flap for the tick that leaves state ``now``."""
        self.planned: set[int] = set()
        """Stamps a little ahead of the clock, applied when it gets there."""
        self.pending: deque[Episode] = deque()
        """Finished episodes not yet final (ended less than ``W`` ticks ago), oldest first."""
        self.last_stamp = -1
        self.episodes = 0
        self.successes = 0
        """Final episodes and successes (what ``over`` reports)."""
        self.paused = False
        self.paused_at = 0.0
        self.late_flaps = 0
        self.rewinds = 0
        self.client_stats: dict[str, int] = {}
        self.revealed = revealed
        """The highest tube index sent to the client."""
        self.tube_due: int | None = None
        """A tube to send with the next state."""
        self.stop_at = stop_at
        """The clock tick at which the ticker ends the game: the tick limit, or the tick of a stamped ``end``."""
        self.stop_reason = protocol.OverReason.TICK_LIMIT

    # --- flaps ------------------------------------------------------------------------------------------

    def flap(self, stamp: int | None) -> str | None:
        """Takes a flap (``stamp`` None: unstamped, for the next tick); the error code to answer, or None."""
        g = self.game
        now = self.now
        if stamp is None:
            if g.over:
                return protocol.FLAP_IGNORED
            self.want_flap = True
            return None
        if stamp <= self.last_stamp:
            return None if stamp == self.last_stamp else protocol.FLAP_OUT_OF_ORDER
        if stamp > now + AHEAD:
            return protocol.FLAP_IN_FUTURE
        self.last_stamp = stamp
        if g.over and (stamp >= g.state.t or stamp < now - WINDOW):
            return protocol.FLAP_IGNORED  # after the crash, or too old to undo it
        if stamp > now:
            self.planned.add(stamp)
        elif stamp == now:
            self.want_flap = True
        elif stamp < now - WINDOW:
            self.late_flaps += 1
            self.want_flap = True
        elif stamp not in g.flap_ticks[-WINDOW - 1 :]:
            if stamp < g.current.t[0] and not self.pending:  # cannot happen (the window holds the state)
                self.late_flaps += 1
                self.want_flap = True
            else:
                self.rewind(stamp)
        return None

    def end_at(self, stamp: int) -> bool:
        """A stamped ``end`` (the tick the player saw when ending): whether the game goes on to that tick first
        (at most ``END_AHEAD`` ticks; a stamp at or before the clock ends it now)."""
        if stamp <= self.now:
            return False
        self.stop_at = min(self.stop_at, stamp, self.now + protocol.END_AHEAD)
        self.stop_reason = protocol.OverReason.ENDED
        return True

    # --- the window -------------------------------------------------------------------------------------

    def rewind(self, s: int) -> None:
        """Applies a flap at ``s`` (``now - W <= s < now``): cuts the game back to state ``s`` and re-simulates
        to ``now`` with every flap it had after ``s`` and the new one."""
        g = self.game
        flaps = g.flap_ticks
        cut = bisect_left(flaps, s)
        inputs = set(flaps[cut:])
        inputs.add(s)
        del flaps[cut:]
        e = g.current
        while e.t[0] > s:  # the state lies in an episode finished since (the window holds it)
            e = self.pending.pop()
            if e is g.current:
                e = self.pending.pop()
        while self.pending and self.pending[-1].t[0] >= e.t[0]:
            self.pending.pop()  # e itself (a crash, or a finished episode): not finished any more
        i = s - e.t[0]
        for name in ("t", "x", "y", "v", "flap", "dx", "dy"):
            del getattr(e, name)[i + 1 :]
        e.flap[i] = 0
        e.success = False
        e.complete = True
        g._current = e
        g.tube = e.index
        g.state = BirdState(t=e.t[i], x=e.x[i], y=e.y[i], v=e.v[i])
        g.over = False
        g.episodes.clear()
        self.rewinds += 1
        while g.state.t < self.now and not g.over:
            self.step(g.state.t in inputs)

    def step(self, flap: bool) -> None:
        """One tick of the simulation (re-simulating; the hub's ticker inlines the same)."""
        done = self.game.advance(flap)
        if done is not None:
            self.finished(done, self.game.over)

    def finished(self, e: Episode, crashed: bool) -> None:
        """An episode just finished: it waits in ``pending`` until final; a tube passed brings one into view."""
        g = self.game
        g.episodes.clear()
        self.pending.append(e)
        if not crashed:
            k = g.tube + 2
            if k > self.revealed:
                self.revealed = k
                self.tube_due = k

    def final(self) -> Episode | None:
        """The oldest pending episode if it is final now (it ended ``W`` ticks ago or more)."""
        if self.pending and self.pending[0].t[-1] + WINDOW <= self.now:
            return self.pending.popleft()
        return None

    def log_until(self, tick: int) -> list[int]:
        """The input log before ``tick`` (what replays the game up to it)."""
        flaps = self.game.flap_ticks
        return flaps[: bisect_left(flaps, tick)]

    def meta(self) -> dict[str, Any]:
        """What the stored game keeps of how it was played (the ``games.meta`` column)."""
        out: dict[str, Any] = {
            "protocol": protocol.VERSION,
            "window": WINDOW,
            "late_flaps": self.late_flaps,
            "rewinds": self.rewinds,
        }
        if self.client_stats:
            out["client"] = dict(self.client_stats)
        return out
