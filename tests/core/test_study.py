"""The study end to end (small), its documents, statistics, and the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from demoshape import cli
from demoshape.core import statistics
from demoshape.core.experiment import LearningSettings
from demoshape.core.study import (
    StudyConfig,
    bot_demonstrations,
    plan,
    results_document,
    run_study,
    with_learning,
)

SMALL = StudyConfig(
    maze="cliff-walk",
    demos=(3, 6),
    radii=(0.0, 2.0),
    fig6_radius=2.0,
    learning=LearningSettings(runs=6, episodes=30),
    source_rl_ticks=200_000,
)


def test_plan_covers_both_sweeps_without_duplicates() -> None:
    analyses, conditions = plan(SMALL)
    names = [c[0] for c in conditions]
    assert names == [
        "none",
        "init d=3 r=2",
        "init d=6 r=2",
        "init d=6 r=0",
        "rl-value",
        "shaping d=6 r=2",
        "flat d=6 r=2",
        "reward-only",
        "init-v d=6 r=2",
        "oracle-shape",
        "oracle-q",
    ]
    assert analyses == [(3, 2.0), (6, 2.0), (6, 0.0)]
    # the oracles need no demonstrations, init-v shaping's analysis
    only = plan(StudyConfig(conditions=("oracle-shape", "oracle-q", "reward-only")))
    assert only == (
        [],
        [
            ("reward-only", "reward-only", None, None),
            ("oracle-shape", "oracle-shape", None, None),
            ("oracle-q", "oracle-q", None, None),
        ],
    )
    assert plan(StudyConfig(conditions=("init-v",), demos=(7,), fig6_radius=5.0, radii=(5.0,)))[0] == [(7, 5.0)]


def test_study_document_has_the_documented_shape() -> None:
    doc = results_document(run_study(SMALL))
    assert set(doc) >= {"config", "maze", "analyses", "conditions", "timing"}
    assert doc["maze"]["optimal_return"] == -41.0
    for a in doc["analyses"]:
        assert len(a["coefficients"]) == 6 and a["r2"] <= 1.0
    for c in doc["conditions"]:
        assert len(c["mean_return"]) == len(c["std_return"]) == 30
        assert len(c["greedy_return"]) == c["runs"] == 6
        assert all(g is None or g <= -41.0 for g in c["greedy_return"])
    assert doc["timing"]["agent_steps"] > 0
    json.dumps(doc, allow_nan=False)


def test_the_same_seed_gives_the_same_numbers() -> None:
    a = results_document(run_study(SMALL))
    b = results_document(run_study(SMALL))
    assert [c["mean_return"] for c in a["conditions"]] == [c["mean_return"] for c in b["conditions"]]


def test_bot_demonstrations_stop_at_the_requested_number_of_successes() -> None:
    demos = bot_demonstrations(25, seed=3)
    assert sum(d.success for d in demos) == 25 and demos[-1].success


def test_confidence_band_and_comparison() -> None:
    rng = np.random.default_rng(0)
    base = rng.normal(-100, 5, (40, 20))
    better = base + np.where(np.arange(20) < 5, 30.0, 0.0)
    c = statistics.curve(better)
    assert np.all(c.ci_low <= c.mean) and np.all(c.mean <= c.ci_high)
    result = statistics.compare(better, base)
    assert result["better"] == [1, 2, 3, 4, 5] and result["worse"] == []
    assert statistics.compare(base, base) == {"better": [], "worse": []}


def test_settle_episode() -> None:
    curve = np.concatenate([np.linspace(-1000, -100, 20), np.full(80, -100.0)])
    assert 10 < statistics.settle_episode(curve) <= 30
    assert statistics.settle_episode(np.full(50, -7.0)) == 1


def test_reproduce_and_analyze_from_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    code = cli.main(
        [
            "reproduce",
            "--maze",
            "cliff-walk",
            "--runs",
            "4",
            "--episodes",
            "12",
            "--demos",
            "3,5",
            "--radii",
            "0,2",
            "--out",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0
    doc = json.loads((out / "results.json").read_text())
    assert doc["config"]["learning"]["runs"] == 4
    report = (out / "report.html").read_text()
    assert "Fig. 6" in report and "<script" in report
    assert "Transfer scorecard" in report and "<h3>Against reward-only</h3>" in report
    printed = capsys.readouterr().out
    assert "scorecard against reward-only (threshold" in printed and "scorecard against none" in printed
    assert "IQM [95 % CI]" in printed
    # each condition: a row of the curves' table, one of each scorecard table and one of the greedy optimum's
    assert sum(line.startswith("init d=5 r=2 ") for line in printed.splitlines()) == 4
    assert "greedy policy from the start, evaluated every block of episodes (block resolution)" in printed
    assert "<script src" not in report.replace(' type="text/javascript"', "")  # plotly.js is inlined
    # its demonstrations feed both commands again
    again = tmp_path / "again"
    assert (
        cli.main(
            [
                "reproduce",
                "--maze",
                "cliff-walk",
                "--runs",
                "4",
                "--episodes",
                "12",
                "--demos",
                "3,5",
                "--radii",
                "0,2",
                "--demos-file",
                str(out / "demos.jsonl"),
                "--out",
                str(again),
                "--quiet",
            ]
        )
        == 0
    )
    first = json.loads((again / "results.json").read_text())
    assert [c["mean_return"] for c in first["conditions"]] == [c["mean_return"] for c in doc["conditions"]]
    assert (
        cli.main(["analyze", "--demos-file", str(out / "demos.jsonl"), "--radius", "2", "--out", str(tmp_path / "an")])
        == 0
    )
    analysis = json.loads((tmp_path / "an" / "analysis.json").read_text())
    d = analysis["domain"]
    assert (d["x_min"], d["x_max"], d["y_min"], d["y_max"]) == (0, 80, -100, 100)
    assert len(analysis["counts"]) == 81 and len(analysis["counts"][0]) == 201
    assert len(analysis["beacons"]) == 5 and len(analysis["coefficients"]) == 6


def test_reproduce_refuses_a_bad_demos_file_naming_the_line(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"episode_id": 1}\n')
    assert cli.main(["reproduce", "--demos-file", str(bad), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert "line 1, field 'episode_id'" in capsys.readouterr().err


def test_reproduce_refuses_too_few_demonstrations(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from demoshape.core import demos_format

    path = tmp_path / "few.jsonl"
    demos_format.write(str(path), bot_demonstrations(2))
    assert (
        cli.main(
            [
                "reproduce",
                "--demos-file",
                str(path),
                "--demos",
                "5",
                "--radii",
                "1",
                "--runs",
                "2",
                "--episodes",
                "2",
                "--maze",
                "cliff-walk",
                "--out",
                str(tmp_path / "o"),
                "--quiet",
            ]
        )
        == 2
    )
    assert "needs 5 successful demonstrations" in capsys.readouterr().err


def test_blocks_of_runs_give_the_same_study() -> None:
    a = results_document(run_study(SMALL))
    b = results_document(run_study(SMALL, runs_per_block=4))
    assert [c["mean_return"] for c in a["conditions"]] == [c["mean_return"] for c in b["conditions"]]
    assert [c["greedy_return"] for c in a["conditions"]] == [c["greedy_return"] for c in b["conditions"]]


def test_episode_ranges() -> None:
    from demoshape.presentation.report import episode_ranges

    assert episode_ranges([1, 2, 3, 7, 9, 10]) == "1-3, 7, 9-10"
    assert episode_ranges([]) == "none"


def test_config_round_trips_through_its_document() -> None:
    again = StudyConfig.from_dict(json.loads(json.dumps(SMALL.to_dict())))
    assert again.to_dict() == SMALL.to_dict()
    assert again.units == 11 * 6 * 30  # 11 conditions (plan), 6 runs, 30 episodes


def test_partial_results_arrive_after_each_condition() -> None:
    seen: list[int] = []
    run_study(SMALL, on_condition=lambda partial: seen.append(len(partial.conditions)))
    assert seen == list(range(1, 12))


def test_a_layout_given_as_text() -> None:
    from dataclasses import replace

    config = replace(SMALL, maze="mine", layout="S...\n.CC.\n...G\n", conditions=("none", "reward-only"))
    doc = results_document(run_study(config))
    assert doc["maze"]["name"] == "mine" and doc["maze"]["optimal_return"] == -5.0


def test_the_scorecard_compares_every_condition_with_the_baseline_and_none() -> None:
    from dataclasses import replace

    config = replace(SMALL, conditions=("none", "init", "reward-only"), demos=(3,), radii=(2.0,))
    config = with_learning(config, runs=4, episodes=12)
    doc = results_document(run_study(config))
    card = doc["scorecard"]
    assert card["baseline"] == doc["config"]["baseline"] == "reward-only"
    assert list(card["against"]) == ["reward-only", "none"]
    curves = {c["name"]: c for c in doc["conditions"]}
    for base, against in card["against"].items():
        assert [r["name"] for r in against["conditions"]] == list(curves)
        for r in against["conditions"]:
            first = curves[r["name"]]["mean_return"][0] - curves[base]["mean_return"][0]
            assert r["jumpstart"] == pytest.approx(first, rel=1e-12, abs=1e-9)
            assert len(r["episodes"]["p_raw"]) == len(r["episodes"]["p_holm"]) == 12
    json.dumps(card, allow_nan=False)
    chosen = results_document(run_study(replace(config, baseline="none")))["scorecard"]
    assert chosen["baseline"] == "none" and list(chosen["against"]) == ["none"]
    assert chosen["against"]["none"] == card["against"]["none"]


def test_the_baseline_must_be_one_of_the_conditions(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert StudyConfig(conditions=("none", "init")).scorecard_baseline == "none"
    assert StudyConfig(conditions=("init",), demos=(3,), radii=(2.0,)).scorecard_baseline == "init d=3 r=2"
    assert StudyConfig(conditions=("none", "init"), demos=(3,), radii=(2.0,), baseline="init d=3 r=2")
    with pytest.raises(ValueError, match=r"baseline 'reward-only' is not one of the study's conditions: none$"):
        StudyConfig(conditions=("none",), baseline="reward-only")
    argv = ["reproduce", "--conditions", "none,init", "--baseline", "reward-only", "--out", str(tmp_path), "--quiet"]
    assert cli.main(argv) == 2
    assert "baseline 'reward-only' is not one of the study's conditions" in capsys.readouterr().err
