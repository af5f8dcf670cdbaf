"""Fixtures of the dashboard tests: one live server with its job worker and bot demonstrations, and Debian's
Chromium through pytest-playwright (the launch arguments of ``tests/browser``)."""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from demoshape.core import demos_format
from demoshape.core.study import bot_demonstrations
from tests.browser.conftest import ARTIFACTS, CHROMIUM, CHROMIUM_ARGS
from tests.support.live import LiveServer

SCREENSHOTS = ARTIFACTS / "screenshots"
WORKER = {"DEMOSHAPE_EMBEDDED_WORKER": "true", "DEMOSHAPE_JOB_HEARTBEAT_SECONDS": "0.3"}
DEMOS = 40
"""Successful bot demonstrations imported into the server."""


@pytest.fixture(scope="session")
def dash_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    """``demoshape serve`` on SQLite with the embedded worker, holding ``DEMOS`` successful bot episodes."""
    live = LiveServer(tmp_path_factory.mktemp("dashboard"), env=WORKER).start()
    try:
        with live.client() as c:
            body = demos_format.dumps(bot_demonstrations(DEMOS, seed=5))
            r = c.post("/api/demonstrations/import", content=body, headers=live.researcher())
            assert r.status_code == 201, r.text
        yield live
    finally:
        live.stop()


def wait_job(server: LiveServer, job_id: str, timeout: float = 120.0) -> dict[str, Any]:
    end = time.monotonic() + timeout
    with server.client() as c:
        while time.monotonic() < end:
            job = c.get(f"/api/jobs/{job_id}", headers=server.researcher()).json()
            if job["status"] in ("succeeded", "failed", "cancelled"):
                return job
            time.sleep(0.1)
    raise AssertionError(f"job {job_id} did not finish in {timeout} s")


def submit(server: LiveServer, path: str, body: dict[str, Any]) -> dict[str, Any]:
    with server.client() as c:
        r = c.post(path, json=body, headers=server.researcher())
    assert r.status_code == 202, r.text
    return r.json()


@pytest.fixture(scope="session")
def browser_type_launch_args(browser_type_launch_args: dict[str, Any]) -> dict[str, Any]:
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing: run scripts/test, which installs Debian's chromium")
    return {**browser_type_launch_args, "executable_path": CHROMIUM, "args": CHROMIUM_ARGS}


@pytest.fixture(scope="session")
def browser_context_args(browser_context_args: dict[str, Any], dash_server: LiveServer) -> dict[str, Any]:
    """A laptop screen, and this server: pytest-playwright caches its own arguments (and the ``base_url`` in them)
    once per session, so after the game page's tests they would point the page at that other server."""
    return {
        **browser_context_args,
        "viewport": {"width": 1366, "height": 900},
        "accept_downloads": True,
        "base_url": dash_server.url,
    }


@pytest.fixture(scope="session")
def base_url(dash_server: LiveServer) -> str:
    """Replaces pytest-base-url's fixture (an instance-method fixture that pytest 9 warns about)."""
    return dash_server.url


@pytest.fixture(scope="session")
def screenshots() -> Path:
    """``artifacts/screenshots``; only the dashboard's own earlier shots are removed."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    for old in SCREENSHOTS.glob("dashboard-*.png"):
        old.unlink()
    return SCREENSHOTS
