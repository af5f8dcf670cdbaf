"""The transfer scorecard's formulas: hand-computed cases for each one, properties over generated data."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy import stats

from demoshape.core import intervals, multiple_testing, scorecard, statistics

SCORES = hnp.arrays(
    np.float64,
    st.integers(1, 30),
    elements=st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False),
)
"""Run scores, with ties likely (hypothesis repeats values)."""
P_VALUES = hnp.arrays(np.float64, st.integers(1, 60), elements=st.floats(0, 1))


# --- IQM -----------------------------------------------------------------------------------------------------


def test_iqm_by_hand() -> None:
    assert intervals.iqm([4, 1, 3, 2]) == 2.5  # drop 1 and 4
    assert intervals.iqm([1, 2, 3, 4, 5, 6, 7, 8]) == 4.5  # mean of 3, 4, 5, 6
    assert intervals.iqm([1, 2, 3, 4, 100]) == 3.0  # floor(5 / 4) = 1 dropped at each end
    assert intervals.iqm([10, 1, 3]) == pytest.approx(14 / 3)  # fewer than 4: nothing dropped
    assert intervals.iqm([[1, 2], [3, 4]]) == 2.5  # runs x tasks pooled
    with pytest.raises(ValueError):
        intervals.iqm([])


@settings(max_examples=200, deadline=None)
@given(SCORES)
def test_iqm_lies_within_the_scores_and_is_the_quarter_trimmed_mean(x: np.ndarray) -> None:
    value = intervals.iqm(x)
    assert x.min() <= value <= x.max() or np.isclose(value, x.min()) or np.isclose(value, x.max())
    assert value == pytest.approx(stats.trim_mean(x, 0.25), rel=1e-12, abs=1e-6)
    assert intervals.iqm_rows(np.stack([x, x]))[1] == pytest.approx(value, rel=1e-12, abs=1e-6)


# --- probability of improvement -------------------------------------------------------------------------------


def test_probability_of_improvement_by_hand() -> None:
    # 1 vs 2, 2: two losses; 2 vs 2, 2: two ties (1/2 each); 3 vs 2, 2: two wins -> 3 of 6
    assert intervals.probability_of_improvement([1, 2, 3], [2, 2]) == 0.5
    # 3 beats 1 and 2 and ties 3 (2.5); 4 beats all three (3) -> 5.5 of 6
    assert intervals.probability_of_improvement([3, 4], [1, 2, 3]) == pytest.approx(5.5 / 6)
    assert intervals.probability_of_improvement([5], [1]) == 1.0
    with pytest.raises(ValueError):
        intervals.probability_of_improvement([], [1])


@settings(max_examples=200, deadline=None)
@given(SCORES, SCORES)
def test_probability_of_improvement_is_symmetric(x: np.ndarray, y: np.ndarray) -> None:
    assert intervals.probability_of_improvement(x, x) == 0.5
    p = intervals.probability_of_improvement(x, y)
    assert 0 <= p <= 1
    assert intervals.probability_of_improvement(y, x) == pytest.approx(1 - p, abs=1e-12)
    u = stats.mannwhitneyu(x, y, alternative="two-sided").statistic  # scipy's U counts ties as 1/2 too
    assert p == pytest.approx(u / (x.size * y.size), abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(SCORES, SCORES, st.integers(0, 2**32 - 1))
def test_the_fast_resampled_improvement_is_the_pairwise_count(x: np.ndarray, y: np.ndarray, seed: int) -> None:
    rng = np.random.default_rng(seed)
    ix = rng.integers(0, x.size, size=(5, x.size))
    iy = rng.integers(0, y.size, size=(5, y.size))
    slow = [intervals.probability_of_improvement(x[i], y[j]) for i, j in zip(ix, iy, strict=True)]
    for pairwise in (True, False):
        assert intervals.improvement_rows(x, y, ix, iy, pairwise) == pytest.approx(slow, abs=1e-12)


# --- the bootstrap ----------------------------------------------------------------------------------------------


def test_counts_of_drawn_indices() -> None:
    drawn = np.array([[0, 0, 2], [1, 2, 1]])
    assert intervals.counts(drawn, 3).tolist() == [[2, 0, 1], [0, 2, 1]]


def test_the_bootstrap_resamples_within_each_stratum() -> None:
    # task 0 scores all 0, task 1 all 1: a stratified resample keeps 4 of each, so its IQM is always 0.5;
    # resampling the 8 pooled runs would give anything from 0 to 1.
    scores = np.array([[0.0, 1.0]] * 4)
    assert intervals.iqm_interval(scores, resamples=500) == (0.5, 0.5, 0.5)
    sizes: list[list[tuple[int, ...]]] = []

    def statistic(drawn: list[np.ndarray]) -> np.ndarray:
        sizes.append([a.shape for a in drawn])
        assert all(a.min() >= 0 and a.max() < n for a, n in zip(drawn, (3, 5), strict=True))
        return np.zeros(7)

    intervals.stratified_bootstrap([3, 5], statistic, 7)
    assert sizes == [[(7, 3), (7, 5)]]


def test_a_constant_sample_has_a_point_interval_and_the_seed_fixes_the_interval() -> None:
    assert intervals.iqm_interval([3.0] * 10, resamples=100) == (3.0, 3.0, 3.0)
    x = np.arange(20.0) ** 2
    assert intervals.iqm_interval(x, resamples=300, seed=4) == intervals.iqm_interval(x, resamples=300, seed=4)
    assert intervals.iqm_interval(x, resamples=300, seed=4) != intervals.iqm_interval(x, resamples=300, seed=5)
    with pytest.raises(ValueError):
        intervals.stratified_bootstrap([0], lambda d: d[0], 10)


def test_the_percentile_interval_by_hand() -> None:
    # 101 values 0..100: the 2.5 % and 97.5 % quantiles (linear interpolation) are 2.5 and 97.5
    assert intervals.percentile_interval(np.arange(101.0)) == pytest.approx((2.5, 97.5))
    assert intervals.percentile_interval(np.arange(101.0), 0.5) == pytest.approx((25.0, 75.0))
    with pytest.raises(ValueError):
        intervals.percentile_interval(np.arange(3.0), 1.0)


@settings(max_examples=60, deadline=None)
@given(SCORES, SCORES)
def test_the_intervals_contain_their_point_estimates(x: np.ndarray, y: np.ndarray) -> None:
    value, low, high = intervals.iqm_interval(x, resamples=400)
    assert low <= value <= high
    p, low, high = intervals.improvement_interval(x, y, resamples=400)
    assert 0 <= low <= p <= high <= 1


# --- multiple testing ---------------------------------------------------------------------------------------------


def test_holm_and_benjamini_hochberg_by_hand() -> None:
    p = [0.01, 0.04, 0.03, 0.005]
    # sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04; running max 0.02, 0.03, 0.06, 0.06
    assert multiple_testing.holm(p) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    # sorted times 4/1, 4/2, 4/3, 4/4 = 0.02, 0.02, 0.04, 0.04; running min from the right: the same
    assert multiple_testing.benjamini_hochberg(p) == pytest.approx([0.02, 0.04, 0.04, 0.02])
    assert multiple_testing.holm([0.5, 0.9]).tolist() == [1.0, 1.0]  # capped at 1
    assert multiple_testing.benjamini_hochberg([0.02, 0.02]).tolist() == [0.02, 0.02]  # ties: 2 * 0.02 / 2
    with pytest.raises(ValueError):
        multiple_testing.holm([0.1, float("nan")])


@settings(max_examples=300, deadline=None)
@given(P_VALUES)
def test_corrections_never_lower_p_and_holm_is_the_stricter(p: np.ndarray) -> None:
    h, b = multiple_testing.holm(p), multiple_testing.benjamini_hochberg(p)
    assert np.all(h >= p) and np.all(b >= p)
    assert np.all(h >= b)
    assert np.all(h <= 1) and np.all(b <= 1)
    order = np.argsort(p, kind="stable")
    assert np.all(np.diff(h[order]) >= 0) and np.all(np.diff(b[order]) >= 0)  # the ranking of p is kept


def test_episode_tests_agree_with_the_uncorrected_comparison() -> None:
    rng = np.random.default_rng(3)
    base = rng.normal(0, 1, (12, 40))
    cond = base + np.where(np.arange(40) < 10, 4.0, 0.0) + rng.normal(0, 1, (12, 40))
    cond[:, 39] = base[:, 39] = 5.0  # no variance: p = 1
    tests = multiple_testing.episode_tests(cond, base, 0.05)
    assert tests["significant"]["raw"] == statistics.compare(cond, base)  # type: ignore[index]
    assert tests["p_raw"][39] == 1.0  # type: ignore[index]
    better = {k: set(v["better"]) for k, v in tests["significant"].items()}  # type: ignore[attr-defined]
    assert better["holm"] <= better["bh"] <= better["raw"]
    assert better["holm"] and better["holm"] <= set(range(1, 11))


# --- the scorecard ------------------------------------------------------------------------------------------------

BASE = np.array([[-10.0, -8.0, -6.0], [-12.0, -8.0, -4.0]])
"""Episode 1 mean -11, last -5, each run sums to -24."""
COND = np.array([[-6.0, -5.0, -4.0], [-8.0, -5.0, -2.0]])
"""Episode 1 mean -7, mean curve -7, -5, -3, each run sums to -15."""
ORACLE = np.full((2, 3), -1.0)


def test_the_transfer_metrics_by_hand() -> None:
    assert scorecard.jumpstart(COND, BASE) == 4.0
    assert scorecard.auc(COND) == -15.0 and scorecard.auc(BASE) == -24.0
    assert scorecard.transfer_ratio(COND, BASE) == pytest.approx(9 / 24)
    assert scorecard.transfer_ratio(COND, np.zeros((2, 3))) is None
    assert scorecard.time_to_threshold(COND, -5.0) == 2
    assert scorecard.time_to_threshold(BASE, -5.0) == 3
    assert scorecard.time_to_threshold(BASE, 0.0) is None
    assert scorecard.asymptote(COND) == -3.0  # 10 % of 3 episodes: the last one
    assert scorecard.asymptote(COND, 0.5) == -4.0  # the last two: -5, -3
    assert [scorecard.tail_length(n, 0.1) for n in (1, 3, 10, 15, 30, 100)] == [1, 1, 1, 2, 3, 10]
    assert scorecard.oracle_share(-15.0, -24.0, -3.0) == pytest.approx(9 / 21)
    assert scorecard.oracle_share(-15.0, -24.0, -24.0) is None


def test_the_scorecard_document_by_hand() -> None:
    card = scorecard.scorecard(
        {"reward-only": BASE, "init": COND, "oracle-q": ORACLE},
        scorecard.ScorecardSettings(resamples=200),
    )
    assert card["baseline"] == "reward-only" and card["oracle"] == "oracle-q"
    assert list(card["against"]) == ["reward-only"]  # `none` is not in this study
    against = card["against"]["reward-only"]
    assert against["threshold"] == -5.0
    base_row, init, oracle = against["conditions"]
    assert init["jumpstart"] == 4.0 and init["auc_gain"] == 9.0
    assert init["transfer_ratio"] == pytest.approx(0.375)
    assert init["time_to_threshold"] == 2 and base_row["time_to_threshold"] == 3
    assert init["asymptote_gain"] == 2.0
    assert init["oracle_share"] == {"jumpstart": pytest.approx(0.4), "auc": pytest.approx(3 / 7)}
    assert oracle["oracle_share"] == {"jumpstart": 1.0, "auc": 1.0}
    assert base_row["oracle_share"] == {"jumpstart": 0.0, "auc": 0.0}
    assert init["probability_of_improvement"] == {"value": 1.0, "ci_low": 1.0, "ci_high": 1.0}
    assert base_row["probability_of_improvement"]["value"] == 0.5
    assert base_row["episodes"]["p_raw"] == [1.0, 1.0, 1.0]
    summary = {c["name"]: c for c in card["conditions"]}
    assert summary["init"]["iqm"] == {"value": -15.0, "ci_low": -15.0, "ci_high": -15.0}
    assert summary["init"]["first_episode"] == -7.0 and summary["init"]["asymptote"] == -3.0
    assert card["settings"]["resamples"] == 200 and card["settings"]["baselines"] == ["reward-only", "none"]


def test_without_an_oracle_its_share_is_none_and_a_given_threshold_is_used() -> None:
    card = scorecard.scorecard(
        {"none": BASE, "init": COND},
        scorecard.ScorecardSettings(baselines=("none",), threshold=-7.0, resamples=50),
    )
    assert card["oracle"] is None
    rows = card["against"]["none"]["conditions"]
    assert [r["oracle_share"] for r in rows] == [None, None]
    assert card["against"]["none"]["threshold"] == -7.0
    assert [r["time_to_threshold"] for r in rows] == [3, 1]
    with pytest.raises(ValueError, match="episodes"):
        scorecard.scorecard({"none": BASE, "init": COND[:, :2]}, scorecard.ScorecardSettings(baselines=("none",)))


def test_the_tables_show_the_scorecard() -> None:
    from demoshape.presentation import scorecard_table

    card = scorecard.scorecard(
        {"reward-only": BASE, "init": COND, "oracle-q": ORACLE}, scorecard.ScorecardSettings(resamples=50)
    )
    doc = {"scorecard": card}
    assert scorecard_table.baselines(doc) == ["reward-only"]
    rows = scorecard_table.rows(doc, "reward-only")
    # Holm: episode 2 (-5, -5 against -8, -8) differs in every run, p = 0; episodes 1 and 3 vary (p 0.11, 0.29)
    assert rows[1] == ["init", "+4", "-15", "+37.5%", "2", "-15 [-15, -15]", "1.00 [1.00, 1.00]", "0.43", "1/0"]
    assert rows[0][1:4] == ["+0", "-24", "+0.0%"]
    assert scorecard_table.compact(-1_660_625) == "-1.661M" and scorecard_table.compact(-39_204) == "-39.2k"
    assert "scorecard against reward-only (threshold -5)" in scorecard_table.text(doc)
    assert "<h3>Against reward-only</h3>" in scorecard_table.html_tables(doc)
    assert scorecard_table.baselines({}) == [] and scorecard_table.html_tables({}) == ""  # an older document
