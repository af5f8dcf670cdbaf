"""Jobs through the REST API of a live server with its embedded worker: analyses, runs, restarts, cancel, errors."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from demoshape.core import demos_format
from demoshape.core.study import StudyConfig, bot_demonstrations, results_document, run_study
from demoshape.storage import jobs as job_data
from demoshape.storage.db import make_engine, make_sessionmaker
from tests.support.live import LiveServer

WORKER = {
    "DEMOSHAPE_EMBEDDED_WORKER": "true",
    "DEMOSHAPE_JOB_HEARTBEAT_SECONDS": "0.3",
    "DEMOSHAPE_JOB_STALE_SECONDS": "2",
}
RUN = {"maze": "cliff-walk", "demos": [5, 20], "runs": 6, "episodes": 25, "seed": 4}


def _import_demos(server: LiveServer, wins: int = 30) -> list[demos_format.Demonstration]:
    demos = bot_demonstrations(wins, seed=11)
    with server.client() as c:
        r = c.post("/api/demonstrations/import", content=demos_format.dumps(demos), headers=server.researcher())
        assert r.status_code in (200, 201), r.text
    return demos


def _wait(
    server: LiveServer,
    job_id: str,
    until: tuple[str, ...] = ("succeeded", "failed", "cancelled"),
    timeout: float = 120.0,
    seen: list[dict[str, Any]] | None = None,
) -> dict[str, Any]:
    end = time.monotonic() + timeout
    with server.client() as c:
        while time.monotonic() < end:
            job = c.get(f"/api/jobs/{job_id}", headers=server.researcher()).json()
            if seen is not None:
                seen.append(job)
            if job["status"] in until:
                return job
            time.sleep(0.1)
    raise AssertionError(f"job {job_id} still {job['status']} after {timeout} s")


def _submit(server: LiveServer, path: str, body: dict[str, Any], **headers: str) -> dict[str, Any]:
    with server.client() as c:
        r = c.post(path, json=body, headers={**server.researcher(), **headers})
    assert r.status_code == 202, r.text
    return r.json()


def _assert_monotone(seen: list[dict[str, Any]]) -> None:
    done = [j["done"] for j in seen]
    assert done == sorted(done), "progress went backwards"
    for j in seen:
        assert (j["done"] == j["total"]) == (j["status"] == "succeeded"), j


@pytest.fixture(params=["sqlite", "postgresql"])
def server(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[LiveServer]:
    database = None if request.param == "sqlite" else request.getfixturevalue("postgres").new_database()
    live = LiveServer(tmp_path / "data", database=database, env=WORKER).start()
    yield live
    live.stop()


def test_analysis_then_run_equals_reproduce_with_the_same_demonstrations(server: LiveServer, tmp_path: Path) -> None:
    _import_demos(server)
    job = _submit(server, "/api/analyses", {"radii": [0, 2]})
    done = _wait(server, job["id"])
    assert done["status"] == "succeeded" and done["done"] == done["total"] == 2
    with server.client() as c:
        analysis = c.get(done["links"]["analysis"], headers=server.researcher()).json()
    assert set(analysis["result"]["radii"]) == {"0", "2"}
    assert len(analysis["result"]["radii"]["2"]["counts"]) == 81
    assert len(analysis["params"]["episode_ids"]) == 30  # exactly which demonstrations: the successful ones

    seen: list[dict[str, Any]] = []
    job = _submit(server, "/api/runs", {**RUN, "analysis_id": analysis["id"]})
    assert job["status"] == "queued" and job["total"] == 11 * 6 * 25  # the default conditions: 11 here
    final = _wait(server, job["id"], seen=seen)
    assert final["status"] == "succeeded", final["error"]
    _assert_monotone(seen)
    with server.client() as c:
        served = c.get(final["links"]["results"], headers=server.researcher()).json()
        export = c.get("/api/demonstrations/export.jsonl", params={"success": "true"}, headers=server.researcher()).text
    assert "partial" not in served

    demos_file = tmp_path / "export.jsonl"
    demos_file.write_text(export)
    out = tmp_path / "cli"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "demoshape.cli",
            "reproduce",
            "--maze",
            "cliff-walk",
            "--demos",
            "5,20",
            "--radii",
            "0,2",
            "--runs",
            "6",
            "--episodes",
            "25",
            "--seed",
            "4",
            "--demos-file",
            str(demos_file),
            "--out",
            str(out),
            "--quiet",
        ],
        check=True,
        capture_output=True,
    )
    cli = json.loads((out / "results.json").read_text())
    assert [c["name"] for c in served["conditions"]] == [c["name"] for c in cli["conditions"]]
    for a, b in zip(served["conditions"], cli["conditions"], strict=True):
        assert a["mean_return"] == b["mean_return"] and a["greedy_return"] == b["greedy_return"]
    assert served["config"] == cli["config"]


def test_a_server_killed_during_a_run_finishes_it_after_restart(tmp_path: Path) -> None:
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    try:
        seen: list[dict[str, Any]] = []
        job = _submit(
            live,
            "/api/runs",
            {"maze": "fig3", "conditions": ["none", "reward-only"], "runs": 40, "episodes": 1500, "seed": 2},
        )
        while not (seen and seen[-1]["status"] == "running" and seen[-1]["done"] >= seen[-1]["total"] * 0.1):
            assert not seen or seen[-1]["status"] in ("queued", "running"), seen[-1]
            _wait(live, job["id"], until=("running", "succeeded", "failed", "cancelled"), seen=seen)
            time.sleep(0.05)
        live.kill()
        live.start()
        final = _wait(live, job["id"], seen=seen, timeout=180)
        assert final["status"] == "succeeded", final["error"]
        assert final["attempts"] == 2
        _assert_monotone(seen)
        with live.client() as c:
            served = c.get(final["links"]["results"], headers=live.researcher()).json()
    finally:
        live.stop()
    local = results_document(run_study(StudyConfig.from_dict(served["config"])))
    assert [c["mean_return"] for c in served["conditions"]] == [c["mean_return"] for c in local["conditions"]]


def test_cancel_a_running_and_a_queued_job(tmp_path: Path) -> None:
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    try:
        big = {"maze": "fig3", "runs": 40, "episodes": 2000}
        running = _submit(live, "/api/runs", big)
        queued = _submit(live, "/api/runs", {**big, "seed": 1})
        _wait(live, running["id"], until=("running",))
        with live.client() as c:
            r = c.delete(f"/api/jobs/{queued['id']}", headers=live.researcher())
            assert r.status_code == 200 and r.json()["status"] == "cancelled"
            c.delete(f"/api/jobs/{running['id']}", headers=live.researcher())
        final = _wait(live, running["id"], timeout=30)
        assert final["status"] == "cancelled" and final["done"] < final["total"]
        assert _wait(live, queued["id"])["status"] == "cancelled"
    finally:
        live.stop()


def test_a_failing_job_records_its_error(tmp_path: Path) -> None:
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    try:
        engine = make_engine(f"sqlite:///{tmp_path / 'data' / 'demoshape.sqlite3'}")
        with make_sessionmaker(engine).begin() as db:
            bad = job_data.create_job(db, kind="run", params={"config": {"maze": "no-such-maze"}}, total=10)
            job_id = bad.id
        engine.dispose()
        final = _wait(live, job_id)
        assert final["status"] == "failed"
        assert "no-such-maze" in final["error"] and final["done"] < final["total"]
    finally:
        live.stop()


def test_idempotency_keys_validation_and_tokens(tmp_path: Path) -> None:
    live = LiveServer(tmp_path / "data", env={"DEMOSHAPE_EMBEDDED_WORKER": "false"}).start()
    try:
        first = _submit(live, "/api/runs", RUN, **{"Idempotency-Key": "k-1"})
        with live.client() as c:
            again = c.post("/api/runs", json=RUN, headers={**live.researcher(), "Idempotency-Key": "k-1"})
            assert again.status_code == 200 and again.json()["id"] == first["id"]
            other = c.post(
                "/api/runs", json={**RUN, "seed": 9}, headers={**live.researcher(), "Idempotency-Key": "k-1"}
            )
            assert other.status_code == 409 and other.json()["error"]["code"] == "idempotency_conflict"

            bad = c.post("/api/runs", json={"layout": "S.x\n..G\n"}, headers=live.researcher())
            assert bad.status_code == 422 and "line 1, column 3" in bad.json()["error"]["message"]
            unknown = c.post("/api/runs", json={"maze": "atlantis"}, headers=live.researcher())
            assert unknown.status_code == 422 and "maze" in unknown.json()["error"]["message"]
            empty = c.post("/api/analyses", json={"radii": [1]}, headers=live.researcher())
            assert empty.status_code == 422 and empty.json()["error"]["code"] == "no_demonstrations"
            huge = c.post("/api/runs", json={"runs": 1000, "episodes": 1_000_000}, headers=live.researcher())
            assert huge.status_code == 422 and huge.json()["error"]["code"] == "too_much_work"

            for method, path in [
                ("post", "/api/runs"),
                ("post", "/api/analyses"),
                ("get", "/api/jobs"),
                ("get", f"/api/jobs/{first['id']}"),
                ("delete", f"/api/jobs/{first['id']}"),
                ("get", "/api/runs"),
                ("get", "/api/analyses"),
            ]:
                for headers in ({}, {"Authorization": "Bearer wrong"}):
                    r = c.request(method, path, json=RUN if method == "post" else None, headers=headers)
                    assert r.status_code in (401, 403), (method, path, r.status_code)
                    assert r.json()["error"]["code"] in ("missing_token", "invalid_token")
            assert c.get(f"/api/jobs/{'x' * 100}", headers=live.researcher()).status_code == 404
            too_long = c.get(f"/api/jobs/{'x' * 300}", headers=live.researcher())
            assert too_long.status_code == 422 and too_long.json()["error"]["code"] == "invalid_request"
    finally:
        live.stop()


def test_the_same_run_through_dask_gives_identical_numbers(scheduler: str, tmp_path: Path) -> None:
    body = {**RUN, "conditions": ["none", "init", "reward-only"], "runs": 12}
    results = []
    for name, env in (
        ("local", WORKER),
        ("dask", {**WORKER, "DEMOSHAPE_DASK_SCHEDULER": scheduler, "DEMOSHAPE_DASK_RUNS_PER_TASK": "5"}),
    ):
        live = LiveServer(tmp_path / name, env=env).start()
        try:
            final = _wait(live, _submit(live, "/api/runs", body)["id"], timeout=180)
            assert final["status"] == "succeeded", final["error"]
            with live.client() as c:
                results.append(c.get(final["links"]["results"], headers=live.researcher()).json())
        finally:
            live.stop()
    local, dask = results
    assert [c["mean_return"] for c in local["conditions"]] == [c["mean_return"] for c in dask["conditions"]]
    assert [c["greedy_return"] for c in local["conditions"]] == [c["greedy_return"] for c in dask["conditions"]]


def test_an_analysis_with_agent_choices_records_them_and_equals_the_local_one(tmp_path: Path) -> None:
    from demoshape.core.analysis import analyze
    from demoshape.core.configs import AgentSettings

    agent = AgentSettings(distance_unit=10.0, count_target="log1p", l_model="ridge", ridge_penalty=50.0, cv_folds=4)
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    try:
        demos = _import_demos(live, wins=10)
        with live.client() as c:
            bad = c.post("/api/analyses", json={"source_beacons": [1.0, 2.0]}, headers=live.researcher())
            assert bad.status_code == 422 and "source_beacons" in bad.text, bad.text
        job = _submit(live, "/api/analyses", {"radii": [2], **agent.to_dict()})
        done = _wait(live, job["id"])
        assert done["status"] == "succeeded", done["error"]
        with live.client() as c:
            served = c.get(done["links"]["analysis"], headers=live.researcher()).json()
    finally:
        live.stop()
    assert served["params"]["agent"] == agent.to_dict()
    got = served["result"]["radii"]["2"]
    local = analyze(demos, 2.0, agent=agent).to_dict()
    assert got["agent"] == local["agent"] == agent.to_dict()
    assert got["coefficients"] == pytest.approx(local["coefficients"], rel=1e-9)
    assert got["r2"] == pytest.approx(local["r2"], rel=1e-9) and got["cv_r2"] == pytest.approx(local["cv_r2"], rel=1e-9)
    assert got["cv_r2"] <= got["r2"]
