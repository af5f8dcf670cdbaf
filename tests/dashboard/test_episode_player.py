"""The episode player in headless Chromium against a live server: bot games played through the real protocol,
opened by a tick-addressed link, stepped and scrubbed (the shown state is the stored one, bit for bit), browsed
with the filter and next / previous, and a stored state tampered with in the database is flagged."""

from __future__ import annotations

import struct
import subprocess
import sys
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest
from playwright.sync_api import Page, expect
from sqlalchemy import select

from demoshape.storage.db import make_engine, make_sessionmaker
from demoshape.storage.models import EpisodeRecord
from tests.support.live import LiveServer

SHOTS = Path(__file__).resolve().parents[2] / "artifacts" / "screenshots" / "issue10-player"  # for the notes
PLAYER = "replay-bot"


@pytest.fixture(scope="module")
def games(dash_server: LiveServer) -> list[str]:
    """Three bot games played through the real server (the ``demoshape bot`` command), ids by first episode."""
    done = subprocess.run(
        [sys.executable, "-m", "demoshape.cli", "bot", "--server", dash_server.url, "--games", "3",
         "--concurrency", "3", "--player", PLAYER, "--skill", "0.9", "--max-ticks", "1200", "--json"],
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    with httpx.Client(base_url=dash_server.url, timeout=10) as c:
        items = c.get(
            "/api/demonstrations", params={"player": PLAYER, "limit": 500}, headers=dash_server.researcher()
        ).json()["items"]
    ticks: dict[str, int] = {}
    for i in items:
        ticks[i["game_id"]] = max(ticks.get(i["game_id"], 0), i["start_tick"] + i["length"] - 1)
    assert len(ticks) == 3
    return sorted(ticks, key=lambda g: -ticks[g])  # the longest first


def _stored(server: LiveServer, game_id: str) -> dict[int, dict[str, Any]]:
    """The stored states by tick (the later episode's on a passing state), as the API gives them."""
    with httpx.Client(base_url=server.url, timeout=10) as c:
        doc = c.get(f"/api/dashboard/games/{game_id}/replay", headers=server.researcher()).json()
    out: dict[int, dict[str, Any]] = {}
    for e in sorted(doc["episodes"], key=lambda e: e["index"]):
        tr = e["trajectory"]
        for i, t in enumerate(tr["t"]):
            out[t] = {name: tr[name][i] for name in tr} | {"episode": e["index"]}
    return out


def _login(page: Page, server: LiveServer, url: str) -> None:
    page.goto("/dashboard/player.html")
    page.fill("#token", server.token)
    page.click("form.token button")
    page.goto(url)
    page.wait_for_function("window.player && window.player.loaded")


def _shown(page: Page) -> dict[str, Any]:
    return page.evaluate("() => ({tick: player.tick, stored: player.stored, replayed: player.replayed})")


def _same(shown: dict[str, Any], want: dict[str, Any]) -> None:
    for name in ("t", "x", "y", "v", "flap", "dx", "dy", "episode"):
        assert struct.pack("<d", shown[name]) == struct.pack("<d", want[name]), name


def test_a_link_steps_scrubs_and_shows_the_stored_state(page: Page, dash_server: LiveServer, games: list[str]) -> None:
    gid = games[0]
    stored = _stored(dash_server, gid)
    assert max(stored) > 200, "the longest bot game is too short to step through"
    _login(page, dash_server, f"/dashboard/player.html#game={gid}&t=123")
    expect(page.locator("#tick")).to_have_text("123")
    expect(page.locator("#mismatch")).to_be_hidden()
    shown = _shown(page)
    assert shown["tick"] == 123
    _same(shown["stored"], stored[123])
    _same(shown["replayed"], stored[123])
    page.click("#step-forward")
    page.click("#step-forward")
    page.click("#step-back")
    expect(page.locator("#tick")).to_have_text("124")
    _same(_shown(page)["replayed"], stored[124])
    assert page.evaluate("location.hash") == f"#game={gid}&t=124"
    # the counting state and the five readings are shown for the tick
    expect(page.locator("#readout tr[data-field='dy'] td.replayed")).to_have_text(f"{stored[124]['dy']:.4f}")
    expect(page.locator("#readout tr[data-field^='beacon']")).to_have_count(5)
    last = max(stored)
    page.locator("#scrub").fill(str(last - 5))
    expect(page.locator("#tick")).to_have_text(str(last - 5))
    _same(_shown(page)["replayed"], stored[last - 5])
    page.select_option("#speed", "0.25")
    page.fill("#scrub", "0")
    page.click("#play")
    page.wait_for_function("player.tick >= 2", timeout=20_000)
    page.click("#play")
    paused = page.evaluate("player.tick")
    page.wait_for_timeout(500)
    assert page.evaluate("[player.playing, player.tick, player.speed]") == [False, paused, 0.25]
    page.select_option("#speed", "8")
    page.click("#play")  # 240 ticks a second: to the end, where it stops by itself
    page.wait_for_function(f"!player.playing && player.tick === {last}", timeout=30_000)
    page.screenshot(path=SHOTS / "player-game.png", full_page=True)
    # every tick of the game agrees with the stored one (what the warning would list)
    assert page.evaluate("player.mismatches.length") == 0


def test_browsing_with_a_filter_and_next_previous(page: Page, dash_server: LiveServer, games: list[str]) -> None:
    _login(page, dash_server, f"/dashboard/player.html#episode={games[1]}:0")
    page.select_option("#pick-player", PLAYER)
    page.select_option("#pick-success", "false")
    expect(page.locator("#browse-where")).to_contain_text("1 of 3 matching episodes")
    # the filter moves the player to the first match: the failure committed first, of whichever game crashed first
    page.wait_for_function(f"player.episodeId && player.episodeId !== {games[1] + ':0'!r}")
    expect(page.locator("#readout-episode")).to_contain_text("failed")
    first = page.evaluate("player.episodeId")
    page.click("#next-episode")
    expect(page.locator("#browse-where")).to_contain_text("2 of 3")
    page.wait_for_function(f"player.episodeId !== {first!r}")
    second = page.evaluate("player.episodeId")
    assert second.split(":")[0] != first.split(":")[0]  # one failed episode per game
    start, end = page.evaluate("player.range")
    assert page.evaluate("player.tick") == start and end > start
    expect(page.locator("#readout-episode")).to_contain_text("failed")
    page.click("#prev-episode")
    page.wait_for_function(f"player.episodeId === {first!r}")
    page.screenshot(path=SHOTS / "player-browse.png", full_page=True)


def test_a_tampered_stored_state_is_flagged_with_its_tick(
    page: Page, dash_server: LiveServer, games: list[str]
) -> None:
    gid = games[2]
    engine = make_engine(dash_server.database)
    with make_sessionmaker(engine).begin() as db:
        e = db.scalars(select(EpisodeRecord).where(EpisodeRecord.game_id == gid, EpisodeRecord.index == 0)).one()
        y = np.frombuffer(e.y, "<f8").copy()
        y[7] += 0.5
        e.y = y.astype("<f8").tobytes()
        tick = int(np.frombuffer(e.t, "<i8")[7])
    engine.dispose()
    _login(page, dash_server, f"/dashboard/player.html#game={gid}&t=0")
    expect(page.locator("#mismatch")).to_be_visible()
    expect(page.locator("#mismatch")).to_contain_text(f"tick {tick}")
    assert page.evaluate("player.mismatches.map(m => [m.tick, m.field])") == [[tick, "y"]]
    page.click("#goto-mismatch")
    expect(page.locator("#tick")).to_have_text(str(tick))
    expect(page.locator("#readout tr[data-field='y']")).to_have_class("disagree")
    page.screenshot(path=SHOTS / "player-tampered.png", full_page=True)
