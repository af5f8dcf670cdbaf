"""The figure endpoints: researcher only, 404 for unknown ids, and every answer a valid Plotly figure."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import httpx
import plotly.graph_objects as go
import pytest

from tests.dashboard.conftest import submit, wait_job
from tests.support.live import LiveServer

RUN = {"maze": "cliff-walk", "conditions": ["none", "init"], "runs": 4, "episodes": 12, "seed": 3}


@pytest.fixture(scope="module")
def done(dash_server: LiveServer) -> dict[str, str]:
    """A finished analysis (radii 0 and 2) and two finished runs on it."""
    analysis = wait_job(dash_server, submit(dash_server, "/api/analyses", {"radii": [0, 2]})["id"])
    assert analysis["status"] == "succeeded", analysis
    aid = analysis["result"].get("analysis_id") or analysis["links"]["analysis"].rsplit("/", 1)[1]
    ids = []
    for seed in (3, 4):
        job = wait_job(dash_server, submit(dash_server, "/api/runs", {**RUN, "seed": seed, "analysis_id": aid})["id"])
        assert job["status"] == "succeeded", job
        ids.append(job["links"]["run"].rsplit("/", 1)[1])
    return {"analysis": aid, "run": ids[0], "other": ids[1]}


@pytest.fixture(scope="module")
def client(dash_server: LiveServer) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=dash_server.url, timeout=60, headers=dash_server.researcher()) as c:
        yield c


def _figure(r: httpx.Response) -> dict[str, Any]:
    assert r.status_code == 200, r.text
    doc = r.json()
    assert set(doc) == {"data", "layout"}
    go.Figure(doc)  # raises on anything Plotly does not know
    return doc


def _paths(ids: dict[str, str]) -> list[str]:
    a, run, other = ids["analysis"], ids["run"], ids["other"]
    return [
        "/api/figures/overview/success?bins=10",
        "/api/figures/demonstrations/trajectories?source=bot&limit=5",
        "/api/figures/demonstrations/counts?radius=2&cap=20",
        f"/api/figures/analysis/{a}/fit",
        f"/api/figures/analysis/{a}/counts?radius=2",
        f"/api/figures/analysis/{a}/values?radius=2&maze=cliff-walk",
        f"/api/figures/run/{run}/curves?log=true",
        f"/api/figures/run/{run}/curves?what=steps&log=false",
        f"/api/figures/run/{run}/policy?condition=none",
        f"/api/figures/run/{run}/values",
        f"/api/figures/compare?run={run}&run={other}",
    ]


def test_every_figure_needs_the_token(dash_server: LiveServer, done: dict[str, str]) -> None:
    for path in [
        *_paths(done),
        "/api/dashboard/players",
        "/api/dashboard/mazes",
        f"/api/dashboard/runs/{done['run']}/summary",
    ]:
        assert httpx.get(dash_server.url + path).status_code == 401, path
        r = httpx.get(dash_server.url + path, headers={"Authorization": "Bearer nope"})
        assert r.status_code == 403 and r.json()["error"]["code"] == "invalid_token", path


def test_every_figure_is_a_plotly_figure(client: httpx.Client, done: dict[str, str]) -> None:
    for path in _paths(done):
        doc = _figure(client.get(path))
        assert doc["data"], path
        for trace in doc["data"]:
            for axis in ("x", "y", "z"):
                assert not isinstance(trace.get(axis), dict), f"{path}: typed array in {axis}"


def test_curves_have_a_band_and_a_mean_per_condition(client: httpx.Client, done: dict[str, str]) -> None:
    doc = _figure(client.get(f"/api/figures/run/{done['run']}/curves", params={"condition": ["none"]}))
    assert [t.get("fill") for t in doc["data"]] == ["toself", None]
    assert doc["data"][1]["name"] == "none" and len(doc["data"][1]["y"]) == RUN["episodes"]
    assert doc["layout"]["yaxis"]["type"] == "log"
    assert doc["layout"]["meta"]["partial"] is False
    assert doc["layout"]["meta"]["conditions"][0] == "none"
    linear = _figure(client.get(f"/api/figures/run/{done['run']}/curves", params={"log": "false"}))
    assert linear["layout"]["yaxis"]["type"] == "linear"
    assert len(linear["data"]) == 2 * len(linear["layout"]["meta"]["conditions"])
    assert max(linear["data"][1]["y"]) < 0  # returns, not costs


def test_compare_overlays_both_runs(client: httpx.Client, done: dict[str, str]) -> None:
    doc = _figure(
        client.get("/api/figures/compare", params={"run": [done["run"], done["other"]], "condition": ["none"]})
    )
    means = [t for t in doc["data"] if t.get("fill") is None]
    assert len(means) == 2 and {t["line"]["dash"] for t in means} == {"solid", "dash"}


def test_counts_on_the_fly_use_the_cap(client: httpx.Client) -> None:
    doc = _figure(client.get("/api/figures/demonstrations/counts", params={"radius": 0, "cap": 7}))
    assert doc["layout"]["meta"]["counted"] == 7 and doc["layout"]["meta"]["matching"] >= 40
    assert len(doc["data"][0]["z"]) == 201 and len(doc["data"][0]["z"][0]) == 81


def test_summary_lists_the_conditions(client: httpx.Client, done: dict[str, str]) -> None:
    r = client.get(f"/api/dashboard/runs/{done['run']}/summary")
    assert r.status_code == 200
    doc = r.json()
    assert doc["partial"] is False and [c["kind"] for c in doc["conditions"]] == ["none", "init", "init"]
    assert doc["config"]["learning"]["runs"] == RUN["runs"]
    card = doc["scorecard"]  # no reward-only in this run: the baseline is none
    assert card["baseline"] == "none" and list(card["against"]) == ["none"]
    rows = card["against"]["none"]["conditions"]
    assert [r["name"] for r in rows] == [c["name"] for c in doc["conditions"]]
    for r in rows:  # the p arrays stay in results.json; the summary has the counts
        assert set(r["episodes"]) == {"raw", "holm", "bh"}
        assert r["episodes"]["holm"]["better"] <= r["episodes"]["raw"]["better"]
    full = client.get(f"/api/runs/{done['run']}/results.json").json()["scorecard"]["against"]["none"]["conditions"]
    assert [len(r["episodes"]["significant"]["holm"]["worse"]) for r in full] == [
        r["episodes"]["holm"]["worse"] for r in rows
    ]


@pytest.mark.parametrize(
    "path",
    [
        "/api/figures/analysis/nope/fit",
        "/api/figures/analysis/nope/counts",
        "/api/figures/analysis/nope/values",
        "/api/figures/run/nope/curves",
        "/api/figures/run/nope/policy",
        "/api/figures/run/nope/values",
        "/api/figures/compare?run=nope",
        "/api/dashboard/runs/nope/summary",
        "/api/figures/run/" + "x" * 200 + "/curves",
    ],
)
def test_unknown_ids_are_404(client: httpx.Client, path: str) -> None:
    r = client.get(path)
    assert r.status_code == 404 and r.json()["error"]["code"] == "not_found", r.text


def test_unknown_condition_radius_and_maze_are_404(client: httpx.Client, done: dict[str, str]) -> None:
    for path in (
        f"/api/figures/run/{done['run']}/policy?condition=nope",
        f"/api/figures/analysis/{done['analysis']}/counts?radius=7",
        f"/api/figures/analysis/{done['analysis']}/values?maze=nope",
    ):
        assert client.get(path).status_code == 404, path
    assert client.get(f"/api/figures/run/{done['run']}/values?condition=none&which=initial_value").status_code == 404


def test_plotly_js_is_served_from_the_package(dash_server: LiveServer) -> None:
    r = httpx.get(dash_server.url + "/dashboard/plotly.min.js")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/javascript")
    assert "plotly.js" in r.text[:200] and len(r.content) > 1_000_000
