"""The bot through the real protocol, ``demoshape verify``, PostgreSQL end to end, and a SIGKILL mid-play."""

from __future__ import annotations

import asyncio
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from demoshape.core.demos_format import loads
from demoshape.tools.bot import BotSummary, run_bots
from demoshape.tools.server_bench import run_server_bench
from tests.support.live import LiveServer
from tests.support.postgres import Cluster


def _cli(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    import os

    return subprocess.run(
        [sys.executable, "-m", "demoshape.cli", *args],
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
        timeout=120,
    )


def _bot_then_verify(live: LiveServer, database: str | None, data_dir: Path) -> None:
    r = _cli("bot", "--server", live.url, "--games", "20", "--concurrency", "20", "--max-ticks", "1500")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "20 games" in r.stdout
    with live.client() as c:
        ok = c.get(
            "/api/demonstrations", params={"success": "true", "source": "bot", "limit": 500}, headers=live.researcher()
        ).json()
        assert ok["total"] > 0 and all(i["success"] for i in ok["items"])
        demos = loads(
            c.get("/api/demonstrations/export.jsonl", params={"success": "true"}, headers=live.researcher()).text
        )
        assert len(demos) == ok["total"] and {d.source for d in demos} == {"bot"}
        stats = c.get("/api/stats").json()
        assert stats["games"] == 20
    args = ["verify"] + (["--database", database] if database else ["--data-dir", str(data_dir)])
    v = _cli(*args)
    assert v.returncode == 0, v.stdout + v.stderr
    assert "verified 20 games" in v.stdout


def test_bot_games_list_export_and_verify_on_sqlite(tmp_path: Path) -> None:
    live = LiveServer(tmp_path).start()
    try:
        _bot_then_verify(live, None, tmp_path)
    finally:
        live.stop()


def test_bot_games_on_postgresql(tmp_path: Path, postgres: Cluster) -> None:
    url = postgres.new_database()
    live = LiveServer(tmp_path, database=url).start()
    try:
        with live.client() as c:
            assert c.get("/api/health").json()["database"] == "postgresql"
        _bot_then_verify(live, url, tmp_path)
    finally:
        live.stop()


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_sigkill_during_20_live_games_loses_no_finished_episode(
    tmp_path: Path, backend: str, request: pytest.FixtureRequest
) -> None:
    database = request.getfixturevalue("postgres").new_database() if backend == "postgresql" else None
    live = LiveServer(tmp_path, database=database, env={"DEMOSHAPE_TICK_RATE": "120"}).start()
    session = live.session("victim", source="bot")

    async def play_then_kill() -> BotSummary:
        # 20 bots, each starting a new game when one ends: 20 games are live when the server dies
        bots = asyncio.ensure_future(
            run_bots(
                live.url,
                games=None,
                seconds=60,
                concurrency=20,
                session=session,
                keep_states=True,
                skill=0.95,
                ack_timeout=0.5,
            )
        )
        await asyncio.sleep(4.0)
        await asyncio.to_thread(live.kill)
        return await bots

    summary = asyncio.run(play_then_kill())
    games = summary.games
    live_at_kill = [g for g in games if g.reason is None]
    assert len(live_at_kill) == 20
    acked = [(g, eid) for g in games for eid in g.stored]
    assert len(acked) >= 20  # the bots were told about many stored episodes before the kill
    live.start()
    try:
        with live.client() as c:
            for g, eid in acked:
                d = c.get(f"/api/demonstrations/{eid}", headers=live.researcher())
                assert d.status_code == 200, eid
                tr = d.json()["trajectory"]
                seen = {t: (y, v) for t, y, v in g.states}
                for t, y, v in zip(tr["t"], tr["y"], tr["v"], strict=True):
                    if t in seen:
                        assert seen[t] == (y, v)
                assert d.json()["complete"] is True
            for g in games:
                info = c.get(f"/api/games/{g.game_id}", headers=live.researcher()).json()
                assert info["status"] == ("interrupted" if g.reason is None else "over")
    finally:
        live.stop()
    args = ["verify", "--database", database] if database else ["verify", "--data-dir", str(tmp_path)]
    v = _cli(*args)
    assert v.returncode == 0, v.stdout + v.stderr


def test_bench_smoke(capsys: pytest.CaptureFixture[str]) -> None:
    code = run_server_bench(None, bots=20, seconds=3.0, as_json=True)
    import json

    report = json.loads(capsys.readouterr().out)
    assert report["episodes_finished"] == report["episodes_in_database"] > 0
    assert report["ticks_per_second"]["min"] > 25
    assert np.isfinite(report["latency_ms"]["p99"])
    assert code in (0, 1)
