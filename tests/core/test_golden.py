"""Golden numbers: a small study whose every figure is pinned, so that a change of behaviour shows, not only
nondeterminism (``test_study.py`` checks that one seed gives one answer; this checks that it is today's answer).

The literals are ``results_document(run_study(GOLDEN))`` of the code of the last release (the layout move changed
no behaviour), printed once and pasted. If a change is meant to move them (new physics, a new demonstrator, another
learning rule), recompute and paste them in the same commit, and say why in its message. L's coefficients come
from a least-squares fit (LAPACK), which may differ in the last bits between machines: they are compared to
1e-9 relative; everything else (returns, steps, comparisons) is compared exactly.
"""

from __future__ import annotations

from typing import Any, cast

import pytest

from demoshape.core.experiment import LearningSettings
from demoshape.core.study import StudyConfig, results_document, run_study

GOLDEN = StudyConfig(
    maze="cliff-walk",
    demos=(3,),
    radii=(2.0,),
    fig6_radius=2.0,
    learning=LearningSettings(runs=3, episodes=10, seed=7),
    source_rl_ticks=100_000,
)
"""Every condition kind on the shipped cliff walk, with three scripted demonstrations (about a second)."""

DEMONSTRATIONS = {"episodes": 3, "successful": 3, "episode_ids": ["bot-0-0:0", "bot-0-0:1", "bot-0-0:2"]}
ANALYSES: list[dict[str, Any]] = [
    {
        "demos": 3,
        "radius": 2.0,
        "coefficients": [
            0.19239891669562253,
            -0.05968173009622787,
            -0.048501726229021644,
            -0.05688216725331765,
            -0.02903561757836313,
            0.10644683622966919,
        ],
        "r2": 0.0002836946192503742,
    },
    {
        "demos": 0,
        "radius": None,
        "coefficients": [
            -4.4064258668123015,
            -1294.9360079283972,
            50940.690692790704,
            0.5035013315883841,
            0.25024473262571906,
            3476.4237936432464,
        ],
        "r2": 0.0576726149870217,
    },
]
CONDITIONS = {
    "none": {
        "mean_return": [
            -23402.666666666668,
            -5299.333333333333,
            -2978.3333333333335,
            -2405.6666666666665,
            -3282.6666666666665,
            -2269.0,
            -2972.6666666666665,
            -1072.6666666666667,
            -1457.6666666666667,
            -1697.0,
        ],
        "total_return": -46837.666666666664,
        "greedy_return": [None, None, None],
        "mean_steps": [
            18287.666666666668,
            4573.333333333333,
            2747.3333333333335,
            2207.6666666666665,
            2886.6666666666665,
            2005.0,
            2576.6666666666665,
            1006.6666666666666,
            1358.6666666666667,
            1565.0,
        ],
        "vs_none": None,
    },
    "init d=3 r=2": {
        "mean_return": [
            -811.3333333333334,
            -7827.333333333333,
            -6109.666666666667,
            -3256.3333333333335,
            -5573.666666666667,
            -3882.3333333333335,
            -3970.0,
            -2436.3333333333335,
            -3050.6666666666665,
            -1430.6666666666667,
        ],
        "total_return": -38348.333333333336,
        "greedy_return": [None, None, None],
        "mean_steps": [
            778.3333333333334,
            6936.333333333333,
            5680.666666666667,
            2926.3333333333335,
            5177.666666666667,
            3585.3333333333335,
            3640.0,
            2172.3333333333335,
            2819.6666666666665,
            1364.6666666666667,
        ],
        "vs_none": {"better": [1], "worse": []},
    },
    "rl-value": {
        "mean_return": [
            -2147.3333333333335,
            -1955.0,
            -2216.0,
            -6296.333333333333,
            -3075.6666666666665,
            -4560.0,
            -3486.6666666666665,
            -5903.0,
            -2142.3333333333335,
            -2856.6666666666665,
        ],
        "total_return": -34639.0,
        "greedy_return": [None, None, None],
        "mean_steps": [
            1883.3333333333333,
            1823.0,
            2051.0,
            5669.333333333333,
            2811.6666666666665,
            4131.0,
            3156.6666666666665,
            5474.0,
            2010.3333333333333,
            2427.6666666666665,
        ],
        "vs_none": {"better": [1], "worse": []},
    },
    "shaping d=3 r=2": {
        "mean_return": [
            -9881.666666666666,
            -7209.333333333333,
            -12735.333333333334,
            -1250.3333333333333,
            -1904.3333333333333,
            -3532.0,
            -2750.6666666666665,
            -2064.0,
            -1030.3333333333333,
            -2283.0,
        ],
        "total_return": -44641.0,
        "greedy_return": [None, None, None],
        "mean_steps": [
            7010.666666666667,
            5955.333333333333,
            11019.333333333334,
            1151.3333333333333,
            1805.3333333333333,
            3301.0,
            2519.6666666666665,
            1833.0,
            997.3333333333334,
            2118.0,
        ],
        "vs_none": {"better": [1], "worse": []},
    },
    "flat d=3 r=2": {
        "mean_return": [
            -14871.333333333334,
            -3275.6666666666665,
            -2575.0,
            -3681.3333333333335,
            -2583.0,
            -3010.0,
            -3216.3333333333335,
            -4233.0,
            -1206.6666666666667,
            -1729.3333333333333,
        ],
        "total_return": -40381.666666666664,
        "greedy_return": [None, None, None],
        "mean_steps": [
            13221.333333333334,
            2978.6666666666665,
            2377.0,
            3351.3333333333335,
            2286.0,
            2878.0,
            2952.3333333333335,
            3738.0,
            1140.6666666666667,
            1630.3333333333333,
        ],
        "vs_none": {"better": [], "worse": [8]},
    },
    "reward-only": {
        "mean_return": [
            -5511.333333333333,
            -3604.0,
            -2916.0,
            -3268.6666666666665,
            -2541.3333333333335,
            -2467.0,
            -3210.6666666666665,
            -3911.0,
            -1971.6666666666667,
            -4317.666666666667,
        ],
        "total_return": -33719.333333333336,
        "greedy_return": [None, None, None],
        "mean_steps": [
            5016.333333333333,
            3076.0,
            2718.0,
            3004.6666666666665,
            2442.3333333333335,
            2368.0,
            3045.6666666666665,
            3647.0,
            1872.6666666666667,
            3921.6666666666665,
        ],
        "vs_none": {"better": [1], "worse": [8]},
    },
    "init-v d=3 r=2": {
        "mean_return": [
            -9881.666666666666,
            -7209.333333333333,
            -12735.333333333334,
            -1250.3333333333333,
            -1904.3333333333333,
            -3532.0,
            -2750.6666666666665,
            -2064.0,
            -1030.3333333333333,
            -2283.0,
        ],
        "total_return": -44641.0,
        "greedy_return": [None, None, None],
        "mean_steps": [
            7010.666666666667,
            5955.333333333333,
            11019.333333333334,
            1151.3333333333333,
            1805.3333333333333,
            3301.0,
            2519.6666666666665,
            1833.0,
            997.3333333333334,
            2118.0,
        ],
        "vs_none": {"better": [1], "worse": []},
    },
    "oracle-shape": {
        "mean_return": [
            -12101.333333333334,
            -9687.666666666666,
            -2183.3333333333335,
            -3046.3333333333335,
            -3131.0,
            -2738.6666666666665,
            -4721.666666666667,
            -1480.0,
            -2495.0,
            -1646.3333333333333,
        ],
        "total_return": -43231.333333333336,
        "greedy_return": [None, None, None],
        "mean_steps": [
            10913.333333333334,
            8631.666666666666,
            2018.3333333333333,
            2848.3333333333335,
            2867.0,
            2441.6666666666665,
            4160.666666666667,
            1414.0,
            2297.0,
            1547.3333333333333,
        ],
        "vs_none": {"better": [], "worse": []},
    },
    "oracle-q": {
        "mean_return": [
            -155.0,
            -83.0,
            -88.33333333333333,
            -85.0,
            -246.66666666666666,
            -157.0,
            -84.66666666666667,
            -172.33333333333334,
            -43.0,
            -130.33333333333334,
        ],
        "total_return": -1245.3333333333333,
        "greedy_return": [-41.0, -41.0, -41.0],
        "mean_steps": [
            56.0,
            50.0,
            55.333333333333336,
            52.0,
            81.66666666666667,
            58.0,
            51.666666666666664,
            73.33333333333333,
            43.0,
            64.33333333333333,
        ],
        "vs_none": {"better": [1, 8, 10], "worse": []},
    },
}
AGENT_STEPS = 865640
FORMER_AGENT_STEPS = 633333
"""Agent steps of the six conditions there were before ``init-v`` and the oracles: unchanged by their coming."""
OPTIMAL = -41.0


