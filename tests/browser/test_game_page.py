"""The game page in real headless Chromium against a real server: play, record, replay, faults."""

from __future__ import annotations

import json
import time
from itertools import pairwise
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import Browser, Dialog, Page, ViewportSize, expect

from tests.browser.conftest import ARTIFACTS, PAUSE_TIMEOUT
from tests.browser.driver import (
    check_replays,
    enter_name,
    fly,
    frame_report,
    hide,
    hook,
    open_page,
    show,
    stored_episodes,
    verify_all,
    wait_phase,
)
from tests.support.live import LiveServer

ARM_MASH_AT_CRASH = """() => {
  window.demoshapeMash = new Promise(resolve => {
    if (window.demoshape.phase !== "playing") {
      resolve("armed while " + window.demoshape.phase + ", not while playing");
      return;
    }
    const giveUp = performance.now() + 60000;
    const check = () => {
      if (performance.now() > giveUp) {
        resolve("no crash within 60 s: " + window.demoshape.phase);
        return;
      }
      if (window.demoshape.phase === "over") {
        window.dispatchEvent(new KeyboardEvent("keydown", {code: "Space", key: " "}));
        resolve(window.demoshape.phase);
      } else {
        requestAnimationFrame(check);
      }
    };
    check();
  });
}"""
"""Presses Space in the very frame the page shows "over": armed in the page while the game is still playing, so
that no round trip of the test (which can take longer than the restart lock on a loaded machine) comes between
the crash and the key."""


def _unique(name: str) -> str:
    return f"{name}-{time.monotonic_ns() % 10**9}"


def test_play_record_replay_and_restart(page: Page, live_server: LiveServer, screenshots: Path) -> None:
    open_page(page, live_server)
    page.wait_for_timeout(200)
    page.screenshot(path=screenshots / "1-name-entry.png")
    player = _unique("Ada")
    enter_name(page, player)
    expect(page.locator("#hud-player")).to_have_text(player)
    page.wait_for_timeout(300)
    page.screenshot(path=screenshots / "2-ready.png")

    # game 1: played by a simple controller pressing Space, measured by the page itself (no screenshots,
    # which stall the frame loop)
    page.keyboard.press("Space")
    wait_phase(page, "playing")
    page.evaluate("window.demoshape.resetFrames()")
    first = hook(page, "gameId")
    last = fly(page, tubes=3)
    frames = page.evaluate("window.demoshape.frames()")
    over = hook(page, "lastOver")
    assert over["game_id"] == first and over["reason"] == "crashed"
    assert last["over"] == "crashed" and over["successes"] == last["k"]
    expect(page.locator("#over-score")).to_have_text(str(last["k"]))

    # what the page counted is what the server stored, and the stored game replays exactly
    page.wait_for_function(f"window.demoshape.counts.recorded === {over['episodes']}")
    assert hook(page, "counts") == {"recorded": over["episodes"], "succeeded": over["successes"]}
    expect(page.locator("#count-recorded")).to_have_text(str(over["episodes"]))
    expect(page.locator("#count-succeeded")).to_have_text(str(over["successes"]))
    game = check_replays(live_server, first)
    assert game["status"] == "over" and game["end_reason"] == "crashed"

    report = frame_report(frames)
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "frame_times.json").write_text(json.dumps(report, indent=2))
    print("\nframe times while playing:", json.dumps(report))
    assert report["frames"] > 50  # about a second: a loaded machine can crash the simple player early
    # medians: a page that drew only the 30 Hz states would show rAF ~33 ms and steps off by ~0.5 units in most
    # frames; a machine under load stalls a few frames (and the server's ticks), which shows only in the tail
    assert report["raf_ms"]["p50"] < 25, report  # the display's rate (60 Hz here), not the 30 Hz ticks
    assert report["draw_ms"]["p95"] < 8, report
    assert report["bird_step_error_units"]["p50"] < 0.1, report

    # game 2: one key restarts; the overlay switches on with B and off with the checkbox
    page.wait_for_timeout(700)
    page.keyboard.press("Space")
    wait_phase(page, "playing")
    second = hook(page, "gameId")
    assert second != first
    # keys mashed right at this game's crash must not restart: armed now, at its start, while the bird certainly
    # flies (a test call made after the crash can come later than the restart lock on a loaded machine)
    page.evaluate(ARM_MASH_AT_CRASH)
    fly(page, tubes=1, until="tube")
    page.screenshot(path=screenshots / "3-playing.png")
    page.keyboard.press("b")
    assert hook(page, "overlay") is True
    expect(page.locator("#overlay-toggle")).to_be_checked()
    fly(page, tubes=2, until="tube")
    page.screenshot(path=screenshots / "4-overlay-on.png")
    page.locator("#overlay-toggle").uncheck()
    assert hook(page, "overlay") is False
    fly(page, tubes=2)
    assert page.evaluate("window.demoshapeMash") == "over"
    assert hook(page, "lastOver")["game_id"] == second
    page.wait_for_timeout(300)
    page.screenshot(path=screenshots / "5-game-over.png")
    check_replays(live_server, second)

    items = live_server.get("/api/demonstrations", player=player, limit=500)
    page.wait_for_function(f"window.demoshape.counts.recorded === {items['total']}")
    assert hook(page, "counts")["succeeded"] == sum(i["success"] for i in items["items"])
    verify_all(live_server)
    assert page.demoshape_errors == []  # type: ignore[attr-defined]  # set by open_page


