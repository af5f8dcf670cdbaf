"""Driving the game page like a player, and checking what the server stored against an exact replay."""

from __future__ import annotations

import json
import math
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from playwright.sync_api import Page

from demoshape.core.flappy import TRAJECTORY_FIELDS, Physics, replay
from tests.support.live import LiveServer

HOOK = "window.demoshape"


def hook(page: Page, name: str) -> Any:
    return page.evaluate(f"{HOOK}.{name}")


def wait_phase(page: Page, phase: str, timeout: float = 15.0) -> None:
    page.wait_for_function(f"{HOOK}.phase === {json.dumps(phase)}", timeout=timeout * 1000)


def open_page(page: Page, server: LiveServer) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server.url}/")
    wait_phase(page, "name")
    page.wait_for_function(f"{HOOK} !== undefined")
    page.demoshape_errors = errors  # type: ignore[attr-defined]  # the test reads them back from its Page


def enter_name(page: Page, name: str) -> None:
    page.fill("#name-input", name)
    page.check("#consent-input")
    page.click("#name-submit")
    wait_phase(page, "ready")


def aim(state: dict[str, Any], tubes: list[list[float]]) -> float:
    """Where the simple player aims: the next window's middle, shifted toward the window after it (within
    what the rise of one flap, about 23 units, leaves inside this window): big climbs get a head start.
    """
    m = state["m"]
    after = next((t[2] for t in tubes if t[0] == state["k"] + 1), m)
    return m + max(-14.0, min(3.0, after - m))


FLY = """({tubes, until, tick, timeoutMs}) => new Promise(resolve => {
  const d = window.demoshape;
  const giveUp = performance.now() + timeoutMs;
  const aim = (st, known) => {
    const next = known.find(t => t[0] === st.k + 1);
    return st.m + Math.max(-14, Math.min(3, (next ? next[2] : st.m) - st.m));
  };
  let seen = -1;
  const step = () => {
    const phase = d.phase;
    const st = d.state;
    if (phase === "over") return resolve([true, st]);
    if (st !== null && phase === "playing") {
      if ((until === "tube" && st.k >= tubes) || (until === "tick" && st.t >= tick)) return resolve([true, st]);
      if (st.t !== seen) {
        seen = st.t;
        if (st.k < tubes && st.y < aim(st, d.tubes) && st.v < 0) {
          window.dispatchEvent(new KeyboardEvent("keydown", {code: "Space", key: " "}));
        }
      }
    }
    if (performance.now() > giveUp) return resolve([false, st]);
    setTimeout(step, 4);
  };
  step();
})"""


def fly(page: Page, tubes: int, timeout: float = 40.0, until: str = "over", tick: int = 0) -> dict[str, Any]:
    """Presses Space like a simple player: flap when below the aim and falling, until ``tubes`` tubes are
    passed; then stop flapping, so that the bird falls and the game ends. Returns the last state.

    ``until="tube"`` returns as soon as ``tubes`` tubes are passed (or the game ended before) instead;
    ``until="tick"`` once the game has run ``tick`` ticks.

    The player runs in the page (Space as a keydown on the window, at most once per state): a controller in
    the test, a round trip per look, flapped late on a loaded machine and crashed where a person would not.
    """
    done, st = page.evaluate(FLY, {"tubes": tubes, "until": until, "tick": tick, "timeoutMs": timeout * 1000})
    if not done:
        raise AssertionError(f"the game did not reach {until!r} in {timeout} s; last state {st}")
    return dict(st) if st is not None else {}


def stored_episodes(server: LiveServer, game_id: str, expected: int, timeout: float = 10.0) -> list[dict]:
    deadline = time.monotonic() + timeout
    while True:
        items = server.get("/api/demonstrations", game_id=game_id, limit=500)["items"]
        if len(items) >= expected or time.monotonic() > deadline:
            return items
        time.sleep(0.1)


def check_replays(server: LiveServer, game_id: str) -> dict[str, Any]:
    """The game's stored episodes are exactly those of replaying its seed and inputs; returns the game."""
    game = server.get(f"/api/games/{game_id}")
    assert game["source"] == "human"
    replayed = replay(game["seed"], Physics.from_dict(game["physics"]), game["flap_ticks"], game["n_ticks"])
    items = stored_episodes(server, game_id, len(replayed.episodes))
    assert [i["episode_index"] for i in items] == [e.index for e in replayed.episodes]
    for item, episode in zip(items, replayed.episodes, strict=True):
        assert item["source"] == "human"
        demo = server.get(f"/api/demonstrations/{item['episode_id']}")
        assert (demo["success"], demo["complete"]) == (episode.success, episode.complete)
        for name in TRAJECTORY_FIELDS:
            stored = np.asarray(demo["trajectory"][name])
            assert np.array_equal(stored, np.asarray(getattr(episode, name))), name
    return game


def verify_all(server: LiveServer) -> dict[str, Any]:
    """``demoshape verify`` on the server's database: every stored game replays bit for bit."""
    exe = Path(sys.executable).with_name("demoshape")
    out = subprocess.run(
        [str(exe), "verify", "--database", server.database, "--json"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    report = json.loads(out.stdout.strip().splitlines()[-1])
    assert report["failed"] == [], report
    return report


def hide(page: Page) -> None:
    """What a switch to another tab does to the page (headless Chromium never hides a page by itself)."""
    page.evaluate(
        """() => {
            Object.defineProperty(document, 'visibilityState', {configurable: true, get: () => 'hidden'});
            Object.defineProperty(document, 'hidden', {configurable: true, get: () => true});
            document.dispatchEvent(new Event('visibilitychange'));
        }"""
    )


def show(page: Page) -> None:
    page.evaluate(
        """() => {
            delete document.visibilityState;
            delete document.hidden;
            document.dispatchEvent(new Event('visibilitychange'));
        }"""
    )


def _pct(values: list[float], q: float) -> float:
    s = sorted(values)
    return s[min(len(s) - 1, math.floor(q * len(s)))]


def frame_report(frames: dict[str, Any]) -> dict[str, Any]:
    """rAF deltas and draw times, and how evenly the drawn bird advanced (stutter) while playing."""
    deltas = frames["deltas"]
    draw = frames["draw"]
    tick_rate = frames["tickRate"]
    # The bird moves 1 unit per tick, so between two frames it should advance delta * tick_rate / 1000.
    errors = []
    xs = frames["x"]
    for i in range(1, len(xs)):
        if xs[i] is not None and xs[i - 1] is not None:
            errors.append(abs((xs[i] - xs[i - 1]) - deltas[i] * tick_rate / 1000.0))
    return {
        "frames": len(deltas),
        "raf_ms": {
            "mean": round(statistics.fmean(deltas), 2),
            "p50": round(_pct(deltas, 0.5), 2),
            "p95": round(_pct(deltas, 0.95), 2),
            "p99": round(_pct(deltas, 0.99), 2),
            "max": round(max(deltas), 2),
        },
        "fps": round(1000.0 / statistics.fmean(deltas), 1),
        "draw_ms": {
            "mean": round(statistics.fmean(draw), 3),
            "p95": round(_pct(draw, 0.95), 3),
            "p99": round(_pct(draw, 0.99), 3),
            "max": round(max(draw), 3),
        },
        "bird_step_error_units": {
            "samples": len(errors),
            "p50": round(_pct(errors, 0.5), 3) if errors else None,
            "p95": round(_pct(errors, 0.95), 3) if errors else None,
            "max": round(max(errors), 3) if errors else None,
        },
    }