@pytest.fixture(scope="module")
def doc() -> dict[str, Any]:
    return results_document(run_study(GOLDEN))


def test_the_demonstrations_and_the_maze(doc: dict[str, Any]) -> None:
    assert doc["demonstrations"] == DEMONSTRATIONS
    assert doc["maze"]["optimal_return"] == OPTIMAL
    assert doc["timing"]["agent_steps"] == AGENT_STEPS
    former = [c for c in doc["conditions"] if c["kind"] not in ("init-v", "oracle-shape", "oracle-q")]
    assert sum(sum(map(sum, c["per_run"]["steps"])) for c in former) == FORMER_AGENT_STEPS


def test_the_coefficients_of_l(doc: dict[str, Any]) -> None:
    got = [{k: a[k] for k in ("demos", "radius", "coefficients", "r2")} for a in doc["analyses"]]
    assert [(a["demos"], a["radius"]) for a in got] == [(a["demos"], a["radius"]) for a in ANALYSES]
    for a, want in zip(got, ANALYSES, strict=True):
        assert a["coefficients"] == pytest.approx(want["coefficients"], rel=1e-9, abs=0)
        assert a["r2"] == pytest.approx(want["r2"], rel=1e-9, abs=0)


def test_every_condition_returns_and_steps(doc: dict[str, Any]) -> None:
    got = {
        c["name"]: {
            "mean_return": c["mean_return"],
            "total_return": c["total_return"]["mean"],
            "greedy_return": c["greedy_return"],
            "mean_steps": c["mean_steps"],
            "vs_none": c.get("vs_none"),
        }
        for c in doc["conditions"]
    }
    assert list(got) == list(CONDITIONS)
    for name, want in CONDITIONS.items():
        assert got[name] == want, name