def test_reconnects_after_the_server_drops_the_socket(page: Page, live_server: LiveServer, screenshots: Path) -> None:
    open_page(page, live_server)
    player = _unique("Grace")
    enter_name(page, player)
    page.keyboard.press("Space")
    wait_phase(page, "playing")
    cut = hook(page, "gameId")
    fly(page, tubes=1, until="tube")
    if hook(page, "phase") == "over":  # crashed at the first tube: play on in a new game
        page.wait_for_timeout(700)
        page.keyboard.press("Space")
        wait_phase(page, "playing")
        cut = hook(page, "gameId")
    page.wait_for_timeout(300)  # the first episode's acknowledgement may arrive, or not

    live_server.stop()  # SIGTERM: the server closes every play socket and stores the games in flight
    wait_phase(page, "disconnected", timeout=10)
    expect(page.locator("#screen-disconnected")).to_contain_text("Connection lost")
    expect(page.locator("#disconnected-text")).to_contain_text("Reconnecting in")
    expect(page.locator("#conn-text")).to_have_text("offline")
    page.wait_for_timeout(200)
    page.screenshot(path=screenshots / "6-disconnected.png")
    time.sleep(1.0)
    live_server.start()

    wait_phase(page, "ready", timeout=20)  # backoff: 0.5 s, 1 s, 2 s, ... until the server answers
    assert hook(page, "reconnects") == 1
    expect(page.locator("#banner")).to_contain_text("Back online")
    game = check_replays(live_server, cut)
    assert game["end_reason"] == "server_stopped"  # told so before the socket closed (1001), not "disconnected"
    assert hook(page, "lastOver")["reason"] == "server_stopped"
    last = live_server.get("/api/demonstrations", game_id=cut, limit=500)["items"][-1]
    assert (last["success"], last["complete"]) == (False, False)

    page.keyboard.press("Space")
    wait_phase(page, "playing")
    fresh = hook(page, "gameId")
    assert fresh != cut
    fly(page, tubes=0)
    check_replays(live_server, fresh)
    # the cut game's acknowledgements never arrived; the page counted its episodes over REST
    total = live_server.get("/api/demonstrations", player=player, limit=500)["total"]
    page.wait_for_function(f"window.demoshape.counts.recorded === {total}", timeout=10_000)
    succeeded = live_server.get("/api/demonstrations", player=player, success=True)["total"]
    assert hook(page, "counts")["succeeded"] == succeeded
    verify_all(live_server)


