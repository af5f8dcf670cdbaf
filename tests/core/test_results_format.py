"""results.json format 2: every run is kept, every statistic recomputes from the file alone, format 1 still loads."""

from __future__ import annotations

import copy
import json
from typing import Any

import numpy as np
import pytest

from demoshape.core import maze as maze_mod
from demoshape.core import qlearning, statistics
from demoshape.core.experiment import LearningSettings
from demoshape.core.results_format import FORMAT_VERSION, ResultsFormatError, load_results
from demoshape.core.study import StudyConfig, results_document, run_study
from demoshape.core.transfer import start_for

SMALL = StudyConfig(
    maze="cliff-walk",
    demos=(3,),
    radii=(2.0,),
    fig6_radius=2.0,
    conditions=("none", "init", "shaping", "reward-only"),
    learning=LearningSettings(runs=5, episodes=12, seed=3),
)


@pytest.fixture(scope="module")
def doc() -> dict[str, Any]:
    # through JSON text, as a reader of the file gets it
    return json.loads(json.dumps(results_document(run_study(SMALL)), allow_nan=False))


def _old(doc: dict[str, Any]) -> dict[str, Any]:
    """The same document as format 1 wrote it: no version, no per-run data."""
    old = copy.deepcopy(doc)
    del old["format_version"]
    for c in old["conditions"]:
        del c["per_run"]
    return old


def test_the_document_says_its_version_and_keeps_every_run(doc: dict[str, Any]) -> None:
    assert doc["format_version"] == FORMAT_VERSION == 2
    loaded = load_results(doc)
    assert loaded.version == 2 and list(loaded.runs) == [c["name"] for c in doc["conditions"]]
    for c in doc["conditions"]:
        data = loaded.run_data(c["name"])
        assert data.returns.shape == data.steps.shape == (5, 12)
        assert all(isinstance(v, int) for row in c["per_run"]["returns"] for v in row)  # integral: ints
        np.testing.assert_array_equal(data.rng_state, qlearning.seed_states(3, 5))


def test_every_summary_recomputes_exactly_from_the_runs(doc: dict[str, Any]) -> None:
    loaded = load_results(doc)
    none = loaded.run_data("none").returns
    for c in doc["conditions"]:
        data = loaded.run_data(c["name"])
        curve = statistics.curve(data.returns)
        assert curve.mean.tolist() == c["mean_return"]
        assert curve.std.tolist() == c["std_return"]
        assert curve.ci_low.tolist() == c["ci_low"] and curve.ci_high.tolist() == c["ci_high"]
        assert data.steps.mean(axis=0).tolist() == c["mean_steps"]
        total = statistics.curve(data.returns.sum(axis=1)[:, None])
        assert c["total_return"] == {
            "mean": float(total.mean[0]),
            "ci_low": float(total.ci_low[0]),
            "ci_high": float(total.ci_high[0]),
        }
        assert statistics.settle_episode(curve.mean) == c["settle_episode"]
        assert int((data.steps >= SMALL.learning.max_steps).sum()) == c["truncated_episodes"]
        if c["kind"] != "none":
            assert statistics.compare(data.returns, none) == c["vs_none"]
    steps = sum(int(loaded.run_data(c["name"]).steps.sum()) for c in doc["conditions"])
    assert steps == doc["timing"]["agent_steps"]


def test_a_run_reruns_from_its_recorded_generator_state_alone(doc: dict[str, Any]) -> None:
    """Run 3 of ``none`` from nothing but the file: its start state, the maze and the learning settings."""
    loaded = load_results(doc)
    m = maze_mod.parse("\n".join(doc["maze"]["layout"]), name=doc["maze"]["name"])
    learning = doc["config"]["learning"]
    nxt, rew, terminal = m.tables()
    q = start_for("none", m, None, learning["gamma"]).q[None].copy()
    rng = loaded.run_data("none").rng_state[3:4].copy()
    returns, steps = qlearning.learn(
        q,
        rng,
        nxt,
        rew,
        terminal,
        None,
        m.index(m.start),
        learning["alpha"],
        learning["gamma"],
        learning["epsilon"],
        learning["episodes"],
        learning["max_steps"],
    )
    assert returns[0].tolist() == loaded.run_data("none").returns[3].tolist()
    assert steps[0].tolist() == loaded.run_data("none").steps[3].tolist()


def test_a_format_1_document_still_loads_without_runs(doc: dict[str, Any]) -> None:
    old = _old(doc)
    loaded = load_results(old)
    assert loaded.version == 1 and loaded.runs == dict.fromkeys(loaded.runs)
    with pytest.raises(ResultsFormatError, match="format 1 keeps no per-run data"):
        loaded.run_data("none")
    with pytest.raises(KeyError, match="no condition 'nope'"):
        loaded.run_data("nope")
    # every key format 1 had is still there, with the same value
    assert {k: v for k, v in doc.items() if k != "format_version"}.keys() == old.keys()


def test_the_report_reads_both_versions(doc: dict[str, Any]) -> None:
    from demoshape.presentation import report

    for d in (doc, _old(doc)):
        assert "Fig. 6" in report.build(d, [], [])


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.update(format_version=3), r"'format_version': 3 is newer than this demoshape reads"),
        (lambda d: d.update(format_version=0), r"'format_version': 0 is not a known version"),
        (lambda d: d.update(format_version="2"), r"'format_version': expected an integer"),
        (lambda d: d.update(format_version=True), r"'format_version': expected an integer"),
        (lambda d: d.pop("conditions"), r"field 'conditions'"),
        (lambda d: d["conditions"][1].pop("per_run"), r"conditions\[1\] \(init d=3 r=2\), field 'per_run': missing"),
        (
            lambda d: d["conditions"][0]["per_run"]["steps"].pop(),
            r"'per_run.steps': shape \(4, 12\), expected \(5, 12\)",
        ),
        (lambda d: d["conditions"][0]["per_run"]["rng_state"].pop(), r"'per_run.rng_state': 4 states, expected 5"),
        (lambda d: d["conditions"][0]["per_run"]["rng_state"].__setitem__(0, "zz"), r"'per_run'"),
    ],
)
def test_a_document_it_cannot_read_is_a_clear_error(doc: dict[str, Any], change: Any, message: str) -> None:
    bad = copy.deepcopy(doc)
    change(bad)
    with pytest.raises(ResultsFormatError, match=message):
        load_results(bad)


def test_not_an_object() -> None:
    with pytest.raises(ResultsFormatError, match="a JSON object, got list"):
        load_results([])  # type: ignore[arg-type]  # the wrong type is the point
