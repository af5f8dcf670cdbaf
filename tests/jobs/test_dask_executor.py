"""The Dask executor against a real scheduler and worker on loopback: the same numbers as the local executor."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from demoshape.experiment import LearningSettings
from demoshape.study import StudyConfig, results_document, run_study
from server.jobs.dask_executor import DaskExecutor

SMALL = StudyConfig(maze="cliff-walk", demos=(3,), radii=(1.0,), fig6_radius=1.0, source_rl_ticks=100_000,
                    learning=LearningSettings(runs=6, episodes=20, seed=3))


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    folder = tmp_path_factory.mktemp("dask")
    info = folder / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    bindir = Path(sys.executable).parent
    procs = [subprocess.Popen([str(bindir / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--dashboard-address", "127.0.0.1:0", "--scheduler-file", str(info)],
                              cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 60
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        procs.append(subprocess.Popen([str(bindir / "dask"), "worker", address, "--host", "127.0.0.1",
                                       "--nthreads", "1", "--nworkers", "1", "--dashboard-address",
                                       "127.0.0.1:0", "--local-directory", str(folder)],
                                      cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=30)


def test_a_study_through_dask_equals_the_local_one(scheduler: str) -> None:
    executor = DaskExecutor(scheduler)
    try:
        executor.client.wait_for_workers(1, timeout=60)
        seen: list[int] = []
        remote = results_document(run_study(SMALL, executor=executor, runs_per_block=2,
                                            progress=lambda _n, done, _t: seen.append(done)))
    finally:
        executor.close()
    local = results_document(run_study(SMALL))
    for a, b in zip(local["conditions"], remote["conditions"], strict=True):
        assert a["name"] == b["name"]
        assert a["mean_return"] == b["mean_return"]
        assert a["greedy_return"] == b["greedy_return"]
    assert seen == sorted(seen) and seen[-1] == len(local["conditions"]) * 6 * 20
