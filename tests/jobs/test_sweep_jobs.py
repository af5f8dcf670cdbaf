"""A sweep through the REST API of a live server with its embedded worker: cells become runs, a cancel keeps the
finished cells, and a restarted job resumes from them with the numbers an uninterrupted sweep gives."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from demoshape.core.configs import StudyConfig
from demoshape.core.sweep import expand, run_sweep
from tests.jobs.test_jobs_api import WORKER, _assert_monotone, _submit, _wait
from tests.support.live import LiveServer

BASE = {"maze": "cliff-walk", "conditions": ["none", "reward-only"], "runs": 3, "episodes": 10}


def _sweep(live: LiveServer, job: dict[str, Any]) -> dict[str, Any]:
    with live.client() as c:
        return dict(c.get(job["links"]["sweep"], headers=live.researcher()).json())


def test_a_sweep_killed_midway_resumes_its_cells_with_the_same_numbers(tmp_path: Path) -> None:
    grid = {"alpha": [0.1, 0.3], "epsilon": [0.05, 0.2]}
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    try:
        # big enough cells that the kill lands inside the sweep (fig3: a few seconds a cell)
        body = {"base": {**BASE, "maze": "fig3", "runs": 20, "episodes": 60}, "grid": grid}
        job = _submit(live, "/api/sweeps", body)
        seen: list[dict[str, Any]] = []
        while _sweep(live, job)["cells_done"] < 1:
            state = _wait(live, job["id"], until=("running", "succeeded", "failed", "cancelled"), seen=seen)
            assert state["status"] in ("queued", "running"), state
            time.sleep(0.2)
        live.kill()
        kept = {c["key"]: c["run_id"] for c in _sweep_offline(live, job) if c["run_id"]}
        live.start()
        final = _wait(live, job["id"], seen=seen, timeout=300)
        assert final["status"] == "succeeded", final["error"]
        _assert_monotone(seen)
        doc = _sweep(live, job)
        assert (doc["cells_done"], doc["cells_total"]) == (4, 4)
        for c in doc["cells"]:
            if c["key"] in kept:
                assert c["run_id"] == kept[c["key"]]  # finished before the kill: not run again
        assert kept and final["attempts"] >= 2
        assert final["result"]["cells_run"] <= 4 - len(kept)
        with live.client() as c:
            served = {
                cell["key"]: c.get(cell["links"]["results"], headers=live.researcher()).json() for cell in doc["cells"]
            }
    finally:
        live.stop()
    base = StudyConfig.from_dict(doc["params"]["base"])
    local = run_sweep(expand(base, grid=grid))
    assert set(local) == set(served)
    for key, mine in local.items():
        assert served[key]["scorecard"] == mine["scorecard"]
        assert [x["per_run"] for x in served[key]["conditions"]] == [x["per_run"] for x in mine["conditions"]]
        cell = next(c for c in doc["cells"] if c["key"] == key)
        assert cell["summary"]["conditions"][0]["auc"] == mine["scorecard"]["conditions"][0]["auc"]


def _sweep_offline(live: LiveServer, job: dict[str, Any]) -> list[dict[str, Any]]:
    """The cells as the database holds them while the server is down."""
    from demoshape.storage import sweeps
    from demoshape.storage.db import make_engine, make_sessionmaker

    engine = make_engine(live.database)
    try:
        with make_sessionmaker(engine).begin() as db:
            row = sweeps.sweep_of_job(db, job["id"])
            assert row is not None
            return [{"key": c.key, "run_id": c.run_id} for c in sweeps.cells_of(db, row.id)]
    finally:
        engine.dispose()


def test_cancel_a_running_sweep_keeps_its_finished_cells(tmp_path: Path) -> None:
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    try:
        body = {"base": {**BASE, "maze": "fig3", "runs": 20, "episodes": 200}, "grid": {"seed": [1, 2, 3, 4, 5, 6]}}
        job = _submit(live, "/api/sweeps", body)
        while _sweep(live, job)["cells_done"] < 1:
            assert _wait(live, job["id"], until=("running", "succeeded", "failed", "cancelled"))["status"] == "running"
            time.sleep(0.2)
        with live.client() as c:
            c.delete(f"/api/jobs/{job['id']}", headers=live.researcher())
        final = _wait(live, job["id"], timeout=60)
        assert final["status"] == "cancelled"
        doc = _sweep(live, job)
        done = [c for c in doc["cells"] if c["status"] == "done"]
        assert 1 <= len(done) < 6 and doc["cells_done"] == len(done)
        with live.client() as c:
            for cell in done:
                r = c.get(cell["links"]["results"], headers=live.researcher())
                assert r.status_code == 200 and r.json()["config"]["learning"]["seed"] == cell["settings"]["seed"]
    finally:
        live.stop()
