"""The job worker: claims queued jobs from the database, computes them, records progress, results and errors.

``demoshape serve`` starts one worker process beside itself (``embedded_worker``); ``demoshape worker`` runs
one on its own. The database is the only thing they share with the server, so a worker can live anywhere the
database is reachable, and a server restart loses nothing: a running job whose worker stopped beating is
queued again and rerun. A worker runs at lower CPU priority than the game ticker, and an embedded worker
exits when its server dies.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import threading
import time
import traceback
import uuid
from dataclasses import dataclass
from typing import Any

from sqlalchemy.orm import Session, sessionmaker

from demoshape.core import qlearning
from demoshape.core.study import Executor, StudyConfig, local_executor
from demoshape.core.sweep import cell_label, summary
from demoshape.server.jobs import work
from demoshape.server.jobs.config import WorkerConfig
from demoshape.storage import data, jobs, sweeps
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import JobKind, JobStatus

log = logging.getLogger("demoshape.worker")
POLL_SECONDS = 0.5
"""How often an idle worker looks for a queued job (one indexed read)."""


class Stop(Exception):
    """Raised from the progress hook to end the computation: ``cancelled``, ``lost`` or ``shutdown``."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@dataclass
class _Flags:
    done: int = 0
    stage: str | None = None
    cancel: bool = False
    lost: bool = False
    stopped: bool = False


