"""Submitting sweeps in this process (no worker: jobs stay queued): the documents, and every 422 naming the field
with nothing queued."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from demoshape.core.configs import LearningSettings, StudyConfig
from demoshape.core.sweep import expand
from tests.api.conftest import AUTH, TestClient, open_client

BASE = {"maze": "cliff-walk", "conditions": ["none", "reward-only"], "runs": 2, "episodes": 3}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with open_client(tmp_path_factory.mktemp("sweeps")) as c:
        yield c


def _jobs(client: TestClient) -> int:
    return int(client.get("/api/jobs?kind=sweep", headers=AUTH).json()["total"])


def test_a_sweep_is_a_queued_job_with_its_cells_planned(client: TestClient) -> None:
    grid: dict[str, list[Any]] = {"alpha": [0.1, 0.3], "epsilon": [0.05, 0.2]}
    body = {"name": "alpha x eps", "base": BASE, "grid": grid}
    r = client.post("/api/sweeps", json=body, headers=AUTH)
    assert r.status_code == 202, r.text
    job = r.json()
    assert job["kind"] == "sweep" and job["status"] == "queued"
    assert job["total"] == 4 * 2 * 2 * 3  # cells x conditions x runs x episodes
    sweep_id = job["links"]["sweep"].rsplit("/", 1)[1]
    assert job["links"]["dashboard"] == f"/dashboard/sweep.html?id={sweep_id}"
    doc = client.get(f"/api/sweeps/{sweep_id}", headers=AUTH).json()
    assert (doc["name"], doc["cells_done"], doc["cells_total"]) == ("alpha x eps", 0, 4)
    assert doc["job"]["id"] == job["id"]
    assert doc["params"]["grid"] == body["grid"] and doc["params"]["base"]["learning"]["runs"] == 2
    assert [c["settings"] for c in doc["cells"]] == [
        {"alpha": a, "epsilon": e} for a in (0.1, 0.3) for e in (0.05, 0.2)
    ]
    assert all(c["status"] == "pending" and c["summary"] is None and c["links"] == {} for c in doc["cells"])
    # the keys are the domain's: the same config the CLI would run
    base = StudyConfig(
        maze="cliff-walk", conditions=("none", "reward-only"), learning=LearningSettings(runs=2, episodes=3)
    )
    assert [c["key"] for c in doc["cells"]] == [c.key for c in expand(base, grid=grid).cells]
    listed = client.get("/api/sweeps", headers=AUTH).json()
    assert listed["total"] >= 1 and listed["items"][0]["id"] == sweep_id and listed["items"][0].get("cells") is None
    # cancel: a queued sweep at once
    assert client.delete(f"/api/jobs/{job['id']}", headers=AUTH).json()["status"] == "cancelled"


def test_an_explicit_list_of_cells(client: TestClient) -> None:
    body = {"base": BASE, "cells": [{"scale": 10, "l_model": "ridge"}, {"radius": 5, "maze": "fig3"}]}
    r = client.post("/api/sweeps", json=body, headers=AUTH)
    assert r.status_code == 202, r.text
    doc = client.get(r.json()["links"]["sweep"], headers=AUTH).json()
    assert [c["settings"] for c in doc["cells"]] == [
        {"scale": 10.0, "l_model": "ridge"},
        {"radius": 5.0, "maze": "fig3"},
    ]


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"grid": {}}, "grid"),
        ({}, "grid"),
        ({"grid": {"alpha": []}}, "alpha"),
        ({"grid": {"alfa": [0.1]}}, "alfa"),
        ({"grid": {"source_rl_ticks": [10**12]}}, "source_rl_ticks"),  # a setting, but not of a run request
        ({"grid": {"scale": [10**400]}}, "scale"),
        ({"grid": {"alpha": [0]}}, "alpha"),
        ({"grid": {"runs": [5000]}}, "runs"),  # the server's limit (the CLI allows it)
        ({"grid": {"alpha": ["fast"]}}, "alpha"),
        ({"grid": {"maze": ["/etc/passwd"]}}, "maze"),
        ({"cells": [{"maze": "../x"}]}, "maze"),
        ({"grid": {"baseline": ["init d=5 r=2"]}}, "baseline"),
        ({"grid": {"seed": list(range(20)), "alpha": [0.1 * i for i in range(1, 11)], "gamma": [0.9, 0.99]}}, "grid"),
        ({"grid": {"alpha": [0.1]}, "cells": [{"alpha": 0.2}]}, "grid"),
    ],
)
def test_bad_sweeps_are_422_naming_the_field_and_queue_nothing(
    client: TestClient, body: dict[str, Any], field: str
) -> None:
    before = _jobs(client)
    r = client.post("/api/sweeps", json={"base": BASE, **body}, headers=AUTH)
    assert r.status_code == 422, r.text
    err = r.json()["error"]
    assert err["code"] == "invalid_sweep"
    assert err["message"].startswith(field), err
    assert _jobs(client) == before


def test_a_bad_base_is_the_run_requests_422(client: TestClient) -> None:
    r = client.post("/api/sweeps", json={"base": {**BASE, "alpha": 2}, "grid": {"seed": [1]}}, headers=AUTH)
    assert r.status_code == 422
    assert "alpha" in r.text


def test_sweeps_need_the_researcher_token(client: TestClient) -> None:
    assert client.post("/api/sweeps", json={"grid": {"seed": [1]}}).status_code == 401
    assert client.get("/api/sweeps").status_code == 401
    assert client.get("/api/sweeps/" + "0" * 32, headers=AUTH).status_code == 404


def test_idempotent_resubmission(client: TestClient) -> None:
    body = {"base": BASE, "grid": {"seed": [7, 8]}}
    first = client.post("/api/sweeps", json=body, headers={**AUTH, "Idempotency-Key": "sw-1"})
    again = client.post("/api/sweeps", json=body, headers={**AUTH, "Idempotency-Key": "sw-1"})
    assert (first.status_code, again.status_code) == (202, 200)
    assert again.json()["id"] == first.json()["id"]
    other = client.post(
        "/api/sweeps", json={**body, "grid": {"seed": [9]}}, headers={**AUTH, "Idempotency-Key": "sw-1"}
    )
    assert other.status_code == 409