def _settled_tick(page: Page, quiet_ms: int = 500, timeout: float = 10.0) -> int:
    """The game's tick once no state has come for ``quiet_ms``; fails if states keep coming (still ticking)."""
    deadline = time.monotonic() + timeout
    t = hook(page, "state")["t"]
    while time.monotonic() < deadline:
        page.wait_for_timeout(quiet_ms)
        now = hook(page, "state")["t"]
        if now == t:
            return int(t)
        t = now
    raise AssertionError(f"the game kept ticking for {timeout} s after the page paused it")


def test_hidden_tab_pauses_and_a_long_absence_ends_the_game(
    page: Page, live_server: LiveServer, screenshots: Path
) -> None:
    open_page(page, live_server)
    enter_name(page, _unique("Hedy"))
    page.keyboard.press("Space")
    wait_phase(page, "playing")
    game_id = hook(page, "gameId")
    fly(page, tubes=9, until="tick", tick=30)  # before the first tube: no crash yet

    hide(page)
    wait_phase(page, "paused")
    t = _settled_tick(page)  # states the server sent before it read `pause` may still be on their way
    page.wait_for_timeout(1000)
    assert hook(page, "state")["t"] == t, "the server kept ticking a hidden game"
    show(page)
    expect(page.locator("#screen-paused")).to_be_visible()
    page.screenshot(path=screenshots / "7-paused.png")
    page.keyboard.press("Space")
    wait_phase(page, "resuming")
    expect(page.locator("#paused-hint")).to_contain_text("Carrying on in")
    assert hook(page, "state")["t"] == t  # still paused on the server during the countdown
    wait_phase(page, "playing")
    fly(page, tubes=9, until="tick", tick=t + 5)

    hide(page)  # and stay away longer than the server's pause timeout
    wait_phase(page, "over", timeout=PAUSE_TIMEOUT + 30)  # the server's 1 s housekeeping, on a busy machine
    assert hook(page, "lastOver")["reason"] == "pause_timeout"
    expect(page.locator("#over-reason")).to_contain_text("hidden too long")
    show(page)
    game = check_replays(live_server, game_id)
    assert game["end_reason"] == "pause_timeout"
    last = stored_episodes(live_server, game_id, 1)[-1]
    assert (last["success"], last["complete"]) == (False, False)


def test_a_name_with_html_is_shown_as_text(page: Page, live_server: LiveServer) -> None:
    dialogs: list[str] = []
    requests: list[str] = []

    def on_dialog(d: Dialog) -> None:
        dialogs.append(d.message)
        d.dismiss()

    page.on("dialog", on_dialog)
    page.on("request", lambda r: requests.append(r.url))
    open_page(page, live_server)
    name = "<img src=x onerror=alert(1)>"
    enter_name(page, name)
    expect(page.locator("#hud-player")).to_have_text(name)
    assert page.locator("#hud-player img").count() == 0
    assert page.locator("img").count() == 0
    assert hook(page, "player") == name
    page.wait_for_timeout(300)
    assert dialogs == []
    # everything the page loads comes from demoshape itself: no CDN, playable offline
    origin = live_server.url.replace("http://", "")
    assert requests and all(u.split("://", 1)[1].startswith(origin + "/") for u in requests), requests
    assert {u.rsplit("/", 1)[-1] for u in requests} >= {"", "style.css", "game.js", "render.js"}


def test_server_errors_are_shown_in_words(page: Page, live_server: LiveServer) -> None:
    open_page(page, live_server)
    page.click("#name-submit")
    expect(page.locator("#name-error")).to_contain_text("enter a name")
    enter_name(page, _unique("Emmy"))
    page.evaluate("window.demoshape.send({type: 'pause'})")  # no game yet
    expect(page.locator("#banner")).to_contain_text("no game running")
    page.evaluate("window.demoshape.send({type: 'warp'})")
    expect(page.locator("#banner")).to_contain_text("unknown message type 'warp'")
    assert [e["code"] for e in hook(page, "errors")] == ["no_game", "unknown_type"]
    assert hook(page, "phase") == "ready"


