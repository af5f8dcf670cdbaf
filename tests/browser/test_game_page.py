"""The game page in real headless Chromium against a real server: play, record, replay, faults."""

from __future__ import annotations

import json
import time
from pathlib import Path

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
    assert game["end_reason"] in ("disconnected", "server_stopped")  # uvicorn closes sockets first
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
    page.evaluate("window.demoshape.send({type: 'flap'})")  # no game yet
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
