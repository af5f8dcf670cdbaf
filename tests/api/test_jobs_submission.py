"""Submitting analyses and runs in this process (no worker: jobs stay queued): the job documents, idempotency,
cancelling, and every validation error with its code."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from demoshape.core import demos_format
from demoshape.core.study import bot_demonstrations
from tests.api.conftest import AUTH, TestClient, error, open_client

DEMOS = bot_demonstrations(6, seed=11)
RUN = {"maze": "cliff-walk", "conditions": ["none", "init"], "demos": [3], "radii": [2], "runs": 2, "episodes": 5}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    """An app (no job worker) holding six successful demonstrator episodes and the failures between them."""
    with open_client(tmp_path_factory.mktemp("jobs")) as c:
        r = c.post("/api/demonstrations/import", content=demos_format.dumps(DEMOS), headers=AUTH)
        assert r.status_code == 201, r.text
        yield c


def _submit(client: TestClient, path: str, body: dict[str, Any], **headers: str) -> Any:
    return client.post(path, json=body, headers={**AUTH, **headers})


def _queued(job: dict[str, Any], kind: str, total: int, target: str) -> dict[str, Any]:
    """The document of a job nobody has started: everything but its ids and creation time is known."""
    assert len(job["id"]) == 32 and isinstance(job["created_at"], str)
    if kind == "run":
        links = {
            "self": f"/api/jobs/{job['id']}",
            "run": f"/api/runs/{target}",
            "results": f"/api/runs/{target}/results.json",
            "dashboard": f"/dashboard/run.html?id={target}",
        }
    else:
        links = {
            "self": f"/api/jobs/{job['id']}",
            "analysis": f"/api/analyses/{target}",
            "dashboard": f"/dashboard/analysis.html?id={target}",
        }
    out = {
        "id": job["id"],
        "kind": kind,
        "status": "queued",
        "done": 0,
        "total": total,
        "progress": 0.0,
        "stage": None,
        "attempts": 0,
        "eta_s": None,
        "error": None,
        "result": {},
        "links": links,
        "created_at": job["created_at"],
        "started_at": None,
        "finished_at": None,
        "idempotency_key": job["idempotency_key"],
    }
    return out


def _target(job: dict[str, Any], kind: str) -> str:
    return str(job["links"][kind].rsplit("/", 1)[1])


def test_a_run_is_queued_followed_and_cancelled(client: TestClient) -> None:
    r = _submit(client, "/api/runs", {**RUN, "seed": 1})
    assert r.status_code == 202
    job = r.json()
    run_id = _target(job, "run")
    # two conditions (none; init with 3 demonstrations at radius 2), 2 runs of 5 episodes each
    want = _queued(job, "run", 20, run_id) | {"runs_total": 4, "episodes_total": 20, "runs_done": 0, "episodes_done": 0}
    assert job == want
    assert client.get(f"/api/jobs/{job['id']}", headers=AUTH).json() == want
    run = client.get(f"/api/runs/{run_id}", headers=AUTH).json()
    assert (run["id"], run["analysis_id"], run["has_results"], run["partial"]) == (run_id, None, False, False)
    assert run["name"] == "cliff-walk: none, init" and run["job"] == want
    assert run["params"]["config"]["learning"]["runs"] == 2 and run["params"]["demonstrations"] is None
    r = client.get(f"/api/runs/{run_id}/results.json", headers=AUTH)
    assert (r.status_code, r.json()) == (404, error("no_results", "the run has no results yet"))
    cancelled = client.delete(f"/api/jobs/{job['id']}", headers=AUTH).json()
    assert cancelled["status"] == "cancelled" and isinstance(cancelled["finished_at"], str)
    assert client.get(f"/api/jobs/{job['id']}", headers=AUTH).json()["status"] == "cancelled"
    listed = client.get("/api/jobs", params={"status": "cancelled"}, headers=AUTH).json()
    assert [j["id"] for j in listed["items"]] == [job["id"]] and listed["total"] == 1


def test_the_new_condition_kinds_are_accepted_from_the_registry(client: TestClient) -> None:
    body = {**RUN, "conditions": ["init-v", "oracle-shape", "oracle-q"], "seed": 2}
    r = _submit(client, "/api/runs", body)
    assert r.status_code == 202, r.text
    job = r.json()
    assert job["total"] == 3 * 2 * 5  # one init-v (shaping's demos and radius), each oracle once; 2 runs x 5
    run = client.get(f"/api/runs/{_target(job, 'run')}", headers=AUTH).json()
    assert run["params"]["config"]["conditions"] == ["init-v", "oracle-shape", "oracle-q"]
    assert client.delete(f"/api/jobs/{job['id']}", headers=AUTH).json()["status"] == "cancelled"


def test_an_analysis_records_exactly_which_demonstrations_it_uses(client: TestClient) -> None:
    r = _submit(client, "/api/analyses", {"radii": [0, 2], "name": "six"})
    assert r.status_code == 202
    job = r.json()
    analysis_id = _target(job, "analysis")
    assert job == _queued(job, "analysis", 2, analysis_id)
    analysis = client.get(f"/api/analyses/{analysis_id}", headers=AUTH).json()
    assert analysis["name"] == "six" and analysis["result"] is None and analysis["job"] == job
    assert analysis["params"]["episode_ids"] == [d.episode_id for d in DEMOS if d.success]
    assert analysis["params"]["radii"] == [0.0, 2.0]

    r = _submit(client, "/api/runs", {**RUN, "analysis_id": analysis_id, "demos": None})
    assert r.status_code == 202
    run = client.get(r.json()["links"]["run"], headers=AUTH).json()
    assert run["analysis_id"] == analysis_id and run["params"]["demonstrations"] == 6
    r = _submit(client, "/api/runs", {**RUN, "analysis_id": analysis_id, "demos": [7]})
    assert (r.status_code, r.json()) == (
        422,
        error("too_few_demonstrations", "the run needs 7 successful demonstrations, the analysis has 6"),
    )


def test_the_same_idempotency_key_gives_the_same_job(client: TestClient) -> None:
    first = _submit(client, "/api/runs", {**RUN, "seed": 2}, **{"Idempotency-Key": "k-1"})
    again = _submit(client, "/api/runs", {**RUN, "seed": 2}, **{"Idempotency-Key": "k-1"})
    assert (first.status_code, again.status_code) == (202, 200)
    assert again.json() == first.json() and first.json()["idempotency_key"] == "k-1"
    other = _submit(client, "/api/runs", {**RUN, "seed": 3}, **{"Idempotency-Key": "k-1"})
    assert (other.status_code, other.json()) == (
        409,
        error(
            "idempotency_conflict",
            f"Idempotency-Key 'k-1' was used for a different request (job {first.json()['id']})",
        ),
    )


@pytest.mark.parametrize(
    ("path", "body", "status", "code", "message"),
    [
        ("/api/runs", {"runs": 0}, 422, "invalid_request", "body.runs: Input should be greater than or equal to 1"),
        ("/api/runs", {"alpha": 0}, 422, "invalid_request", "body.alpha: Input should be greater than 0"),
        ("/api/runs", {"runs": True}, 422, "invalid_request", "body.runs: Value error, a number, not true or false"),
        (
            "/api/analyses",
            {"radii": [2, False]},
            422,
            "invalid_request",
            "body.radii.1: Value error, a number, not true or false",
        ),
        (
            "/api/analyses",
            {"filter": {"min_length": True}},
            422,
            "invalid_request",
            "body.filter.min_length: Value error, a number, not true or false",
        ),
        ("/api/runs", {"conditions": []}, 422, "invalid_request", None),
        ("/api/runs", {"conditions": ["teleport"]}, 422, "invalid_request", None),
        ("/api/runs", {"maze": "nowhere"}, 422, "invalid_request", None),
        (
            "/api/runs",
            {"layout": "S..X.G", "name": "bad"},
            422,
            "invalid_layout",
            "bad: line 1, column 4: unknown character 'X'; expected one of . C W S G 1-5",
        ),
        (
            "/api/runs",
            {"runs": 1000, "episodes": 1_000_000, "conditions": ["none"]},
            422,
            "too_much_work",
            "1000000000 run-episodes asked; at most 50000000 per run",
        ),
        (  # K beacon draws rerun the conditions that read beacons K - 1 more times: the limit counts them
            "/api/runs",
            {
                "runs": 1000,
                "episodes": 10_000,
                "conditions": ["none", "init"],
                "demos": [5],
                "radii": [2],
                "beacon_draws": 20,
            },
            422,
            "too_much_work",
            "210000000 run-episodes asked; at most 50000000 per run",
        ),
        (
            "/api/runs",
            {"baseline": "init", "conditions": ["none", "reward-only"]},
            422,
            "invalid_run",
            "baseline 'init' is not one of the study's conditions: none, reward-only",
        ),
        ("/api/runs", {"analysis_id": "nope"}, 404, "not_found", "no analysis 'nope'"),
        ("/api/analyses", {"radii": []}, 422, "invalid_request", None),
        ("/api/analyses", {"radii": [51]}, 422, "invalid_request", None),
        (
            "/api/analyses",
            {"filter": {"player": "nobody"}},
            422,
            "no_demonstrations",
            "the filter selects no demonstrations",
        ),
    ],
)
def test_a_bad_submission_gets_its_error_and_queues_nothing(
    client: TestClient, path: str, body: dict[str, Any], status: int, code: str, message: str | None
) -> None:
    before = client.get("/api/jobs", headers=AUTH).json()["total"]
    r = _submit(client, path, body)
    assert r.status_code == status, r.text
    got = r.json()
    assert got == error(code, message if message is not None else got["error"]["message"])
    assert got["error"]["message"]
    assert client.get("/api/jobs", headers=AUTH).json()["total"] == before


@pytest.mark.parametrize(
    "path",
    ["/api/jobs/nope", "/api/jobs/" + "x" * 40, "/api/runs/nope", "/api/analyses/nope", "/api/runs/nope/results.json"],
)
def test_unknown_ids_are_404(client: TestClient, path: str) -> None:
    r = client.get(path, headers=AUTH)
    assert r.status_code == 404 and r.json()["error"]["code"] == "not_found"


def test_a_run_on_an_uploaded_layout_is_accepted(tmp_path: Any) -> None:
    layout = "# a corridor\n.......\nS.....G\n"
    with open_client(tmp_path) as c:
        r = _submit(c, "/api/runs", {"layout": layout, "name": "corridor", "conditions": ["none"], "runs": 1})
        assert r.status_code == 202, r.text
        run = c.get(r.json()["links"]["run"], headers=AUTH).json()
        assert run["name"] == "corridor" and run["params"]["config"]["layout"] == layout


def test_a_run_records_its_beacon_draws(tmp_path: Any) -> None:
    with open_client(tmp_path) as c:
        r = _submit(c, "/api/runs", {"conditions": ["none"], "runs": 1, "episodes": 1, "beacon_draws": 3})
        assert r.status_code == 202, r.text
        run = c.get(r.json()["links"]["run"], headers=AUTH).json()
        assert run["params"]["config"]["beacon_draws"] == 3
