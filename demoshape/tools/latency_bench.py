"""``demoshape bench latency``: how the game feels at a distance, measured the way a player feels it.

A real ``demoshape serve`` on loopback, a :class:`~demoshape.tools.delay_proxy.DelayProxy` in front of it for
each one-way delay D (and jitter), and headless Chromium opening the game page through the proxy. In the page,
``latency_probe.js`` (an init script; the page's modules are unchanged) records what each animation frame drew
and runs a reactive controller that sees only the drawn scene and presses Space through a keyboard event.

Per condition: key press -> the first frame whose drawn bird rises (from the keydown's timestamp), p50 / p95;
the controller's episode success (the server's stored episodes); mispredictions per 1,000 flaps when the page
counts them (its test hooks; "n/a" otherwise); and whether every drawn frame lies on the stored trajectory.
Figures are also given as ratios against the D = 0 row of the same run: the machine may be loaded.
"""

from __future__ import annotations

import json
import os
import secrets
import tempfile
import time
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx

from demoshape.tools.delay_proxy import Delay, DelayProxy, round_trip_ms
from demoshape.tools.devserver import free_port, start_server
from demoshape.tools.latency_figures import Condition, add_game, add_presses, stored_game, table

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
"""As the browser tests launch it (tests/browser/conftest.py)."""
PROBE = Path(__file__).with_name("latency_probe.js")


@dataclass(frozen=True)
class Plan:
    delays: tuple[Delay, ...]
    games: int = 2
    tubes: int = 6
    min_play_s: float = 20.0
    """Each row keeps starting games until it has ``games`` games and this much play (short games at long
    delays would otherwise give few samples)."""
    timeout_s: float = 150.0


def default_delays(delays: Sequence[float], jitter: float, jitter_at: Sequence[float]) -> tuple[Delay, ...]:
    return tuple(Delay(d) for d in delays) + tuple(Delay(d, jitter) for d in jitter_at if jitter > 0)


def _stored(base: str, game_id: str, deadline: float, token: str | None) -> dict[str, Any] | None:
    """The game as stored once the server has finished it (the writer batches: poll briefly); people's data needs
    the researcher token."""
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    with httpx.Client(base_url=base, timeout=10, headers=headers) as client:
        while True:
            r = client.get(f"/api/games/{game_id}")
            if r.status_code == 200 and r.json()["status"] != "playing":
                game = r.json()
                page = client.get("/api/demonstrations", params={"game_id": game_id, "limit": 500}).json()
                items = sorted(page["items"], key=lambda e: e["episode_index"])
                if len(items) == game["episodes"]:
                    eps = [client.get(f"/api/demonstrations/{e['episode_id']}").json() for e in items]
                    return {"game": game, "episodes": eps}
            if time.monotonic() > deadline:
                return None
            time.sleep(0.2)


