"""The dashboards in headless Chromium against a live server with its job worker: the token, an analysis and a
run submitted from the forms, the progress bar to 100 %, the curves drawn, and two runs compared."""

from __future__ import annotations

from pathlib import Path

from playwright.sync_api import ConsoleMessage, Page, expect

from demoshape.core.configs import AgentSettings, AnalysisSettings, LearningSettings, StudyConfig
from demoshape.core.settings_spec import specs
from tests.dashboard.conftest import submit, wait_job
from tests.support.live import LiveServer


def _traces(page: Page, figure: str) -> int:
    return page.evaluate(f"(document.querySelector('#fig-{figure}').data || []).length")


def _drawn(page: Page, *figures: str) -> None:
    """Wait until every one of these figures has traces."""
    test = " && ".join(f"document.querySelector('#fig-{f}')?.data?.length > 0" for f in figures)
    page.wait_for_function(test)


def _errors(page: Page) -> list[str]:
    errors: list[str] = []

    def on_console(msg: ConsoleMessage) -> None:
        if msg.type == "error" and not msg.text.startswith("Failed to load resource"):  # the 401s before the token
            errors.append(msg.text)

    page.on("console", on_console)
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    return errors


def _shot(page: Page, screenshots: Path, name: str) -> None:
    page.wait_for_timeout(300)
    page.screenshot(path=screenshots / f"dashboard-{name}.png", full_page=True)


