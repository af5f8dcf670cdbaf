"""A Dask scheduler and worker processes on loopback, every address bound to 127.0.0.1: what the tests and
``scripts/walkthrough.py`` send runs to. Deployments run their own cluster and only name its scheduler."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any


@contextmanager
def local_cluster(folder: Path, workers: int = 1, timeout: float = 60.0) -> Iterator[str]:
    """Yields the scheduler's address while ``dask scheduler`` and ``workers`` single-threaded worker
    processes run in ``folder``; stops them on exit."""
    info = folder / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    dask = str(Path(sys.executable).parent / "dask")
    quiet: dict[str, Any] = {"cwd": folder, "env": env, "stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    procs = [
        subprocess.Popen(
            [
                dask,
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--dashboard-address",
                "127.0.0.1:0",
                "--scheduler-file",
                str(info),
            ],
            **quiet,
        )
    ]
    try:
        deadline = time.monotonic() + timeout
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        procs.append(
            subprocess.Popen(
                [
                    dask,
                    "worker",
                    address,
                    "--host",
                    "127.0.0.1",
                    "--nthreads",
                    "1",
                    "--nworkers",
                    str(workers),
                    "--dashboard-address",
                    "127.0.0.1:0",
                    "--local-directory",
                    str(folder),
                ],
                **quiet,
            )
        )
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=30)
