"""The worker process ``demoshape serve`` starts beside itself, so that serving alone does everything."""

from __future__ import annotations

import logging
import multiprocessing
import os
from multiprocessing.process import BaseProcess

from demoshape.server.jobs.worker import worker_main
from demoshape.server.settings import Settings

log = logging.getLogger("demoshape.worker")


class EmbeddedWorker:
    """One worker process (spawned, not forked: the server has threads); it exits if the server dies."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.process: BaseProcess | None = None

    def start(self) -> None:
        ctx = multiprocessing.get_context("spawn")
        self.process = ctx.Process(
            target=worker_main, args=(self.settings.worker_config(), os.getpid()), name="demoshape-worker", daemon=True
        )
        self.process.start()

    def alive(self) -> bool:
        return self.process is not None and self.process.is_alive()

    def stop(self, timeout: float = 10.0) -> None:
        """Ask the worker to hand its job back to the queue and exit; kill it if it does not."""
        if self.process is None:
            return
        self.process.terminate()
        self.process.join(timeout)
        if self.process.is_alive():
            log.warning("the worker did not stop in %.0f s: killed", timeout)
            self.process.kill()
            self.process.join()
        self.process = None
