"""The server's settings: one object, read from ``DEMOSHAPE_*`` environment variables and ``serve`` flags."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from demoshape.server.jobs.config import WorkerConfig


class Settings(BaseSettings):
    """Every knob of the recording server. Each field reads ``DEMOSHAPE_<NAME>`` from the environment."""

    model_config = SettingsConfigDict(env_prefix="DEMOSHAPE_", extra="ignore")

    data_dir: Path = Path("./data")
    """Folder for the embedded SQLite database and the generated researcher token; created on first start."""
    database_url: str | None = None
    """SQLAlchemy URL; unset means ``sqlite:///<data_dir>/demoshape.sqlite3``. PostgreSQL:
    ``postgresql+psycopg://user@host:port/name``."""
    researcher_token: str | None = None
    """Bearer token for researcher actions; unset: one is generated into ``<data_dir>/researcher_token``."""
    tick_rate: float = Field(30.0, gt=0, le=2000)
    """Ticks per second of every game (the physics counts ticks; this is only the pace)."""
    tick_groups: int = Field(4, ge=1, le=64)
    """The ticker takes the games in this many groups, spread over each tick period: a tick's frames leave in
    this many bursts, and a flap waits for its own group's work only (``docs/operations.md``)."""
    max_message_bytes: int = Field(1024, ge=64)
    """Largest WebSocket frame a client may send; larger ones close the socket with 1009."""
    max_messages_per_second: float = Field(60.0, gt=0)
    """Messages a socket may send per second (burst of the same size); more closes it with 4429."""
    sessions_per_minute: int = Field(30, ge=1)
    """New sessions one client address may create per minute; more get HTTP 429."""
    max_game_ticks: int = Field(54_000, ge=1)
    """A game longer than this is ended by the server (30 minutes at 30 Hz)."""
    pause_timeout: float = Field(300.0, gt=0)
    """Seconds a game may stay paused before the server ends it."""
    max_import_bytes: int = Field(64 * 1024 * 1024, ge=1024)
    """Largest JSON Lines body ``POST /api/demonstrations/import`` accepts."""
    allowed_origins: str | None = None
    """Comma-separated origins (``https://host[:port]``) whose pages may open play sockets; ``*`` allows any.
    Unset: only a page from the same host (and port) as the request's ``Host``. Sockets without an ``Origin``
    header (not a browser) are allowed."""
    cors_origins: str | None = None
    """Comma-separated origins that may call the REST API from a browser (CORS); unset: none (CORS closed)."""
    writer_batch: int = Field(256, ge=1)
    """Most database writes grouped into one transaction by the writer thread."""
    embedded_worker: bool = True
    """Run analyses and learning runs in a worker process beside the server (off: run ``demoshape worker``)."""
    dask_scheduler: str | None = None
    """``tcp://host:8786``: send learning runs to this Dask distributed cluster instead of computing locally."""
    dask_runs_per_task: int = Field(10, ge=1)
    """Runs of a condition per Dask task."""
    job_heartbeat_seconds: float = Field(1.0, gt=0)
    """How often a worker records its job's progress (and notices a cancel)."""
    job_stale_seconds: float = Field(10.0, gt=0)
    """A running job whose worker has not beaten for this long is queued again (its worker died)."""
    job_threads: int | None = Field(None, ge=1)
    """Threads of the learning kernel in a worker (default: all cores); the worker runs at lower priority
    than the game ticker either way."""
    instance: str | None = Field(None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9._:-]+$")
    """This process's name in ``/api/health`` when several serve one database behind a proxy (default: the
    host name and port of ``serve``, e.g. ``box:8001``)."""

    instance_heartbeat_seconds: float = Field(2.0, gt=0, le=60)
    """How often a ``serve`` process refreshes its liveness row (``server_instances.last_seen``): one small
    UPDATE, from a thread that the ticker never waits for."""
    instance_stale_seconds: float = Field(30.0, gt=0)
    """A process whose liveness row is older than this is dead: the others mark its ``playing`` games
    ``interrupted``. Fifteen beats: a process starved by a loaded machine (start-up took 46 s at a load average
    of 14) or a database failover of a few seconds is never taken for dead, while a dead one's games read
    ``interrupted`` within half a minute. Nothing waits for that mark (its stored episodes are intact either way),
    and a live game wrongly marked is set right when it ends. At least three heartbeats."""

    @model_validator(mode="after")
    def _stale_after_heartbeats(self) -> Settings:
        if self.instance_stale_seconds < 3 * self.instance_heartbeat_seconds:
            raise ValueError("instance_stale_seconds must be at least 3 x instance_heartbeat_seconds")
        return self

    def allowed_origin_list(self) -> list[str] | None:
        """The configured socket origins (normalised, without a trailing slash), or None for same-host."""
        return _origins(self.allowed_origins)

    def cors_origin_list(self) -> list[str]:
        return _origins(self.cors_origins) or []

    def resolved_database_url(self) -> str:
        if self.database_url:
            return self.database_url
        return f"sqlite:///{(self.data_dir / 'demoshape.sqlite3').resolve()}"

    def worker_config(self) -> WorkerConfig:
        """The part of these settings a job worker reads (the jobs layer knows no web settings)."""
        return WorkerConfig(
            database_url=self.resolved_database_url(),
            job_threads=self.job_threads,
            job_heartbeat_seconds=self.job_heartbeat_seconds,
            job_stale_seconds=self.job_stale_seconds,
            dask_scheduler=self.dask_scheduler,
            dask_runs_per_task=self.dask_runs_per_task,
        )

    def backend(self) -> str:
        return self.resolved_database_url().split(":", 1)[0].split("+", 1)[0]


def _origins(value: str | None) -> list[str] | None:
    if value is None or not value.strip():
        return None
    return [o.strip().rstrip("/").lower() for o in value.split(",") if o.strip()]
