"""A study participant's journey in real Chromium against a real server: a Prolific-style link, consent, play
driven by key presses, a reload in mid-game, completion; then a repeat visit blocked, bad links, screen-out.

Screenshots of each page go to ``artifacts/screenshots/issue12-studies/`` for the closing note.
"""

from __future__ import annotations

import shutil
import uuid
from pathlib import Path
from typing import Any

from playwright.sync_api import Browser, Page
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from tests.browser.driver import fly, hook, wait_phase
from tests.support.live import LiveServer

SHOTS = Path(__file__).resolve().parents[2] / "artifacts" / "screenshots" / "issue12-studies"  # for the notes


def shot(page: Page, screenshots: Path, name: str) -> None:
    page.screenshot(path=screenshots / name)
    SHOTS.mkdir(parents=True, exist_ok=True)
    shutil.copy(screenshots / name, SHOTS / name)


def make_study(server: LiveServer, **changes: Any) -> str:
    slug = f"study-{uuid.uuid4().hex[:8]}"
    body: dict[str, Any] = {
        "slug": slug,
        "name": "How people fly",
        "consent_text": (
            "We record your key presses and the game's states, under your Prolific id, for research on how "
            "people's play can teach a learning agent.\n\nYou can stop at any time; you can ask for your data "
            "to be deleted. Nothing is recorded before you agree."
        ),
        "rule": {"min_successes": 1},
        "completion": {"code": "C1A2B3", "url": "https://app.prolific.com/submissions/complete?cc=C1A2B3"},
        "screen_out": {"code": "SCR33N"},
    } | changes
    with server.client() as c:
        r = c.post("/api/studies", json=body, headers=server.researcher())
        assert r.status_code == 201, r.text
    return slug


def link(slug: str, pid: str | None) -> str:
    q = f"PROLIFIC_PID={pid}&" if pid is not None else ""
    return f"/study/{slug}?{q}STUDY_ID=6578abcd&SESSION_ID=sess{uuid.uuid4().hex[:8]}"


def study(page: Page, name: str) -> Any:
    return page.evaluate(f"window.demoshapeStudy.{name}")


def wait_stage(page: Page, stage: str, timeout: float = 20.0) -> None:
    page.wait_for_function(
        f"window.demoshapeStudy && window.demoshapeStudy.stage === {stage!r}", timeout=timeout * 1000
    )


def players(server: LiveServer) -> int:
    return int(server.get("/api/stats")["players"])


def consent_and_play(page: Page) -> None:
    page.check("#study-consent-box")
    page.click("#study-consent-submit")
    wait_stage(page, "playing")
    wait_phase(page, "ready")


def play_until_done(page: Page, games: int = 6) -> None:
    """Another game while the rule is not met (on a loaded machine the simple player may crash early); the page
    asks for completion by itself once the server's count meets the rule and a game is over."""
    for _ in range(games):
        try:
            wait_stage(page, "done", timeout=6)
            return
        except PlaywrightTimeout:
            if study(page, "me")["rule_met"]:
                continue
        wait_phase(page, "over")
        page.wait_for_timeout(700)  # the restart lock after a crash
        page.keyboard.press("Space")
        wait_phase(page, "playing")
        fly(page, 3)
    wait_stage(page, "done")