class JobRunner:
    def __init__(
        self,
        maker: sessionmaker[Session],
        settings: WorkerConfig,
        name: str | None = None,
        parent_pid: int | None = None,
    ) -> None:
        self.maker = maker
        self.settings = settings
        self.name = name or f"worker-{os.getpid()}-{uuid.uuid4().hex[:6]}"
        self.parent_pid = parent_pid
        self.shutdown = threading.Event()
        self._executor: Executor | None = None
        self._next_requeue = 0.0

    # --- the loop -------------------------------------------------------------------------------------

    def run_forever(self) -> None:
        while not self.shutdown.is_set() and not self._orphaned():
            try:
                if not self.run_one():
                    self.shutdown.wait(POLL_SECONDS)
            except Exception:  # the database went away for a moment: try again shortly
                log.exception("worker loop")
                self.shutdown.wait(2.0)

    def run_one(self) -> bool:
        """Claim and compute one job; False when there was none."""
        if time.monotonic() >= self._next_requeue:
            self._next_requeue = time.monotonic() + self.settings.job_stale_seconds / 2
            with self.maker.begin() as db:
                stale = jobs.requeue_stale(db, jobs.stale_cutoff(self.settings.job_stale_seconds))
            if stale:
                log.warning("queued %d jobs again whose worker stopped", stale)
        with self.maker.begin() as db:
            job = jobs.claim_next(db, self.name)
            if job is None:
                return False
            job_id, kind, params = job.id, job.kind, dict(job.params)
        flags = _Flags()
        beat = threading.Thread(target=self._beat, args=(job_id, flags), daemon=True)
        beat.start()
        try:
            self._compute(job_id, kind, params, flags)
        except Stop as stop:
            with self.maker.begin() as db:
                if stop.reason == "cancelled":
                    jobs.finish(db, job_id, self.name, JobStatus.CANCELLED)
                elif stop.reason == "shutdown":
                    jobs.release(db, job_id, self.name)
        except Exception as exc:
            log.warning("job %s failed: %s", job_id, exc)
            with self.maker.begin() as db:
                jobs.finish(
                    db,
                    job_id,
                    self.name,
                    JobStatus.FAILED,
                    error=f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=8)}",
                )
        finally:
            flags.stopped = True
            beat.join(timeout=5)
        return True

    # --- one job --------------------------------------------------------------------------------------

    def _tick(self, flags: _Flags) -> work.Tick:
        def tick(done: int, stage: str | None) -> None:
            flags.done, flags.stage = done, stage
            if self.shutdown.is_set() or self._orphaned():
                raise Stop("shutdown")
            if flags.cancel:
                raise Stop("cancelled")
            if flags.lost:
                raise Stop("lost")

        return tick

    def _beat(self, job_id: str, flags: _Flags) -> None:
        while not flags.stopped and not flags.lost:
            time.sleep(self.settings.job_heartbeat_seconds)
            if flags.stopped:
                return
            try:
                with self.maker.begin() as db:
                    ours, cancel = jobs.heartbeat(db, job_id, self.name, flags.done, flags.stage)
            except Exception:
                log.exception("heartbeat of job %s", job_id)
                continue
            flags.cancel = flags.cancel or cancel
            if not ours:
                flags.lost = True

    def _compute(self, job_id: str, kind: str, params: dict[str, Any], flags: _Flags) -> None:
        tick = self._tick(flags)
        if kind == JobKind.ANALYSIS:
            self._analysis(job_id, params, tick)
        elif kind == JobKind.RUN:
            self._run(job_id, params, tick)
        elif kind == JobKind.SWEEP:
            self._sweep(job_id, params, tick)
        else:
            raise ValueError(f"unknown job kind {kind!r}")

    def _analysis(self, job_id: str, params: dict[str, Any], tick: work.Tick) -> None:
        with self.maker.begin() as db:
            demos = data.demonstrations_by_ids(db, params["episode_ids"])
        result = work.compute_analysis(params, demos, tick)
        with self.maker.begin() as db:
            row = jobs.analysis_of_job(db, job_id)
            if row is not None:
                row.result = result
            summary = {
                "analysis_id": row.id if row else None,
                "r2": {r: a["r2"] for r, a in result["radii"].items()},
            }
            jobs.finish(db, job_id, self.name, JobStatus.SUCCEEDED, result=summary)

    def _run(self, job_id: str, params: dict[str, Any], tick: work.Tick) -> None:
        config = StudyConfig.from_dict(params["config"])
        demos = None
        if params.get("episode_ids") is not None:
            with self.maker.begin() as db:
                demos = data.demonstrations_by_ids(db, params["episode_ids"])

        def on_partial(doc: dict[str, Any]) -> None:
            with self.maker.begin() as db:
                row = jobs.run_of_job(db, job_id)
                if row is not None:
                    row.result = doc

        result = work.compute_run(
            config,
            demos,
            tick,
            on_partial,
            self.executor(),
            self.settings.dask_runs_per_task if self.settings.dask_scheduler else None,
        )
        with self.maker.begin() as db:
            row = jobs.run_of_job(db, job_id)
            if row is not None:
                row.result = result
            summary = {
                "run_id": row.id if row else None,
                "wall_s": result["timing"]["wall_s"],
                "agent_steps": result["timing"]["agent_steps"],
            }
            jobs.finish(db, job_id, self.name, JobStatus.SUCCEEDED, result=summary)

    def _sweep(self, job_id: str, params: dict[str, Any], tick: work.Tick) -> None:
        plan = work.sweep_plan(params)
        ids = params.get("episode_ids")
        with self.maker.begin() as db:
            row = sweeps.sweep_of_job(db, job_id)
            if row is None:
                raise ValueError(f"job {job_id} has no sweep")
            sweep_id, name = row.id, row.name
            finished = sweeps.finished_results(db, sweep_id)  # an earlier attempt's cells: kept
            demos = data.demonstrations_by_ids(db, ids) if ids is not None else None

        def on_cell(cell: Any, doc: dict[str, Any]) -> None:
            with self.maker.begin() as db:
                sweep_row = sweeps.get_sweep(db, sweep_id)
                assert sweep_row is not None
                sweeps.finish_cell(
                    db,
                    sweep_row,
                    cell.key,
                    run_name=f"{name}: {cell_label(cell)}"[:128],
                    run_params={
                        "config": doc["config"],
                        "sweep_id": sweep_id,
                        "cell": cell.key,
                        "analysis_id": params.get("analysis_id"),
                        "episode_ids": ids,
                    },
                    analysis_id=params.get("analysis_id"),
                    result=doc,
                    summary=summary(doc),
                )

        ran = work.compute_sweep(plan, finished, demos, tick, on_cell, self.executor())
        with self.maker.begin() as db:
            done, total = sweeps.cell_counts(db, sweep_id)
            result = {"sweep_id": sweep_id, "cells": total, "cells_done": done, "cells_run": ran}
            jobs.finish(db, job_id, self.name, JobStatus.SUCCEEDED, result=result)

    def executor(self) -> Executor:
        if self._executor is None:
            if self.settings.dask_scheduler:
                from demoshape.server.jobs.dask_executor import DaskExecutor

                self._executor = DaskExecutor(self.settings.dask_scheduler)
            else:
                self._executor = local_executor
        return self._executor

    def _orphaned(self) -> bool:
        return self.parent_pid is not None and os.getppid() != self.parent_pid


def worker_main(config: WorkerConfig, parent_pid: int | None = None) -> None:
    """Entry point of a worker process (embedded or ``demoshape worker``)."""
    logging.basicConfig(level=logging.WARNING, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    with contextlib.suppress(OSError):
        os.nice(10)
    qlearning.set_threads(config.job_threads)
    engine = make_engine(config.database_url)
    upgrade(engine)
    runner = JobRunner(make_sessionmaker(engine), config, parent_pid=parent_pid)
    signal.signal(signal.SIGTERM, lambda *_: runner.shutdown.set())
    signal.signal(signal.SIGINT, lambda *_: runner.shutdown.set())
    try:
        runner.run_forever()
    finally:
        engine.dispose()
