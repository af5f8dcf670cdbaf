"""Sweeps: grid expansion, the checks that name the field, and resuming with the same numbers."""

from __future__ import annotations

import dataclasses
import itertools
from typing import Any

import pytest

from demoshape.core.configs import LearningSettings, StudyConfig
from demoshape.core.sweep import (
    MAX_CELLS,
    SweepError,
    config_key,
    expand,
    run_sweep,
    summary,
    sweep_document,
)

TINY = StudyConfig(
    maze="cliff-walk",
    conditions=("none", "reward-only"),
    learning=LearningSettings(runs=2, episodes=3),
)


def test_grid_is_the_product_first_factor_slowest() -> None:
    sweep = expand(TINY, grid={"scale": [0.1, 1, 10], "alpha": [0.1, 0.2]})
    got = [(c.settings["scale"], c.settings["alpha"]) for c in sweep.cells]
    assert got == list(itertools.product([0.1, 1.0, 10.0], [0.1, 0.2]))
    for c in sweep.cells:
        assert c.config.value_scale.scale == c.settings["scale"]
        assert c.config.learning.alpha == c.settings["alpha"]
        assert c.config.learning.runs == 2 and c.config.maze == "cliff-walk"  # the base's other settings
    assert len({c.key for c in sweep.cells}) == 6
    assert sweep.units == 6 * 2 * 2 * 3
    assert dict(sweep.factors) == {"scale": (0.1, 1.0, 10.0), "alpha": (0.1, 0.2)}


def test_every_section_can_vary_and_radius_sets_both_radii() -> None:
    sweep = expand(
        TINY,
        cells=[
            {"distance_unit": 2.0, "l_model": "ridge", "maze": "fig3", "beacon_seed": 3},
            {"radius": 5, "demos": [4, 8], "epsilon": 0.0},
        ],
    )
    a, b = (c.config for c in sweep.cells)
    assert (a.agent.distance_unit, a.agent.l_model, a.maze, a.beacon_seed) == (2.0, "ridge", "fig3", 3)
    assert (b.radii, b.fig6_radius, b.demos, b.learning.epsilon) == ((5.0,), 5.0, (4, 8), 0.0)
    # a scalar for a list setting is a one-item list
    assert expand(TINY, grid={"demos": [5, 20]}).cells[1].config.demos == (20,)


def test_key_is_the_config_not_the_order() -> None:
    one = expand(TINY, grid={"alpha": [0.1, 0.2], "seed": [1, 2]})
    two = expand(TINY, grid={"seed": [2, 1], "alpha": [0.2, 0.1]})
    assert {c.key for c in one.cells} == {c.key for c in two.cells}
    assert config_key(TINY) == config_key(StudyConfig.from_dict(TINY.to_dict()))
    # the base's own alpha is 0.1: the cell alpha=0.1 is the base itself, and a repeated value is one cell
    assert expand(TINY, grid={"alpha": [0.1]}).cells[0].key == config_key(TINY)
    assert len(expand(TINY, grid={"alpha": [0.1, 0.1]}).cells) == 1


@pytest.mark.parametrize(
    ("grid", "field"),
    [
        ({}, "grid"),
        ({"alpha": []}, "alpha"),
        ({"alfa": [0.1]}, "alfa"),
        ({"alpha": [0.0]}, "alpha"),  # alpha > 0
        ({"epsilon": [1.5]}, "epsilon"),
        ({"runs": [0]}, "runs"),
        ({"runs": [2.5]}, "runs"),  # not an integer
        ({"scale": [10**400]}, "scale"),  # no float holds it
        ({"demos": [[]]}, "demos"),  # at least one item
        ({"l_model": ["svm"]}, "l_model"),
        ({"conditions": [["none", "magic"]]}, "conditions"),
        ({"maze": ["no-such-maze"]}, "maze"),
        ({"baseline": ["init d=5 r=2"]}, "baseline"),  # not among the conditions none, reward-only
        ({"conditions": [["none"]], "baseline": ["reward-only"]}, "baseline"),
        ({"seed": list(range(15)), "alpha": [0.1 * i for i in range(1, 11)], "epsilon": [0.0, 0.1]}, "grid"),
    ],
)
def test_bad_input_names_the_field(grid: dict[str, list[Any]], field: str) -> None:
    with pytest.raises(SweepError) as err:
        expand(TINY, grid=grid)
    assert str(err.value).startswith(field)


