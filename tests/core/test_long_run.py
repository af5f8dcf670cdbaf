"""Transfer changes the speed, never the answer: after a long run every condition's greedy policy is optimal."""

from __future__ import annotations

import numpy as np
import pytest

from demoshape.core import maze
from demoshape.core.experiment import LearningSettings
from demoshape.core.study import StudyConfig, results_document, run_study
from demoshape.core.transfer import KINDS


@pytest.mark.slow
@pytest.mark.parametrize("layout", maze.SHIPPED)
def test_every_condition_ends_at_the_bfs_optimum_on_every_shipped_layout(layout: str) -> None:
    config = StudyConfig(
        maze=layout,
        demos=(20,),
        radii=(2.0,),
        fig6_radius=2.0,
        source_rl_ticks=2_000_000,
        learning=LearningSettings(runs=4, episodes=100_000, epsilon=0.1, seed=1, block=100_000),
    )
    doc = results_document(run_study(config))
    optimal = doc["maze"]["optimal_return"]
    assert {c["kind"] for c in doc["conditions"]} == set(KINDS)
    for c in doc["conditions"]:
        assert c["greedy_return"] == [optimal] * 4, c["name"]
        assert np.max(c["mean_return"]) <= optimal