def run_condition(
    browser: Any, server_url: str, server_port: int, delay: Delay, plan: Plan, seed: int, token: str | None = None
) -> Condition:
    from playwright.sync_api import Error as PlaywrightError
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    c = Condition(label=delay.label(), delay_ms=delay.ms, jitter_ms=delay.jitter_ms)
    with DelayProxy(server_port, delay, seed=seed) as proxy:
        with httpx.Client(timeout=10) as client:
            c.rtt_ms = round_trip_ms(f"{proxy.url}/api/health", lambda u: client.get(u).raise_for_status())
        context = browser.new_context(viewport={"width": 960, "height": 720}, device_scale_factor=1)
        try:
            context.add_init_script(path=str(PROBE))
            page = context.new_page()
            page.on("pageerror", lambda exc: c.errors.append(f"page error: {exc}"))
            page.goto(proxy.url + "/")
            page.fill("#name-input", f"latency-{uuid.uuid4().hex[:8]}")
            page.check("#consent-input")
            page.click("#name-submit")
            try:
                page.wait_for_function("window.demoshape && window.demoshape.phase === 'ready'", timeout=30_000)
                page.wait_for_function("window.__probe && window.__probe.drawHooked", timeout=30_000)
            except PlaywrightError as err:  # the row is reported as not run, the run goes on
                c.finished = False
                hook = page.evaluate("() => window.__probe ? window.__probe.hookError || null : 'no probe'")
                c.errors.append(f"the page did not get ready: {err.message.splitlines()[0]} (probe: {hook})")
                return c
            page.evaluate(
                "(c) => window.__probe.start(c)",
                {"games": plan.games, "tubes": plan.tubes, "minPlayMs": plan.min_play_s * 1000, "seed": seed},
            )
            try:
                page.wait_for_function("window.__probe.done", timeout=plan.timeout_s * 1000, polling=500)
            except PlaywrightTimeout:  # a stuck condition is reported, the run goes on
                c.finished = False
                page.evaluate("() => window.demoshape.send({type: 'end'})")
            probe = page.evaluate(
                "() => ({frames: window.__probe.frames, presses: window.__probe.presses, games: window.__probe.games,"
                " mispredictions: window.__probe.mispredictions})"
            )
        finally:
            context.close()
    deadline = time.monotonic() + 20
    games = set(probe["games"])
    counted = [int(n) for gid, n in probe["mispredictions"].items() if gid in games]
    c.mispredictions = sum(counted) if counted else None
    add_presses(c, probe["presses"], games)
    for gid in probe["games"]:
        got = _stored(server_url, gid, deadline, token)
        if got is None:
            c.errors.append(f"game {gid} not stored in time")
            continue
        frames = [f for f in probe["frames"] if f[1] == gid]
        add_game(c, frames, stored_game(got["game"], got["episodes"]))
    return c


def run_latency_bench(plan: Plan, server: str | None = None, as_json: bool = False) -> int:
    from playwright.sync_api import sync_playwright

    load = os.getloadavg()
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="demoshape-latency-") as tmp:
        proc = None
        token = os.environ.get("DEMOSHAPE_RESEARCHER_TOKEN")  # a running server's (--server): reads its games
        if server is None:
            port = free_port()
            token = secrets.token_urlsafe(32)
            env = {
                "DEMOSHAPE_SESSIONS_PER_MINUTE": "1000",
                "DEMOSHAPE_EMBEDDED_WORKER": "false",
                "DEMOSHAPE_RESEARCHER_TOKEN": token,
            }
            proc = start_server(Path(tmp), port, env=env)
            server = f"http://127.0.0.1:{port}"
        port = int(server.rsplit(":", 1)[1].split("/")[0])
        conditions: list[Condition] = []
        try:
            with sync_playwright() as pw:
                browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
                try:
                    for i, delay in enumerate(plan.delays):
                        c = run_condition(browser, server, port, delay, plan, seed=i + 1, token=token)
                        conditions.append(c)
                        if not as_json:
                            print(f"  {c.label}: done ({len(c.latencies_ms)} samples, {c.games} games)", flush=True)
                finally:
                    browser.close()
        finally:
            if proc is not None:
                proc.terminate()
                proc.wait(30)
    load_after = os.getloadavg()
    figures: dict[str, Any] = {
        "loadavg_before": load,
        "loadavg_after": load_after,
        "cores": os.cpu_count(),
        "seconds": time.perf_counter() - started,
        "plan": {"games": plan.games, "tubes": plan.tubes, "min_play_s": plan.min_play_s},
        "conditions": [c.as_dict() for c in conditions],
    }
    if as_json:
        print(json.dumps(figures, indent=2))
    else:
        print(table(conditions))
        la = ", ".join(f"{x:.2f}" for x in load_after)
        print(
            f"\nper row: at least {plan.games} games (each ended after {plan.tubes} tubes) and {plan.min_play_s:g} s"
            f" of play; {figures['seconds']:.0f} s in all; "
            f"{os.cpu_count()} cores, load average {la} (uptime)"
        )
        for c in conditions:
            for e in c.errors:
                print(f"  {c.label}: {e}")
    return 0 if all(c.finished and not c.errors for c in conditions) else 1