def test_the_scorecard_follows_from_the_pinned_curves(doc: dict[str, Any]) -> None:
    """The scorecard is new (issue 11): its baseline-relative numbers follow from the pinned curves above."""
    card = doc["scorecard"]
    pinned = cast(dict[str, dict[str, Any]], CONDITIONS)
    assert card["baseline"] == "reward-only" and card["oracle"] == "oracle-q"
    oracle = pinned["oracle-q"]
    assert list(card["against"]) == ["reward-only", "none"]
    for base, against in card["against"].items():
        b = pinned[base]
        assert against["threshold"] == b["mean_return"][-1]
        rows = {r["name"]: r for r in against["conditions"]}
        assert list(rows) == list(pinned)
        for name, want in pinned.items():
            row = rows[name]
            assert row["jumpstart"] == pytest.approx(want["mean_return"][0] - b["mean_return"][0], rel=1e-12)
            assert row["auc_gain"] == pytest.approx(want["total_return"] - b["total_return"], rel=1e-12, abs=1e-9)
            assert row["transfer_ratio"] == pytest.approx(
                (want["total_return"] - b["total_return"]) / abs(b["total_return"]), rel=1e-12, abs=1e-15
            )
            reached = [i + 1 for i, m in enumerate(want["mean_return"]) if m >= against["threshold"]]
            assert row["time_to_threshold"] == (reached[0] if reached else None)
            if base == "none" and name != "none":
                assert row["episodes"]["significant"]["raw"] == want["vs_none"]
            share = (want["total_return"] - b["total_return"]) / (oracle["total_return"] - b["total_return"])
            assert row["oracle_share"]["auc"] == pytest.approx(share, rel=1e-12, abs=1e-15)
    summary = {c["name"]: c for c in card["conditions"]}
    for name, want in pinned.items():
        assert summary[name]["auc"] == pytest.approx(want["total_return"], rel=1e-12)
        assert summary[name]["asymptote"] == want["mean_return"][-1]  # 10 % of 10 episodes: the last one