@pytest.mark.parametrize("viewport", [{"width": 390, "height": 780}])
def test_phone_tap_flaps_and_the_canvas_is_crisp(
    browser: Browser, live_server: LiveServer, screenshots: Path, viewport: ViewportSize
) -> None:
    context = browser.new_context(viewport=viewport, device_scale_factor=3, has_touch=True, is_mobile=True)
    try:
        page = context.new_page()
        open_page(page, live_server)
        enter_name(page, _unique("Tap"))
        css_w, css_h = hook(page, "canvas")["css"]
        px_w, px_h = hook(page, "canvas")["px"]
        assert (px_w, px_h) == (round(css_w * 3), round(css_h * 3))
        assert css_w <= viewport["width"] and css_h <= viewport["height"]
        page.locator("#game").tap()
        wait_phase(page, "playing")
        flaps = 0
        deadline = time.monotonic() + 8
        while hook(page, "state")["t"] < 60 and time.monotonic() < deadline:
            st = hook(page, "state")
            if st["y"] < st["m"] and st["v"] < 0:
                page.locator("#game").tap()
                flaps += 1
            time.sleep(0.01)
        assert flaps > 0
        page.screenshot(path=screenshots / "8-phone-playing.png")
        wait_phase(page, "over", timeout=15)
        check_replays(live_server, hook(page, "gameId"))
    finally:
        context.close()


# --- prediction (protocol v2) ------------------------------------------------------------------------------

SHOTS = Path(__file__).resolve().parents[2] / "artifacts" / "screenshots" / "issue10-prediction"  # for the notes

PRESS_WHILE_FALLING = """() => new Promise(resolve => {
  const h = window.demoshape;
  const giveUp = performance.now() + 10000;
  let prev = null;
  const wait = () => {
    const d = h.drawn;
    if (performance.now() > giveUp) { resolve({failed: h.phase, drawn: d, state: h.state}); return; }
    const next = h.predicted && h.tubes.find((t) => t[0] === h.predicted.k);
    const aim = next ? next[2] : 100;  // below the next window's middle and falling: a flap keeps it alive
    if (h.phase === "playing" && d && prev && d.v < 0 && d.y < prev.y && d.y < aim && h.state.t > 8) {
      const before = h.drawn;
      const flaps = h.stamps.length;
      const sent = performance.now();
      window.dispatchEvent(new KeyboardEvent("keydown", {code: "Space", key: " "}));
      if (h.stamps.length === flaps) { prev = null; requestAnimationFrame(wait); return; }  // this tick flapped
      const stamp = h.stamps[h.stamps.length - 1];
      requestAnimationFrame(() => {  // the page's own frame callback runs first: this sees the frame drawn
        const next = h.drawn;
        const drawnMs = performance.now() - sent;
        const poll = () => h.state.a >= stamp
          ? resolve({before, next, stamp, drawnMs, ackMs: performance.now() - sent})
          : setTimeout(poll, 2);
        poll();
      });
      return;
    }
    prev = d;
    requestAnimationFrame(wait);
  };
  wait();
})"""


def _start(page: Page, url: str, name: str) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{url}/")
    wait_phase(page, "name")
    enter_name(page, _unique(name))
    page.keyboard.press("Space")
    wait_phase(page, "playing")
    page.demoshape_errors = errors  # type: ignore[attr-defined]


