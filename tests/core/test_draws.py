"""Beacon draws: random maze beacons (open, distinct, reproducible) and a study over K placements."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape.core import maze as maze_mod
from demoshape.core.configs import LearningSettings, StudyConfig
from demoshape.core.draws import Draw, draw_maze, draw_seed, draws_document
from demoshape.core.maze import SHIPPED, with_random_beacons
from demoshape.core.study import results_document, run_study

TINY = "S..W\n.W..\n...G\n"


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(SHIPPED), st.integers(0, 2**31))
def test_random_beacons_stand_on_distinct_open_cells_and_repeat_with_the_seed(name: str, seed: int) -> None:
    maze = maze_mod.load(name)
    moved = with_random_beacons(maze, seed)
    cells = [(int(r), int(c)) for r, c in moved.agent_space.beacons[:4]]
    assert len(set(cells)) == 4
    fifth = tuple(int(v) for v in maze.agent_space.beacons[4])
    for cell in cells:
        assert moved.kind(cell) not in (maze_mod.WALL, maze_mod.CLIFF)
        assert cell != moved.goal and cell != fifth
    np.testing.assert_array_equal(moved.agent_space.beacons[4], maze.agent_space.beacons[4])
    np.testing.assert_array_equal(with_random_beacons(maze, seed).agent_space.beacons, moved.agent_space.beacons)
    for table, again in zip(maze.tables(), moved.tables(), strict=True):  # the beacons change no dynamics
        np.testing.assert_array_equal(table, again)


def test_random_beacons_on_a_tiny_maze_use_exactly_the_free_cells() -> None:
    maze = maze_mod.parse(TINY)  # no beacon cells: 5 goes next to the goal
    fifth = tuple(int(v) for v in maze.agent_space.beacons[4])
    free = {maze.cell(int(s)) for s in np.flatnonzero(maze.open_cells())} - {maze.goal, fifth}
    seen: set[tuple[int, int]] = set()
    for seed in range(200):
        seen |= {(int(r), int(c)) for r, c in with_random_beacons(maze, seed).agent_space.beacons[:4]}
    assert seen == free  # every candidate is drawn sometimes, nothing else ever


def test_too_few_cells_is_a_layout_error() -> None:
    maze = maze_mod.parse("S.G\n")
    with pytest.raises(maze_mod.LayoutError, match="free open cells"):
        with_random_beacons(maze, 0)


def test_draw_zero_is_the_maze_itself_and_seeds_follow_the_documented_rule() -> None:
    maze = maze_mod.load("fig3")
    assert draw_maze(maze, 7, 0) is maze
    assert [draw_seed(7, j) for j in range(3)] == [7, 8, 9]
    np.testing.assert_array_equal(
        draw_maze(maze, 7, 2).agent_space.beacons, with_random_beacons(maze, 9).agent_space.beacons
    )


def test_draws_document_hand_computed() -> None:
    def draw(j: int, first: list[float], summed: list[float]) -> Draw:
        return Draw(j, j, [], [], {"a": np.array(first)}, {"a": np.array(summed)})

    doc = draws_document([draw(0, [1, 3], [10, 20]), draw(1, [5, 7], [30, 30])])
    (a,) = doc["conditions"]
    assert a["episode_1"]["per_draw"] == [2.0, 6.0]
    assert a["episode_1"]["mean"] == 4.0
    assert a["episode_1"]["sd"] == pytest.approx(np.sqrt(8.0))  # (2-4)^2 + (6-4)^2 over 1
    assert a["summed"]["min"] == 15.0 and a["summed"]["max"] == 30.0
    assert a["summed"]["run_sd_per_draw"] == pytest.approx([np.sqrt(50.0), 0.0])
    assert a["summed"]["run_sd"] == pytest.approx(np.sqrt(50.0) / 2)


def _config(draws: int) -> StudyConfig:
    return StudyConfig(
        conditions=("none", "init", "reward-only"),
        demos=(5,),
        radii=(2.0,),
        learning=LearningSettings(runs=3, episodes=4),
        beacon_draws=draws,
    )


def test_a_study_over_draws_keeps_draw_zero_as_todays_study() -> None:
    one = results_document(run_study(_config(1)))
    three_result = run_study(_config(3))
    three = results_document(three_result)
    assert "draws" not in one
    for a, b in zip(one["conditions"], three["conditions"], strict=True):  # draw 0 = the K=1 study
        assert a["per_run"] == b["per_run"]
    draws = three["draws"]
    assert draws["count"] == 3 and [p["beacon_seed"] for p in draws["placements"]] == [0, 1, 2]
    by_name = {c["name"]: c for c in draws["conditions"]}
    init = by_name["init d=5 r=2"]
    assert init["summed"]["per_draw"][0] == one["conditions"][1]["total_return"]["mean"]
    assert by_name["none"]["summed"]["sd"] == 0.0  # reads no beacons: the same runs in every draw
    assert by_name["reward-only"]["episode_1"]["sd"] == 0.0
    targets = [p["target_beacons"] for p in draws["placements"]]
    assert targets[0] == one["maze"]["beacons"] and targets[1] != targets[0] and targets[1][4] == targets[0][4]
    sources = [p["source_beacons"] for p in draws["placements"]]
    assert sources[0] == one["analyses"][0]["beacons"] and sources[1] != sources[0]
    assert _config(3).units == (3 + 2 * 1) * 3 * 4  # draws 1.. rerun only the condition that reads beacons


def test_progress_counts_every_draw() -> None:
    seen: list[tuple[str, int, int]] = []
    run_study(_config(2), progress=lambda name, done, total: seen.append((name, done, total)))
    assert seen[-1][1] == seen[-1][2] == _config(2).units
    assert seen[-1][0].startswith("draw 1: init")
