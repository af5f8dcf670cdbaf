"""A worker's configuration: light to import, so the server's settings can build one."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class WorkerConfig:
    """What a worker needs of the server's settings (``Settings.worker_config()`` makes one): the jobs layer
    reads no web settings itself."""

    database_url: str
    job_threads: int | None = None
    """Numba threads of the learning kernel (None: all cores)."""
    job_heartbeat_seconds: float = 1.0
    """How often a running job's heartbeat (and progress) is written."""
    job_stale_seconds: float = 10.0
    """A running job whose heartbeat is older than this is handed back to the queue."""
    dask_scheduler: str | None = None
    """``tcp://host:port`` of a Dask scheduler that computes learning runs; None: locally."""
    dask_runs_per_task: int = 10
    """Runs of one condition per Dask task."""
