"""Fixtures of the browser tests: Debian's Chromium through pytest-playwright, and one live server."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.support.live import LiveServer

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"
SCREENSHOTS = ARTIFACTS / "screenshots"
PAUSE_TIMEOUT = 10.0
"""The server ends a game paused longer than this (seconds); short so that the hidden-tab test is quick, but
longer than that test's first pause (hide, check that no tick comes, show, screenshot, Space), which took more
than 3 s on a machine at load average 15-20."""


@pytest.fixture(scope="session")
def browser_type_launch_args(browser_type_launch_args: dict[str, Any]) -> dict[str, Any]:
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing: run scripts/test, which installs Debian's chromium")
    return {**browser_type_launch_args, "executable_path": CHROMIUM, "args": CHROMIUM_ARGS}


@pytest.fixture(scope="session")
def browser_context_args(browser_context_args: dict[str, Any], live_server: LiveServer) -> dict[str, Any]:
    """``base_url`` set here: pytest-playwright's own arguments are cached once per session, whichever test
    directory asked first (the dashboards' tests use another server)."""
    return {
        **browser_context_args,
        "viewport": {"width": 960, "height": 720},
        "device_scale_factor": 2,
        "base_url": live_server.url,
    }


@pytest.fixture(scope="session")
def live_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(
        tmp_path_factory.mktemp("server"),
        env={
            "DEMOSHAPE_PAUSE_TIMEOUT": str(PAUSE_TIMEOUT),
            "DEMOSHAPE_SESSIONS_PER_MINUTE": "1000",
            "DEMOSHAPE_EMBEDDED_WORKER": "false",
        },
        fast=False,
    ).start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="session")
def base_url(live_server: LiveServer) -> str:
    """Replaces pytest-base-url's fixture (an instance-method fixture that pytest 9 warns about)."""
    return live_server.url


@pytest.fixture(scope="session")
def screenshots() -> Path:
    shutil.rmtree(SCREENSHOTS, ignore_errors=True)
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS
