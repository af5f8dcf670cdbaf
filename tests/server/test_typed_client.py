"""The generated client (``clients/python``, ``scripts/generate-client``) drives a researcher's workflow against a
real server on loopback: import demonstrations, create an analysis, start a run, poll the job, fetch results.json."""

from __future__ import annotations

import io
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from demoshape_client import AuthenticatedClient, Client
from demoshape_client.api.demonstrations import demonstrations_import_jsonl, demonstrations_list_demonstrations
from demoshape_client.api.health import health_health
from demoshape_client.api.jobs import (
    jobs_get_analysis,
    jobs_get_job,
    jobs_run_results,
    jobs_submit_analysis,
    jobs_submit_run,
)
from demoshape_client.models import (
    AnalysisIn,
    DemonstrationPage,
    ErrorOut,
    HealthOut,
    Imported,
    JobOut,
    JobStatus,
    RunIn,
    RunInConditionsItem,
    RunInMaze,
)
from demoshape_client.models.results_document import ResultsDocument
from demoshape_client.types import File

from demoshape.core import demos_format
from demoshape.core.study import bot_demonstrations
from tests.support.live import LiveServer

WORKER = {"DEMOSHAPE_EMBEDDED_WORKER": "true", "DEMOSHAPE_JOB_HEARTBEAT_SECONDS": "0.3"}


@pytest.fixture
def server(tmp_path: Path) -> Iterator[LiveServer]:
    live = LiveServer(tmp_path / "data", env=WORKER).start()
    live.wait()
    yield live
    live.stop()


def _finished(client: AuthenticatedClient, job_id: str, timeout: float = 120.0) -> JobOut:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        job = jobs_get_job.sync(job_id, client=client)
        assert isinstance(job, JobOut)
        if job.status in (JobStatus.SUCCEEDED, JobStatus.FAILED, JobStatus.CANCELLED):
            return job
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} unfinished after {timeout} s")


def test_the_researcher_workflow_through_the_generated_client(server: LiveServer) -> None:
    with (
        Client(base_url=server.url, raise_on_unexpected_status=True) as anonymous,
        AuthenticatedClient(base_url=server.url, token=server.token, raise_on_unexpected_status=True) as client,
        AuthenticatedClient(base_url=server.url, token="wrong") as stranger,
    ):
        _workflow(server, anonymous, client, stranger)


def _workflow(
    server: LiveServer, anonymous: Client, client: AuthenticatedClient, stranger: AuthenticatedClient
) -> None:
    health = health_health.sync(client=anonymous)
    assert isinstance(health, HealthOut) and health.status == "ok"

    demos = bot_demonstrations(8, seed=3)
    body = File(payload=io.BytesIO(demos_format.dumps(demos).encode()), mime_type="application/x-ndjson")
    imported = demonstrations_import_jsonl.sync(client=client, body=body)
    assert isinstance(imported, Imported) and imported.imported == len(demos)
    page = demonstrations_list_demonstrations.sync(client=client, success=True, limit=500)
    assert isinstance(page, DemonstrationPage) and page.total == sum(d.success for d in demos)

    submitted = jobs_submit_analysis.sync(client=client, body=AnalysisIn(radii=[2.0]))
    assert isinstance(submitted, JobOut), submitted
    job = _finished(client, submitted.id)
    assert job.status == JobStatus.SUCCEEDED, job.error
    analysis_id = job.links["analysis"].rpartition("/")[2]  # the job's links name what it made
    analysis = jobs_get_analysis.sync(analysis_id, client=client)
    assert analysis is not None and not isinstance(analysis, ErrorOut)

    run_in = RunIn(
        maze=RunInMaze.CLIFF_WALK,
        analysis_id=analysis.id,
        conditions=[RunInConditionsItem.NONE, RunInConditionsItem.INIT],
        demos=[5],
        runs=2,
        episodes=5,
        seed=1,
    )
    run = jobs_submit_run.sync(client=client, body=run_in)
    assert isinstance(run, JobOut), run
    done = _finished(client, run.id)
    assert done.status == JobStatus.SUCCEEDED, done.error
    results = jobs_run_results.sync(done.links["run"].rpartition("/")[2], client=client)
    assert isinstance(results, ResultsDocument)
    names = [c["name"] for c in results.to_dict()["conditions"]]
    assert names and any(n.startswith("init") for n in names) and "none" in names

    refused = jobs_get_job.sync_detailed(run.id, client=stranger)
    assert refused.status_code == 403 and isinstance(refused.parsed, ErrorOut)