def test_prediction_draws_the_flap_in_the_next_frame_over_a_slow_network(page: Page, live_server: LiveServer) -> None:
    """100 ms each way: the server's answer takes a round trip and more, yet the drawn bird rises in the very
    next frame; with a constant delay inside the window nothing is mispredicted, and the stored game's flaps are
    exactly the ticks the page stamped."""
    from demoshape.tools.delay_proxy import Delay, DelayProxy

    SHOTS.mkdir(parents=True, exist_ok=True)
    with DelayProxy(live_server.port, Delay(100.0)) as proxy:
        _start(page, proxy.url, "Far")
        results: list[dict[str, Any]] = []
        deadline = time.monotonic() + 60
        while len(results) < 3 and time.monotonic() < deadline:
            r = page.evaluate(PRESS_WHILE_FALLING)
            if "failed" in r:  # the bird hit a tube (the simple aim is no player): play on in a new game
                assert r["failed"] == "over", r
                page.wait_for_timeout(700)
                page.keyboard.press("Space")
                wait_phase(page, "playing")
                continue
            results.append(r)
        assert len(results) == 3
        page.screenshot(path=SHOTS / "prediction-100ms-one-way.png")
        for r in results:
            assert r["next"]["y"] > r["before"]["y"], r  # rising in the frame after the key
            assert r["drawnMs"] < 100, r  # one frame (a loaded machine's frames are slow)
            assert r["ackMs"] > 200, r  # while the server's acknowledgement took a round trip and more
        game_id = hook(page, "gameId")
        stamps = hook(page, "stamps")
        if hook(page, "phase") == "playing":
            page.evaluate("window.demoshape.send({type: 'end'})")
        wait_phase(page, "over")
        assert hook(page, "mispredictions") == 0 and hook(page, "confirmed") > 20
    game = check_replays(live_server, game_id)
    assert game["flap_ticks"] == stamps  # applied at the ticks the player saw, a round trip late
    # each flap but the start's reached the server a round trip after its tick: applied there, by re-simulation
    assert game["meta"]["rewinds"] == len(stamps) - 1 and game["meta"]["late_flaps"] == 0
    assert page.demoshape_errors == []  # type: ignore[attr-defined]


def test_a_flap_beyond_the_window_is_a_misprediction_corrected_smoothly(page: Page, live_server: LiveServer) -> None:
    """A flap stamped too far back (sent here by hand) is applied by the server at its own tick: the page did
    not predict it, sees the difference in the next state, re-simulates from it and glides there; the count
    reaches the stored game's metadata."""
    SHOTS.mkdir(parents=True, exist_ok=True)
    _start(page, live_server.url, "Wrong")
    page.wait_for_function("window.demoshape.state && window.demoshape.state.t > 20")
    page.evaluate("window.demoshape.resetFrames()")
    before = hook(page, "drawn")
    page.evaluate("window.demoshape.send({type: 'flap', t: 1})")  # stamps only grow: 1 > the start flap's 0
    page.wait_for_function("window.demoshape.corrections > 0", timeout=5000)
    page.wait_for_timeout(40)
    page.screenshot(path=SHOTS / "correction-mid-blend.png")
    assert hook(page, "mispredictions") >= 1
    page.wait_for_timeout(300)
    after = hook(page, "drawn")
    assert after["y"] > before["y"] - 10  # the server's flap is followed: the bird rose instead of falling
    frames = page.evaluate("window.demoshape.frames()")
    dy = hook(page, "lastCorrection")["dy"]
    assert abs(dy) > 1.0  # a visible correction: the page had drawn the bird falling
    offsets = [b for b in frames["blend"] if b]
    # not a jump: the drawn bird glides from the old path to the new over several frames, the offset fading
    assert len(offsets) >= 3 and abs(offsets[0]) <= abs(dy), offsets
    assert all(abs(b1) <= abs(b0) for b0, b1 in pairwise(offsets)), offsets
    game_id = hook(page, "gameId")
    wait_phase(page, "over", timeout=20)
    game = check_replays(live_server, game_id)
    assert game["meta"]["late_flaps"] == 1
    assert game["meta"]["client"]["mispredictions"] >= 1 and game["meta"]["client"]["corrections"] >= 1


def test_a_flap_that_crosses_the_over_shows_no_banner(page: Page, live_server: LiveServer) -> None:
    """The race of the old page: a key pressed as the game ended reaches the server after it; the server says
    flap_ignored (harmless) and the Game over card stays clean (it used to carry a red "no game running")."""
    SHOTS.mkdir(parents=True, exist_ok=True)
    _start(page, live_server.url, "Late")
    wait_phase(page, "over", timeout=20)
    page.evaluate("window.demoshape.send({type: 'flap', t: 999})")  # what the late key sends, in flight
    page.wait_for_function("window.demoshape.quietErrors === 1")
    page.wait_for_timeout(300)
    assert [e["code"] for e in hook(page, "errors")] == ["flap_ignored"]
    expect(page.locator("#banner")).to_be_hidden()
    expect(page.locator("#screen-over")).to_be_visible()
    page.screenshot(path=SHOTS / "late-flap-no-banner.png")
