"""What each kind of job computes, from its recorded parameters: the only place jobs meet the domain.

An analysis counts visits and fits L for each radius over exactly the demonstrations recorded in its params;
a run is the domain's study (:func:`demoshape.core.study.run_study`) over the demonstrations of its analysis (or the
scripted demonstrator's, as ``demoshape reproduce`` uses without ``--demos-file``), so a run's ``results.json``
is the same document, number for number, as ``reproduce`` gives for the same demonstrations and seed. A sweep is
the domain's :func:`~demoshape.core.sweep.run_sweep`: one such study per cell, skipping the finished ones.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from demoshape.core import sweep
from demoshape.core.analysis import analyze
from demoshape.core.configs import AgentSettings
from demoshape.core.demos_format import Demonstration
from demoshape.core.study import Executor, StudyConfig, StudyResult, local_executor, results_document, run_study

Tick = Callable[[int, str | None], None]
"""Progress: (units done, stage). May raise to stop the job."""


def analysis_units(params: dict[str, Any]) -> int:
    return len(params["radii"])


def compute_analysis(params: dict[str, Any], demos: Sequence[Demonstration], tick: Tick) -> dict[str, Any]:
    """Per radius: the counts, beacons, coefficients and R^2 (the ``analysis.json`` document of each)."""
    out: dict[str, Any] = {"radii": {}}
    agent = AgentSettings.from_dict(params.get("agent", {}))  # an analysis recorded before these settings: defaults
    for i, radius in enumerate(params["radii"]):
        tick(i, f"radius {radius:g}")
        result = analyze(demos, radius, beacon_seed=params.get("beacon_seed", 0), agent=agent)
        out["radii"][f"{radius:g}"] = result.to_dict()
    return out


def run_units(config: StudyConfig) -> int:
    return config.units


def compute_run(
    config: StudyConfig,
    demos: Sequence[Demonstration] | None,
    tick: Tick,
    on_partial: Callable[[dict[str, Any]], None],
    executor: Executor = local_executor,
    runs_per_block: int | None = None,
) -> dict[str, Any]:
    """The study; ``on_partial`` receives the results document after each condition, for live views."""

    def progress(stage: str, done: int, _total: int) -> None:
        tick(done, stage)

    def partial(result: StudyResult) -> None:
        on_partial(results_document(result, partial=True))

    result = run_study(config, demos, progress, executor=executor, runs_per_block=runs_per_block, on_condition=partial)
    return results_document(result)


def sweep_plan(params: dict[str, Any]) -> sweep.Sweep:
    """The sweep a job's params describe (checked when it was submitted, so this does not fail on them)."""
    base = StudyConfig.from_dict(params["base"])
    return sweep.expand(base, grid=params.get("grid"), cells=params.get("cells"))


def compute_sweep(
    plan: sweep.Sweep,
    finished: dict[str, dict[str, Any]],
    demos: Sequence[Demonstration] | None,
    tick: Tick,
    on_cell: Callable[[sweep.Cell, dict[str, Any]], None],
    executor: Executor = local_executor,
) -> int:
    """Runs the unfinished cells one after another (``on_cell`` stores each); returns the cells run now."""

    ran = 0

    def progress(stage: str, done: int, _total: int) -> None:
        tick(done, stage[:128])

    def stored(cell: sweep.Cell, doc: dict[str, Any]) -> None:
        nonlocal ran
        ran += 1
        on_cell(cell, doc)

    sweep.run_sweep(plan, finished, stored, progress, executor, demos)
    return ran
