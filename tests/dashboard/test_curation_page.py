"""Curation in headless Chromium: an episode excluded from the demonstrations page (label controls, the label filter,
the audit entry), then an analysis built on a person's data who withdraws: its page shows the mark and recomputes."""

from __future__ import annotations

from pathlib import Path

from playwright.sync_api import Page, expect

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import dumps, from_game
from tests.dashboard.conftest import submit, wait_job
from tests.support.live import LiveServer

ANN = from_game(play(11, 12, max_ticks=1500), "game-curation-ann", "curation-ann", "human")
BOB = from_game(play(33, 34, max_ticks=1500), "game-curation-bob", "curation-bob", "human")


def _shot(page: Page, screenshots: Path, name: str) -> None:
    page.wait_for_timeout(300)
    page.screenshot(path=screenshots / f"dashboard-{name}.png", full_page=True)


def test_label_controls_and_a_withdrawn_analysis(page: Page, dash_server: LiveServer, screenshots: Path) -> None:
    with dash_server.client() as c:
        r = c.post("/api/demonstrations/import", content=dumps(ANN + BOB), headers=dash_server.researcher())
        assert r.status_code == 201, r.text
    page.goto("/dashboard/demos.html")
    page.fill("#token", dash_server.token)
    page.click("form.token button")
    page.select_option("#filter-player", "curation-bob")
    page.click("#filters button[type=submit]")
    target = BOB[0].episode_id
    button = page.locator(f"#demo-list button[data-label='{target}']")
    expect(button).to_be_visible()
    expect(page.locator("#demo-list .label-state").first).to_have_text("included")
    button.click()
    expect(page.locator("#label-target")).to_have_text(target)
    page.select_option("#label-excluded", "true")
    page.select_option("#label-quality", "poor")
    page.fill("#label-reason", "flapped at random <b>for fun</b>")
    page.fill("#label-actor", "lab-browser")
    page.click("#label-save")
    expect(page.locator("#label-note")).to_contain_text("Saved (audit entry")
    expect(page.locator(f"#demo-list button[data-label='{target}']")).to_have_count(0)  # included only: gone
    page.select_option("#filter-label", "excluded")
    page.click("#filters button[type=submit]")
    row = page.locator("#demo-list tbody tr")
    expect(row).to_have_count(1)
    expect(row.locator(".label-state")).to_have_text("excluded · poor")
    expect(row.locator(".label-state")).to_have_attribute("title", "flapped at random <b>for fun</b>")  # as text
    page.locator(f"#demo-list button[data-label='{target}']").click()
    _shot(page, screenshots, "demos-labels")
    with dash_server.client() as c:
        entry = c.get("/api/audit", headers=dash_server.researcher()).json()["items"][0]
    assert (entry["actor"], entry["target"]) == ("researcher:lab-browser", f"episode:{target}")
    assert entry["after"] == {"excluded": True, "quality": "poor", "reason": "flapped at random <b>for fun</b>"}

    job = submit(dash_server, "/api/analyses", {"name": "humans", "radii": [2], "filter": {"source": "human"}})
    assert wait_job(dash_server, job["id"])["status"] == "succeeded"
    analysis_id = job["links"]["analysis"].rsplit("/", 1)[1]
    with dash_server.client() as c:
        r = c.post("/api/withdrawals", json={"player": "curation-ann"}, headers=dash_server.researcher())
        assert r.status_code == 200 and r.json()["report"]["analyses_marked"] == 1, r.text
    page.goto(f"/dashboard/analysis.html?id={analysis_id}")
    notice = page.locator("#withdrawn-mark .banner.withdrawn")
    expect(notice).to_contain_text("Built on withdrawn data")
    expect(notice).to_contain_text(f"{sum(d.success for d in ANN)} of its episodes were withdrawn")
    expect(page.locator("table.kv")).to_contain_text("episodes excluded at selection")
    _shot(page, screenshots, "analysis-withdrawn")
    page.click("#recompute")
    expect(page.locator("#recompute-queued")).to_contain_text("Queued a new one")
    page.click("#recompute-queued a")
    expect(page.locator("#analysis-name")).to_have_text("humans (recomputed)")
    expect(page.locator("#withdrawn-mark .banner")).to_have_count(0)
    expect(page.locator("table.kv")).to_contain_text("recomputed from")

    with dash_server.client() as c:  # leave the shared server as the other dashboard tests expect it
        r = c.post("/api/withdrawals", json={"player": "curation-bob"}, headers=dash_server.researcher())
        assert r.status_code == 200