def test_a_participant_consents_plays_reloads_and_completes(
    page: Page, live_server: LiveServer, screenshots: Path
) -> None:
    slug = make_study(live_server, rule={"min_successes": 2})
    pid = uuid.uuid4().hex[:24]
    before = players(live_server)
    page.goto(link(slug, pid))
    wait_stage(page, "consent")
    assert page.text_content("#study-consent-version") == "(version 1)"
    assert "Nothing is recorded before you agree." in (page.text_content("#study-consent-text") or "")
    assert page.is_hidden("#screen-name")  # never a typed name
    shot(page, screenshots, "study-1-consent.png")
    page.keyboard.press("Space")  # a key on the consent page starts nothing
    page.click("#study-consent-submit")  # without the box ticked: a message, no request
    assert "tick the box" in (page.text_content("#study-consent-error") or "")
    assert players(live_server) == before, "nothing is recorded before consent"

    consent_and_play(page)
    assert players(live_server) == before + 1
    assert hook(page, "player") == pid
    first = study(page, "me")["participant_id"]
    page.keyboard.press("Space")  # the first game
    wait_phase(page, "playing")
    fly(page, 1, until="tick", tick=45)
    cut = hook(page, "gameId")

    page.reload()  # mid-game: the same participant comes back, without consenting again
    wait_stage(page, "playing")
    wait_phase(page, "ready")
    assert study(page, "me")["participant_id"] == first
    assert live_server.get(f"/api/games/{cut}")["status"] in ("ended", "over")
    assert players(live_server) == before + 1

    page.keyboard.press("Space")
    wait_phase(page, "playing")
    st = fly(page, 1, until="tube")
    while page.text_content("#study-progress-text") != "1/2 tubes":  # keep flying while the count comes in
        st = fly(page, 9, until="tick", tick=st["t"] + 2)
    shot(page, screenshots, "study-2-playing-with-progress.png")  # the server's count, in mid-game
    fly(page, 3)  # two more tubes (the rule is two), then let the bird fall
    play_until_done(page)
    assert page.text_content("#study-done-code") == "C1A2B3"
    assert page.get_attribute("#study-done-link", "href") == "https://app.prolific.com/submissions/complete?cc=C1A2B3"
    me = study(page, "me")
    assert me["status"] == "completed" and me["progress"]["successes"] >= 2 and me["progress"]["games"] >= 2
    shot(page, screenshots, "study-3-completed.png")

    page.reload()  # the code survives a reload
    wait_stage(page, "done")
    assert page.text_content("#study-done-code") == "C1A2B3"
    with live_server.client() as c:
        table = c.get(f"/api/studies/{slug}/participants?reveal=true", headers=live_server.researcher()).json()
        demos = c.get(f"/api/demonstrations?study={slug}&limit=500", headers=live_server.researcher()).json()
    assert [(r["panel"], r["status"]) for r in table["items"]] == [(pid, "completed")]
    row = table["items"][0]  # nothing counted twice: the count is the stored episodes, across both visits
    assert row["episodes"] == demos["total"] == len(row["outcomes"]) and row["games"] == me["progress"]["games"]
    assert row["successes"] == sum(d["success"] for d in demos["items"]) == me["progress"]["successes"]
    assert {d["player"] for d in demos["items"]} == {pid}


def test_repeat_visits_bad_links_and_screen_out(browser: Browser, live_server: LiveServer, screenshots: Path) -> None:
    slug = make_study(live_server)
    pid = uuid.uuid4().hex[:24]
    with browser.new_context(base_url=live_server.url, viewport={"width": 960, "height": 720}) as ctx:
        page = ctx.new_page()
        page.goto(link(slug, pid))
        wait_stage(page, "consent")
        consent_and_play(page)
        page.keyboard.press("Space")
        wait_phase(page, "playing")
        fly(page, 2)
        play_until_done(page)

    before = players(live_server)
    with browser.new_context(base_url=live_server.url, viewport={"width": 960, "height": 720}) as ctx:
        page = ctx.new_page()  # another browser: no stored token, the same panel id
        page.goto(link(slug, pid))
        wait_stage(page, "consent")
        page.check("#study-consent-box")
        page.click("#study-consent-submit")
        wait_stage(page, "blocked")
        assert study(page, "blockedCode") == "already_completed"
        assert "already completed" in (page.text_content("#study-blocked-text") or "")
        shot(page, screenshots, "study-4-repeat-blocked.png")

        page.goto(link(slug, None))
        wait_stage(page, "blocked")
        assert study(page, "blockedCode") == "missing_panel_id"
        assert "PROLIFIC_PID" in (page.text_content("#study-blocked-text") or "")
        shot(page, screenshots, "study-4b-missing-panel-id.png")
        page.goto(link(slug, "not%20an%20id"))
        wait_stage(page, "blocked")
        assert study(page, "blockedCode") == "invalid_panel_id"
        closed = make_study(live_server, open=False)
        page.goto(link(closed, uuid.uuid4().hex[:24]))
        wait_stage(page, "blocked")
        assert study(page, "blockedCode") == "study_closed"
        shot(page, screenshots, "study-4c-closed.png")
        response = page.goto(link("no-such-study", uuid.uuid4().hex[:24]))
        assert response is not None and response.status == 404
        wait_stage(page, "blocked")
        assert study(page, "blockedCode") == "not_found"
        assert players(live_server) == before, "no bad link records anything"

        idle = make_study(live_server, inactivity={"idle_seconds": 5, "max_idle_strikes": 1})
        page.goto(link(idle, uuid.uuid4().hex[:24]))
        wait_stage(page, "consent")
        consent_and_play(page)  # and then no key at all
        wait_stage(page, "screened", timeout=30)
        assert page.text_content("#study-screened-code") == "SCR33N"
        assert "no play" in (page.text_content("#study-screened-text") or "")
        assert study(page, "me")["screen_out_reason"] == "inactive"
        shot(page, screenshots, "study-5-screened-out.png")
