"""A real ``demoshape serve`` in a subprocess on a free loopback port: for the tests, the benchmarks, the soak and
the walk-through (the app never imports it)."""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def start_server(
    data_dir: Path, port: int, env: dict[str, str] | None = None, database: str | None = None
) -> subprocess.Popen[bytes]:
    """``demoshape serve`` in a subprocess; returns once ``/api/health`` answers."""
    full_env = {**os.environ, "DEMOSHAPE_DATA_DIR": str(data_dir), **(env or {})}
    cmd = [sys.executable, "-m", "demoshape.cli", "serve", "--port", str(port)]
    if database:
        cmd += ["--database", database]
    log = open(data_dir / "server.log", "ab")  # noqa: SIM115 - closed with the process
    proc = subprocess.Popen(cmd, env=full_env, stdout=log, stderr=subprocess.STDOUT)
    log.close()
    try:
        wait_healthy(f"http://127.0.0.1:{port}", proc)
    except BaseException:  # never leave a server that did not come up running (it would load the machine)
        proc.kill()
        proc.wait()
        raise
    return proc


STARTUP_TIMEOUT_S = 120.0
"""How long a server may take to answer its first health check: seconds on an idle machine, but its imports
(numpy, numba, scipy, SQLAlchemy) and migrations took 46 s at a load average of 14 (two cores)."""


def wait_healthy(url: str, proc: subprocess.Popen[bytes] | None = None, timeout: float = STARTUP_TIMEOUT_S) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the server exited with {proc.returncode}")
        with contextlib.suppress(httpx.HTTPError):
            if httpx.get(f"{url}/api/health", timeout=2).status_code == 200:
                return
        time.sleep(0.1)
    raise RuntimeError(f"no healthy server at {url} after {timeout} s")