def test_token_forms_progress_curves_and_compare(page: Page, dash_server: LiveServer, screenshots: Path) -> None:
    errors = _errors(page)
    page.goto("/dashboard/")
    # without the token the researcher parts say what is missing
    expect(page.locator("#auth-banner")).to_contain_text("needs the researcher token")
    expect(page.locator("#stat-episodes")).not_to_have_text("0")
    page.fill("#token", "wrong")
    page.click("form.token button")
    expect(page.locator("#auth-banner")).to_contain_text("did not accept")
    page.fill("#token", dash_server.token)
    page.click("form.token button")
    expect(page.locator("#auth-banner")).to_be_hidden()
    page.wait_for_function("document.querySelector('#fig-success-over-time').data?.length > 0")

    # an analysis from the form, followed to the end
    page.click("nav >> text=Analyses")
    expect(page.locator("#a-radii")).to_have_value(
        ", ".join(f"{r:g}" for r in specs(AnalysisSettings)["radii"].default)
    )
    page.fill("#a-name", "bots <b>r=2</b>")
    page.fill("#a-radii", "0, 2")
    # the agent space and L choices: a fieldset built from the schema, with the domain's defaults
    expect(page.locator("#a-l-model")).to_have_value(specs(AgentSettings)["l_model"].default)
    expect(page.locator("#a-cv-folds")).to_have_value(str(specs(AgentSettings)["cv_folds"].default))
    page.select_option("#a-l-model", "nnls")
    page.fill("#a-distance-unit", "10")
    page.click("#a-submit")
    expect(page.locator("#a-status .progress")).to_have_attribute("aria-valuenow", "100", timeout=60_000)
    page.click("#a-result-link")
    expect(page.locator("#analysis-name")).to_have_text("bots <b>r=2</b>")  # text, not markup
    expect(page.locator("table.kv")).to_contain_text("nnls")  # the choices are recorded and shown
    expect(page.locator("#coefficients")).to_contain_text("CV R^2")
    _drawn(page, "analysis-values", "model-fit", "analysis-counts")
    assert _traces(page, "model-fit") == 3 and _traces(page, "analysis-counts") == 2
    _shot(page, screenshots, "analysis")

    # a small run from the form: the progress bar reaches 100 % and the curves are drawn
    page.click("nav >> text=Runs")
    page.wait_for_function("document.querySelector('#r-analysis')?.options.length > 1")
    # the form's defaults are the domain's (read from /openapi.json): every condition kind, 40 runs, alpha 0.1
    learning = specs(LearningSettings)
    expect(page.locator("#r-runs")).to_have_value(str(learning["runs"].default))
    expect(page.locator("#r-alpha")).to_have_value(f"{learning['alpha'].default:g}")
    expect(page.locator("#r-beacon_draws")).to_have_value(str(specs(StudyConfig)["beacon_draws"].default))
    expect(page.locator("#r-count-target")).to_have_value(specs(AgentSettings)["count_target"].default)
    checked = page.eval_on_selector_all("input[name=condition]:checked", "els => els.map((e) => e.value)")
    assert checked == list(specs(StudyConfig)["conditions"].default)
    for kind in ("shaping", "rl-value", "flat", "init-v", "oracle-shape", "oracle-q"):
        page.uncheck(f"input[name=condition][value={kind}]")
    page.select_option("#r-maze", "cliff-walk")
    page.select_option("#r-analysis", index=1)
    page.fill("#r-name", "cliff walk from the form")
    page.fill("#r-runs", "8")
    page.fill("#r-episodes", "40")
    page.check("input[name=condition][value=reward-only]")
    page.click("#r-submit")
    bar = page.locator("#r-status .progress")
    expect(bar).to_be_visible()
    _shot(page, screenshots, "runs-form")
    expect(bar).to_have_attribute("aria-valuenow", "100", timeout=90_000)
    expect(bar).to_have_attribute("data-status", "succeeded")
    page.click("#r-result-link")
    page.wait_for_function("document.body.dataset.job === 'succeeded' && document.body.dataset.conditionsDrawn")
    conditions = int(page.evaluate("document.body.dataset.conditionsDrawn"))
    assert conditions == 4  # none, init r=0, init r=2, reward-only
    assert _traces(page, "curves") == 2 * conditions  # a band and a mean per condition
    assert page.evaluate("document.querySelector('#fig-curves')._fullLayout.yaxis.type") == "log"
    expect(page.locator("#run-progress .progress")).to_have_attribute("aria-valuenow", "100")
    _drawn(page, "steps", "policy", "values")
    expect(page.locator("#scorecard tbody tr")).to_have_count(conditions)  # against reward-only
    assert page.locator("#scorecard-baseline option").all_inner_texts() == ["reward-only", "none"]
    page.select_option("#scorecard-baseline", "none")
    expect(page.locator("#scorecard tbody tr").first).to_contain_text("none")
    expect(page.locator("#scorecard")).to_contain_text("Against none")
    assert _traces(page, "policy") >= 4 and _traces(page, "values") >= 1
    with page.expect_download() as dl:
        page.click("#fig-curves >> xpath=ancestor::section//button[@data-download='csv']")
    csv = Path(dl.value.path()).read_text().splitlines()
    assert csv[0].startswith("none (95 % band) x,none (95 % band) y,none x,none y") and len(csv) == 1 + 80
    page.uncheck("#log")
    page.wait_for_function("document.querySelector('#fig-curves')._fullLayout.yaxis.type === 'linear'")
    page.check("#log")
    page.wait_for_function("document.querySelector('#fig-curves')._fullLayout.yaxis.type === 'log'")
    _shot(page, screenshots, "run")

    # a second run (through the API) and the compare page overlays both
    first = page.url.split("id=")[1]
    other = wait_job(
        dash_server,
        submit(
            dash_server,
            "/api/runs",
            {
                "name": "cliff walk, seed 9",
                "maze": "cliff-walk",
                "conditions": ["none"],
                "runs": 8,
                "episodes": 40,
                "seed": 9,
            },
        )["id"],
    )
    assert other["status"] == "succeeded"
    page.click("nav >> text=Compare")
    page.check(f"#compare-runs input[value='{first}']")
    page.check(f"#compare-runs input[value='{other['links']['run'].rsplit('/', 1)[1]}']")
    page.wait_for_function("document.querySelector('#fig-compare')?.data?.length >= 4")
    means = page.evaluate(
        "document.querySelector('#fig-compare').data.filter(t => t.fill !== 'toself').map(t => [t.name, t.line.dash])"
    )
    assert {dash for _, dash in means} == {"solid", "dash"}
    assert any(name.startswith("cliff walk, seed 9: none") for name, _ in means)
    # the first run's picked conditions against reward-only, the second's none against none
    expect(page.locator("#compare-scorecard tbody tr")).to_have_count(3)
    _shot(page, screenshots, "compare")

    page.click("nav >> text=Demonstrations")
    _drawn(page, "visit-counts", "trajectories")
    expect(page.locator("#counts-info")).to_contain_text("matching successful episodes counted")
    _shot(page, screenshots, "demos")
    page.click("nav >> text=Overview")
    _drawn(page, "success-over-time")
    expect(page.locator("#recent-jobs .badge.succeeded").first).to_be_visible()
    _shot(page, screenshots, "overview")
    page.click("nav >> text=Analyses")
    expect(page.locator("#analysis-list a").first).to_be_visible()
    _shot(page, screenshots, "analyses")
    assert errors == [], errors
