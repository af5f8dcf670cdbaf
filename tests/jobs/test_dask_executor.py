"""The Dask executor against a real scheduler and worker on loopback: the same numbers as the local executor."""

from __future__ import annotations

from demoshape.core.experiment import LearningSettings
from demoshape.core.study import StudyConfig, results_document, run_study
from demoshape.server.jobs.dask_executor import DaskExecutor

SMALL = StudyConfig(
    maze="cliff-walk",
    demos=(3,),
    radii=(1.0,),
    fig6_radius=1.0,
    source_rl_ticks=100_000,
    learning=LearningSettings(runs=6, episodes=20, seed=3),
)


def test_a_study_through_dask_equals_the_local_one(scheduler: str) -> None:
    executor = DaskExecutor(scheduler)
    try:
        executor.client.wait_for_workers(1, timeout=60)
        seen: list[int] = []
        remote = results_document(
            run_study(SMALL, executor=executor, runs_per_block=2, progress=lambda _n, done, _t: seen.append(done))
        )
    finally:
        executor.close()
    local = results_document(run_study(SMALL))
    for a, b in zip(local["conditions"], remote["conditions"], strict=True):
        assert a["name"] == b["name"]
        assert a["mean_return"] == b["mean_return"]
        assert a["greedy_return"] == b["greedy_return"]
    assert seen == sorted(seen) and seen[-1] == len(local["conditions"]) * 6 * 20
