"""The figures of the latency benchmark, from what the page drew and what the server stored: key press -> drawn
response, the reactive controller's success, and whether every drawn frame lies on the stored trajectory.

"Drawn" is the bird the page's renderer was given in an animation frame (recorded by ``latency_probe.js``);
it is at a fractional tick ``x`` (the bird moves one unit a tick from x = 0, so ``x`` is its tick). It lies on
the stored trajectory when its height equals the stored heights linearly interpolated at that tick: what a
page drawing the server's states (or its own exact prediction of them) shows between two ticks.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

DRAWN_TOLERANCE = 1e-6
"""World units: interpolation in the page and here round differently; a real disagreement is far larger."""


@dataclass
class StoredGame:
    """The server's record of one game: its states by tick (the passing states once) and its episodes."""

    game_id: str
    y_by_tick: dict[int, float]
    v_by_tick: dict[int, float]
    episodes: list[tuple[bool, bool]]
    """(complete, success) of each stored episode."""
    flap_ticks: frozenset[int]
    gravity: float

    @property
    def flaps(self) -> int:
        return len(self.flap_ticks)


@dataclass
class Condition:
    """One delay setting's measurements."""

    label: str
    delay_ms: float
    jitter_ms: float
    latencies_ms: list[float] = field(default_factory=list)
    presses: int = 0
    unanswered: int = 0
    complete: int = 0
    successes: int = 0
    games: int = 0
    games_equal: int = 0
    frames: int = 0
    frames_off: int = 0
    frames_beyond: int = 0
    """Of the frames off: drawn past the last state the server stored (the game's end)."""
    frames_before_press: int = 0
    """Frames that showed, between states n + 1 and n + 2, the path without the flap stamped at n that was
    pressed a moment later (a page that answers within a frame bends the segment it is in): not a disagreement."""
    max_off: float = 0.0
    flaps: int = 0
    mispredictions: int | None = None
    rtt_ms: float | None = None
    finished: bool = True
    errors: list[str] = field(default_factory=list)

    def percentile(self, q: float) -> float | None:
        return float(np.percentile(self.latencies_ms, q)) if self.latencies_ms else None

    @property
    def success(self) -> float | None:
        return self.successes / self.complete if self.complete else None

    @property
    def mispredictions_per_1000(self) -> float | None:
        if self.mispredictions is None or not self.flaps:
            return None
        return 1000.0 * self.mispredictions / self.flaps

    def as_dict(self) -> dict[str, Any]:
        return {
            "label": self.label,
            "delay_ms": self.delay_ms,
            "jitter_ms": self.jitter_ms,
            "rtt_ms": self.rtt_ms,
            "latency_p50_ms": self.percentile(50),
            "latency_p95_ms": self.percentile(95),
            "latency_samples": len(self.latencies_ms),
            "presses": self.presses,
            "unanswered": self.unanswered,
            "episodes_complete": self.complete,
            "episodes_succeeded": self.successes,
            "success": self.success,
            "games": self.games,
            "games_stored_equals_drawn": self.games_equal,
            "frames_compared": self.frames,
            "frames_off": self.frames_off,
            "frames_beyond": self.frames_beyond,
            "frames_before_press": self.frames_before_press,
            "max_off": self.max_off,
            "flaps": self.flaps,
            "mispredictions": self.mispredictions,
            "mispredictions_per_1000_flaps": self.mispredictions_per_1000,
            "finished": self.finished,
            "errors": self.errors,
        }


def stored_game(game: dict[str, Any], episodes: list[dict[str, Any]]) -> StoredGame:
    """From ``GET /api/games/{id}`` and each ``GET /api/demonstrations/{episode_id}``."""
    y: dict[int, float] = {}
    v: dict[int, float] = {}
    for e in episodes:
        tr = e["trajectory"]
        for t, yy, vv in zip(tr["t"], tr["y"], tr["v"], strict=True):
            y[int(t)] = float(yy)
            v[int(t)] = float(vv)
    return StoredGame(
        game_id=game["game_id"],
        y_by_tick=y,
        v_by_tick=v,
        episodes=[(bool(e["complete"]), bool(e["success"])) for e in episodes],
        flap_ticks=frozenset(int(t) for t in game["flap_ticks"]),
        gravity=float(game["physics"].get("gravity", -0.1356)),
    )