def test_cap_and_server_limits() -> None:
    assert len(expand(TINY, grid={"seed": list(range(MAX_CELLS))}).cells) == MAX_CELLS
    with pytest.raises(SweepError, match=r"^cells: 201 cells"):
        expand(TINY, cells=[{"seed": i} for i in range(MAX_CELLS + 1)])
    expand(TINY, grid={"runs": [2000]})  # the domain allows it ...
    with pytest.raises(SweepError, match=r"^runs: must be <= 1000"):
        expand(TINY, grid={"runs": [2000]}, server=True)  # ... the server does not
    with pytest.raises(SweepError, match=r"^grid: give either"):
        expand(TINY)


def _numbers(doc: dict[str, Any]) -> dict[str, Any]:
    """What a cell measured (its wall times aside)."""
    return {
        "conditions": [{k: v for k, v in c.items() if k != "wall_s"} for c in doc["conditions"]],
        "scorecard": doc["scorecard"],
        "config": doc["config"],
    }


def test_resume_gives_the_numbers_of_an_uninterrupted_sweep() -> None:
    sweep = expand(TINY, grid={"alpha": [0.1, 0.5], "epsilon": [0.05, 0.2]})
    whole = run_sweep(sweep)
    seen: list[str] = []
    half = {c.key: whole[c.key] for c in sweep.cells[:2]}
    progress: list[tuple[int, int]] = []
    resumed = run_sweep(
        sweep,
        finished=half,
        on_cell=lambda cell, _doc: seen.append(cell.key),
        progress=lambda _s, d, t: progress.append((d, t)),
    )
    assert seen == [c.key for c in sweep.cells[2:]]  # only the unfinished cells ran
    assert progress[0][0] >= 2 * 2 * 3 and progress[-1] == (sweep.units, sweep.units)
    for c in sweep.cells:
        assert _numbers(dict(resumed[c.key])) == _numbers(dict(whole[c.key]))
    # the cells differ from each other: the settings reach the learning
    assert (
        _numbers(dict(whole[sweep.cells[0].key]))["conditions"]
        != _numbers(dict(whole[sweep.cells[3].key]))["conditions"]
    )


def test_a_crash_keeps_the_finished_cells() -> None:
    sweep = expand(TINY, grid={"seed": [1, 2, 3]})
    stored: dict[str, Any] = {}

    def stop_in_third(stage: str, done: int, total: int) -> None:
        if done > 2 * sweep.cells[0].config.units:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(sweep, on_cell=lambda cell, doc: stored.__setitem__(cell.key, doc), progress=stop_in_third)
    assert list(stored) == [c.key for c in sweep.cells[:2]]
    doc = sweep_document(sweep, stored, reference=lambda c: f"cells/{c.key}/results.json")
    assert [c["status"] for c in doc["cells"]] == ["done", "done", "pending"]
    assert (doc["done"], doc["total"]) == (2, 3)
    assert doc["cells"][0]["results"] == f"cells/{sweep.cells[0].key}/results.json"
    assert doc["factors"] == {"seed": [1, 2, 3]}


def test_summary_is_the_scorecard_against_the_baseline() -> None:
    sweep = expand(TINY, grid={"seed": [4]})
    doc = dict(run_sweep(sweep)[sweep.cells[0].key])
    s = summary(doc)
    card = doc["scorecard"]
    assert s["baseline"] == "reward-only" == card["baseline"]
    none = next(r for r in card["against"]["reward-only"]["conditions"] if r["name"] == "none")
    row = s["conditions"][0]
    assert row["name"] == "none"
    assert row["auc_gain"] == none["auc_gain"] and row["jumpstart"] == none["jumpstart"]
    assert row["auc"] == pytest.approx(sum(doc["conditions"][0]["mean_return"]))
    assert row["probability_of_improvement"] == none["probability_of_improvement"]
    assert row["holm_better"] == len(none["episodes"]["significant"]["holm"]["better"])
    assert dataclasses.is_dataclass(sweep.cells[0].config)
