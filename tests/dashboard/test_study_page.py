"""The study dashboard in headless Chromium: participants by status, learning curves and the table from the server's
count, hashed panel ids by default, and the one-click export of the study's demonstrations."""

from __future__ import annotations

import asyncio
import hashlib
import shutil
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from playwright.sync_api import Page, expect

from demoshape.core.demonstrator import Demonstrator, Skill, view_of
from demoshape.core.demos_format import loads
from demoshape.core.flappy import Game, Physics
from demoshape.tools.play_client import open_game, recv
from tests.dashboard.test_dashboard_page import _errors
from tests.support.live import LiveServer

SHOTS = Path(__file__).resolve().parents[2] / "artifacts" / "screenshots" / "issue12-studies"  # for the notes


async def _play(url: str, tubes: int, seed: int) -> None:
    """One game by the perfect demonstrator, deciding on each state as it arrives: ended after ``tubes`` tubes
    (0: it never flaps, and crashes)."""
    ws, game = await open_game(url)
    mirror = Game(game["seed"], Physics.from_dict(game["physics"]))
    player = Demonstrator(seed, Skill(skill=1.0, miss=0.0, spurious=0.0), mirror.physics)
    async with ws:
        while True:
            msg = await recv(ws, 10.0)
            if msg["type"] == "over":
                break
            if msg["type"] != "state":
                continue
            mirror.tick(bool(msg["f"]))
            if tubes and mirror.tube >= tubes and not mirror.over:
                await ws.send('{"type":"end"}')
                tubes = -1
            elif tubes > 0 and not mirror.over and player.decide(view_of(mirror)):
                await ws.send('{"type":"flap"}')
        await asyncio.sleep(0.3)  # the last stored acknowledgements


def _join(server: LiveServer, slug: str, pid: str) -> dict[str, Any]:
    with server.client() as c:
        r = c.post(f"/api/studies/{slug}/participants", json={"panel": {"participant": pid}, "consent_version": 1})
        assert r.status_code == 201, r.text
        return r.json()


def test_study_dashboard_shows_participants_curves_and_exports(
    page: Page, dash_server: LiveServer, screenshots: Path
) -> None:
    errors = _errors(page)
    slug = f"dash-{uuid.uuid4().hex[:6]}"
    body = {
        "slug": slug,
        "name": "Dashboard study",
        "consent_text": "We record your play.",
        "rule": {"min_successes": 2},
        "completion": {"code": "DONE42"},
    }
    with dash_server.client() as c:
        assert c.post("/api/studies", json=body, headers=dash_server.researcher()).status_code == 201
    pids = [uuid.uuid4().hex[:24] for _ in range(3)]
    joined = [_join(dash_server, slug, pid) for pid in pids]
    for i, (p, games) in enumerate(zip(joined[:2], ((4, 3), (0, 2, 0, 5)), strict=True)):
        url = f"{dash_server.ws_url}?v=2&session={p['session']['session_id']}&token={p['session']['token']}"
        for g, tubes in enumerate(games):  # in a thread: Playwright's sync API keeps a loop running in this one
            with ThreadPoolExecutor(1) as pool:
                pool.submit(asyncio.run, _play(url, tubes, 10 * i + g)).result(60)
    with dash_server.client() as c:
        c.post(
            f"/api/studies/{slug}/participants/me/complete", headers={"Authorization": f"Bearer {joined[0]['token']}"}
        )
        table = c.get(f"/api/studies/{slug}/participants", headers=dash_server.researcher()).json()

    page.goto(f"/dashboard/study.html?slug={slug}")
    page.fill("#token", dash_server.token)
    page.click("form.token button")
    page.wait_for_function("document.querySelector('#fig-study-curves')?.data?.length >= 1")
    assert page.evaluate("document.querySelector('#fig-study-status').data[0].y") == [
        table["counts"][s] for s in ("consented", "playing", "completed", "screened_out", "withdrawn")
    ]
    curves = page.evaluate("document.querySelector('#fig-study-curves').data.map(t => [t.name, t.y])")
    expected = {r["panel"]: r["outcomes"] for r in table["items"] if r["outcomes"]}
    assert {name for name, _ in curves} == set(expected)
    for name, y in curves:
        wins = expected[name]
        assert y == [sum(wins[: i + 1]) / (i + 1) for i in range(len(wins))]
    hashed = hashlib.sha256(pids[0].encode()).hexdigest()[:12]
    expect(page.locator("#study-participants tbody tr")).to_have_count(3)
    expect(page.locator("#study-participants")).to_contain_text(hashed)
    assert pids[0] not in (page.text_content("#study-participants") or "")
    page.screenshot(path=screenshots / "study-6-dashboard.png", full_page=True)
    SHOTS.mkdir(parents=True, exist_ok=True)
    shutil.copy(screenshots / "study-6-dashboard.png", SHOTS / "study-6-dashboard.png")

    with page.expect_download() as dl:
        page.click("#study-export-jsonl")
    demos = loads(Path(dl.value.path()).read_text())
    assert {d.player for d in demos} == set(pids[:2])
    assert len(demos) == sum(r["episodes"] for r in table["items"])
    page.check("#study-reveal")
    expect(page.locator("#study-participants")).to_contain_text(pids[0])
    page.goto("/dashboard/study.html")
    expect(page.locator("main")).to_contain_text("Dashboard study")
    assert errors == []