def _between(a: float, b: float, f: float) -> float:
    return a if f == 0 else a + (b - a) * f


def drawn_off(frames: list[list[Any]], stored: StoredGame) -> tuple[int, int, int, int, float]:
    """(frames compared, frames off the stored trajectory, of them drawn past its end, frames drawn just before a
    flap pressed in their segment, the largest distance off) for one game's drawn frames."""
    ys, vs = stored.y_by_tick, stored.v_by_tick
    last = max(ys) if ys else -1
    n = off = beyond = before = 0
    worst = 0.0
    for _now, _game, _t, x, y, _v in frames:
        n += 1
        i = int(np.floor(x))
        f = x - i
        if i < 0 or i > last or (f > 0 and i + 1 > last):
            off += 1  # drawn beyond what the server stored: the page showed a future that did not happen
            beyond += 1
            continue
        d = abs(y - _between(ys[i], ys.get(i + 1, ys[i]), f))
        if d <= DRAWN_TOLERANCE:
            continue
        if i - 1 in stored.flap_ticks and i - 1 in vs:
            # the same segment without that flap: state i + 1 would be y_i + (v_(i-1) + g), not y_i + flap
            unflapped = ys[i] + (vs[i - 1] + stored.gravity)
            if abs(y - _between(ys[i], unflapped, f)) <= DRAWN_TOLERANCE:
                before += 1
                continue
        off += 1
        worst = max(worst, d)
    return n, off, beyond, before, worst


def add_game(c: Condition, frames: list[list[Any]], stored: StoredGame) -> None:
    n, off, beyond, before, worst = drawn_off(frames, stored)
    c.frames_beyond += beyond
    c.games += 1
    c.frames += n
    c.frames_off += off
    c.frames_before_press += before
    c.max_off = max(c.max_off, worst)
    c.games_equal += int(off == 0)
    c.flaps += stored.flaps
    for complete, success in stored.episodes:
        if complete:
            c.complete += 1
            c.successes += int(success)


def add_presses(c: Condition, presses: list[dict[str, Any]], games: set[str]) -> None:
    """Latency samples: presses made while the drawn bird was falling, in a game of the run."""
    for p in presses:
        if p["game"] not in games or not p["falling"]:
            continue
        c.presses += 1
        if p["response"] is None:
            c.unanswered += 1
        else:
            c.latencies_ms.append(float(p["response"]))


def _fmt(v: float | None, spec: str = ".0f") -> str:
    return "n/a" if v is None else format(v, spec)


def _ratio(v: float | None, ref: float | None) -> str:
    return "n/a" if v is None or not ref else f"{v / ref:.2f}x"


def table(conditions: list[Condition]) -> str:
    """The report: one row per condition, and each figure as a ratio against the D = 0 row of the same run."""
    ref = next((c for c in conditions if c.delay_ms == 0 and c.jitter_ms == 0), None)
    head = (
        "| one-way delay | RTT ms | press->drawn rise p50 / p95 ms (vs D=0) | samples | controller success (vs D=0)"
        " | mispredictions / 1000 flaps | stored == drawn: games (frames off) |"
    )
    rows = [head, "|" + "---|" * 7]
    for c in conditions:
        p50, p95 = c.percentile(50), c.percentile(95)
        lat = f"{_fmt(p50)} / {_fmt(p95)}"
        if ref is not None:
            lat += f" ({_ratio(p50, ref.percentile(50))} / {_ratio(p95, ref.percentile(95))})"
        succ = "n/a" if c.success is None else f"{100 * c.success:.0f} % of {c.complete}"
        if ref is not None and c.success is not None and ref.success:
            succ += f" ({_ratio(c.success, ref.success)})"
        mis = _fmt(c.mispredictions_per_1000, ".1f")
        eq = f"{c.games_equal}/{c.games} ({c.frames_off} of {c.frames}"
        eq += f", {c.frames_beyond} past the end" if c.frames_beyond else ""
        eq += f"; {c.frames_before_press} before a press)" if c.frames_before_press else ")"
        flag = "" if c.finished else " (not finished: see the errors below)"
        rows.append(
            f"| {c.label}{flag} | {_fmt(c.rtt_ms)} | {lat} | {len(c.latencies_ms)}"
            f"{f' (+{c.unanswered} unanswered)' if c.unanswered else ''} | {succ} | {mis} | {eq} |"
        )
    return "\n".join(rows)
