"""The sweep page in headless Chromium: a finished sweep's parallel coordinates (settings -> scorecard metrics),
the sortable table with intervals and the links to each cell's run, and the list of sweeps."""

from __future__ import annotations

from pathlib import Path

from playwright.sync_api import Page, expect

from tests.dashboard.conftest import submit, wait_job
from tests.dashboard.test_dashboard_page import _errors, _shot
from tests.support.live import LiveServer


def test_sweep_page_plots_sorts_and_links(page: Page, dash_server: LiveServer, screenshots: Path) -> None:
    errors = _errors(page)
    base = {"maze": "cliff-walk", "conditions": ["none", "reward-only"], "runs": 4, "episodes": 10}
    body = {"name": "alpha x epsilon", "base": base, "grid": {"alpha": [0.1, 0.4], "epsilon": [0.0, 0.2]}}
    job = wait_job(dash_server, submit(dash_server, "/api/sweeps", body)["id"])
    assert job["status"] == "succeeded", job["error"]
    sweep_id = job["links"]["sweep"].rsplit("/", 1)[1]
    with dash_server.client() as c:
        doc = c.get(job["links"]["sweep"], headers=dash_server.researcher()).json()

    page.goto(f"/dashboard/sweep.html?id={sweep_id}")
    page.fill("#token", dash_server.token)
    page.click("form.token button")
    page.wait_for_function("document.querySelector('#fig-sweep')?.data?.[0]?.type === 'parcoords'")
    dims = page.evaluate("document.querySelector('#fig-sweep').data[0].dimensions.map(d => [d.label, d.values])")
    labels = [d[0] for d in dims]
    assert labels[:2] == ["alpha", "epsilon"] and "AUC gain" in labels and "IQM" in labels
    assert sorted(zip(dims[0][1], dims[1][1], strict=True)) == sorted(
        (c["settings"]["alpha"], c["settings"]["epsilon"]) for c in doc["cells"]
    )
    # the plotted metric is the cell's summary: `none` (the condition shown) against reward-only
    expect(page.locator("#sweep-condition")).to_have_value("none")
    gains = {
        (c["settings"]["alpha"], c["settings"]["epsilon"]): c["summary"]["conditions"][0]["auc_gain"]
        for c in doc["cells"]
    }
    auc = dims[labels.index("AUC gain")][1]
    assert [gains[(a, e)] for a, e in zip(dims[0][1], dims[1][1], strict=True)] == auc

    rows = page.locator("#sweep-cells tbody tr")
    expect(rows).to_have_count(4)
    page.click("#sweep-cells th:has-text('AUC gain')")  # sort: largest first
    expect(page.locator("#sweep-cells th:has-text('AUC gain')")).to_contain_text("▼")
    shown = [float(t.replace(",", "")) for t in page.locator("#sweep-cells tbody tr td:nth-child(4)").all_inner_texts()]
    assert shown == sorted(shown, reverse=True) and len(shown) == 4
    assert shown[0] == round(max(gains.values()))
    links = page.locator("#sweep-cells tbody a")
    expect(links).to_have_count(4)
    assert {links.nth(i).get_attribute("href") for i in range(4)} == {
        f"run.html?id={c['run_id']}" for c in doc["cells"]
    }
    _shot(page, screenshots, "sweep")
    links.first.click()
    page.wait_for_url("**/run.html?id=*")

    page.goto("/dashboard/sweep.html")
    expect(page.locator(f"#sweep-list a[href='sweep.html?id={sweep_id}']")).to_have_text("alpha x epsilon")
    assert errors == [], errors
