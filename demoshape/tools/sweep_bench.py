"""The sweep benchmark: one small sweep of fig3 studies run locally and then on a 2-worker loopback Dask cluster.

Each cell is the issue's unit of a sweep (fig3, 40 runs x 100 episodes, conditions none, reward-only and init at
100 demonstrations and r = 2), the cells differ in V's scale. The figures are cells per minute both ways, the Dask
run's wall time as a ratio of the local one (measured in the same run), and what 100 cells would take locally at
the measured rate. Both runs must give the same numbers (every condition's per-run returns), or the bench fails.
"""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from demoshape.core import sweep
from demoshape.core.configs import LearningSettings, StudyConfig
from demoshape.core.study import bot_demonstrations

SCALES = (0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0)
"""The swept values: one cell each (the first ``cells`` of them are run)."""


def _base() -> StudyConfig:
    return StudyConfig(
        maze="fig3",
        demos=(100,),
        radii=(2.0,),
        fig6_radius=2.0,
        conditions=("none", "reward-only", "init"),
        learning=LearningSettings(runs=40, episodes=100),
    )


def _returns(docs: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
    return {key: [c["per_run"]["returns"] for c in doc["conditions"]] for key, doc in docs.items()}


def run_sweep_bench(cells: int = 6, workers: int = 2) -> dict[str, Any]:
    """Runs the sweep locally, then on Dask; returns the figures (raises if the two disagree)."""
    from demoshape.server.jobs.dask_executor import DaskExecutor
    from demoshape.tools.dask_local import local_cluster

    plan = sweep.expand(_base(), grid={"scale": list(SCALES[:cells])})
    demos = bot_demonstrations(100, seed=0)
    sweep.run_sweep(sweep.expand(_base(), grid={"scale": [SCALES[0]]}), demos=demos)  # JIT warm-up, untimed
    start = time.perf_counter()
    local = sweep.run_sweep(plan, demos=demos)
    local_s = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as folder, local_cluster(Path(folder), workers=workers) as address:
        executor = DaskExecutor(address)
        try:
            sweep.run_sweep(sweep.expand(_base(), grid={"scale": [SCALES[0]]}), executor=executor, demos=demos)
            start = time.perf_counter()
            remote = sweep.run_sweep(plan, executor=executor, demos=demos)
            dask_s = time.perf_counter() - start
        finally:
            executor.close()
    if _returns(local) != _returns(remote):
        raise RuntimeError("the sweep on Dask did not give the local numbers")
    n = len(plan.cells)
    return {
        "cells": n,
        "cell": "fig3, 40 runs x 100 episodes, none + reward-only + init (100 demonstrations, r = 2)",
        "cores": os.cpu_count(),
        "dask_workers": workers,
        "local_s": local_s,
        "dask_s": dask_s,
        "local_cells_per_min": 60 * n / local_s,
        "dask_cells_per_min": 60 * n / dask_s,
        "dask_vs_local": dask_s / local_s,
        "local_100_cells_s": 100 * local_s / n,
    }
