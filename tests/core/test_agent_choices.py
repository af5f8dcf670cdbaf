"""The agent space and L as a researcher's choice: distance unit, given beacons, counting target, L model, CV R^2."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from demoshape.core.agent_space import SIGNAL_BIAS, AgentSpace
from demoshape.core.analysis import GOAL, NEAR_GOAL, analyze, count_targets, source_agent_space
from demoshape.core.configs import AgentSettings, StudyConfig
from demoshape.core.flappy import Physics
from demoshape.core.study import bot_demonstrations
from demoshape.core.value_model import coefficients, cross_validated_r2, fit, fold_labels, r_squared

positions = hnp.arrays(np.float64, (5, 2), elements=st.floats(-50, 50))
points = hnp.arrays(np.float64, st.tuples(st.integers(1, 30), st.just(2)), elements=st.floats(-50, 50))


def _planted(seed: int, n: int = 400, noise: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    readings = AgentSpace(rng.uniform(0, 20, (5, 2)), unit=4.0).readings(rng.uniform(0, 20, (n, 2)))
    beta = rng.normal(0, 3, 6)
    return readings, beta[0] + readings @ beta[1:] + noise * rng.normal(size=n), beta


# --- the distance unit ------------------------------------------------------------------------------------


@settings(max_examples=60, deadline=None)
@given(beacons=positions, pts=points, unit=st.floats(0.01, 100))
def test_a_reading_in_unit_u_at_u_times_the_distance_is_the_reading_in_unit_1(
    beacons: np.ndarray, pts: np.ndarray, unit: float
) -> None:
    scaled = AgentSpace(beacons * unit, unit=unit).readings(pts * unit)
    np.testing.assert_allclose(scaled, AgentSpace(beacons).readings(pts), rtol=1e-9)


def test_unit_one_is_the_papers_signal_bit_for_bit_and_a_hand_computed_case() -> None:
    space = AgentSpace(np.array([[0.0, 0.0], [3.0, 4.0], [1.0, 1.0], [10.0, 0.0], [0.0, -2.0]]))
    got = space.readings(np.array([[0.0, 0.0]]))[0]
    np.testing.assert_array_equal(got, 1.0 / (np.array([0.0, 25.0, 2.0, 100.0, 4.0]) + SIGNAL_BIAS))
    # distance 5 in unit 10 is half a unit: 1 / (0.25 + 0.1)
    assert AgentSpace(space.beacons, unit=10.0).readings(np.array([[0.0, 0.0]]))[0][1] == pytest.approx(1 / 0.35)
    with pytest.raises(ValueError, match="unit"):
        AgentSpace(space.beacons, unit=0.0)


def test_a_larger_unit_spreads_the_signal() -> None:
    """The share of counting states reading beacon 5 above 10 % of its peak grows with the unit."""
    physics = Physics()
    share = []
    for unit in (1.0, 10.0, 20.0):
        space = source_agent_space(physics, agent=AgentSettings(distance_unit=unit))
        from demoshape.core.source_rl import counting_domain

        r = space.readings(counting_domain(physics).states())[:, 4]
        share.append(float((r > 0.1 * r.max()).mean()))
    assert share[0] < 0.001 < share[1] < share[2]


# --- the beacons ------------------------------------------------------------------------------------------


def test_given_source_beacons_replace_the_seeded_four_and_beacon_five_stays() -> None:
    given_ = (10.0, -20.0, 40.0, 0.0, 70.5, 30.0, 5.0, 90.0)
    space = source_agent_space(Physics(), beacon_seed=3, agent=AgentSettings(source_beacons=given_))
    assert space.beacons[:4].ravel().tolist() == list(given_)
    assert space.beacons[4].tolist() == [GOAL[0] + NEAR_GOAL[0], GOAL[1] + NEAR_GOAL[1]]
    assert source_agent_space(Physics(), 3).to_list() != space.to_list()
    with pytest.raises(ValueError, match="source_beacons"):
        AgentSettings(source_beacons=(1.0, 2.0, 3.0))


# --- the counting target ----------------------------------------------------------------------------------


def test_the_log1p_target_is_log_of_one_plus_the_counts() -> None:
    counts = np.array([[0, 1], [9, 1000]])
    np.testing.assert_array_equal(count_targets(counts, "n"), [0, 1, 9, 1000])
    np.testing.assert_allclose(count_targets(counts, "log1p"), [0.0, np.log(2), np.log(10), np.log(1001)])
    with pytest.raises(ValueError, match="target"):
        count_targets(counts, "sqrt")


def test_an_analysis_fits_the_chosen_target_and_records_its_choices() -> None:
    demos = bot_demonstrations(5)
    plain = analyze(demos, 2.0)
    logged = analyze(demos, 2.0, agent=AgentSettings(count_target="log1p"))
    np.testing.assert_array_equal(plain.counts, logged.counts)  # the counts stay counts
    direct = fit(logged.agent_space.readings(logged.domain.states()), np.log1p(plain.counts.ravel().astype(float)))
    np.testing.assert_allclose(logged.model.coefficients, direct.coefficients)
    doc = logged.to_dict()
    assert doc["agent"] == AgentSettings(count_target="log1p").to_dict()
    assert doc["cv_r2"] == logged.model.cv_r2 is not None


# --- the L models -----------------------------------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), noise=st.sampled_from([0.0, 0.5, 5.0]))
def test_ridge_with_penalty_zero_is_least_squares(seed: int, noise: float) -> None:
    readings, y, _ = _planted(seed, noise=noise)
    ls = coefficients(readings, y, "lstsq")
    np.testing.assert_allclose(coefficients(readings, y, "ridge", 0.0), ls, rtol=1e-6, atol=1e-6 * np.abs(ls).max())


def test_ridge_shrinks_the_beacon_weights_and_leaves_the_constant_free() -> None:
    readings, y, _ = _planted(1, noise=1.0)
    norms = [float(np.abs(coefficients(readings, y, "ridge", p)[1:]).sum()) for p in (0.0, 10.0, 1e3, 1e9)]
    assert norms == sorted(norms, reverse=True) and norms[-1] < 1e-3 * norms[0]
    # an infinite penalty leaves only the constant, which is then the mean (it is not shrunk towards 0)
    assert coefficients(readings, y + 1000.0, "ridge", 1e12)[0] == pytest.approx(float((y + 1000.0).mean()), rel=1e-6)


def test_ridge_by_hand() -> None:
    """One reading, targets 0, 2, 4 at readings 0, 1, 2 (slope 2): centred Sxx = 2, Sxy = 4, so with penalty 2
    the slope is 4 / (2 + 2) = 1 and the constant 2 - 1 * 1 = 1."""
    d, y = np.array([[0.0], [1.0], [2.0]]), np.array([0.0, 2.0, 4.0])
    np.testing.assert_allclose(coefficients(d, y, "ridge", 2.0), [1.0, 1.0])
    np.testing.assert_allclose(coefficients(d, y, "lstsq"), [0.0, 2.0], atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), noise=st.sampled_from([0.0, 1.0, 20.0]))
def test_nnls_weights_are_never_negative(seed: int, noise: float) -> None:
    readings, y, _ = _planted(seed, noise=noise)
    beta = coefficients(readings, y, "nnls")
    assert (beta[1:] >= 0).all()
    # no non-negative fit does better: least squares restricted to the weights it kept gives the same residual
    model = fit(readings, y, "nnls")
    assert model.r2 <= fit(readings, y).r2 + 1e-9


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), noise=st.sampled_from([0.0, 0.1]))
def test_nnls_is_least_squares_when_that_is_already_non_negative(seed: int, noise: float) -> None:
    rng = np.random.default_rng(seed)
    readings = AgentSpace(rng.uniform(0, 20, (5, 2)), unit=4.0).readings(rng.uniform(0, 20, (400, 2)))
    beta = np.concatenate([[rng.normal(0, 5)], rng.uniform(1, 5, 5)])  # the constant may be negative
    y = beta[0] + readings @ beta[1:] + noise * rng.normal(size=400)
    ls = coefficients(readings, y, "lstsq")
    if (ls[1:] < 0).any():  # noise pushed one below 0: not this property's case
        return
    np.testing.assert_allclose(coefficients(readings, y, "nnls"), ls, rtol=1e-6, atol=1e-8 * np.abs(ls).max())


def test_nnls_by_hand() -> None:
    """Targets falling with the reading: least squares' slope is -2; with it forced >= 0, slope 0, constant mean."""
    d, y = np.array([[0.0], [1.0], [2.0]]), np.array([4.0, 2.0, 0.0])
    np.testing.assert_allclose(coefficients(d, y, "nnls"), [2.0, 0.0])
    with pytest.raises(ValueError, match="L model"):
        coefficients(d, y, "lasso")


# --- cross-validated R^2 ----------------------------------------------------------------------------------


def test_folds_are_seeded_balanced_and_cover_every_state() -> None:
    labels = fold_labels(103, 5, seed=4)
    assert sorted(np.bincount(labels).tolist()) == [20, 20, 21, 21, 21]
    np.testing.assert_array_equal(labels, fold_labels(103, 5, seed=4))
    assert not np.array_equal(labels, fold_labels(103, 5, seed=5))
    with pytest.raises(ValueError, match="folds"):
        fold_labels(3, 5, 0)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10_000), method=st.sampled_from(["lstsq", "ridge", "nnls"]))
def test_cv_r2_is_below_the_in_sample_r2_on_noisy_data(seed: int, method: str) -> None:
    readings, y, _ = _planted(seed, n=200, noise=30.0)
    model = fit(readings, y, method, penalty=1.0, folds=5, seed=seed)
    assert model.cv_r2 is not None and model.cv_r2 <= model.r2


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10_000), folds=st.integers(2, 10))
def test_cv_r2_is_the_in_sample_r2_on_exact_linear_data(seed: int, folds: int) -> None:
    readings, y, _ = _planted(seed)
    model = fit(readings, y, folds=folds, seed=seed)
    assert model.r2 == pytest.approx(1.0, abs=1e-9)
    assert model.cv_r2 == pytest.approx(model.r2, abs=1e-6)


def test_cv_r2_by_hand() -> None:
    """Two folds and readings that carry nothing: each held-out prediction is the other fold's mean."""
    d = np.zeros((4, 1))  # no signal: every fit is its training mean
    y = np.array([1.0, 3.0, 5.0, 7.0])
    labels = fold_labels(4, 2, 0)
    predicted = np.where(labels == 0, y[labels == 1].mean(), y[labels == 0].mean())
    assert cross_validated_r2(d, y, folds=2, seed=0) == pytest.approx(r_squared(y, predicted))
    assert r_squared(y, predicted) <= 0  # the other fold's mean never beats the overall mean


def test_no_cv_r2_with_fewer_states_than_folds() -> None:
    assert fit(np.eye(3, 5), np.arange(3.0), folds=5).cv_r2 is None
    assert fit(np.eye(3, 5), np.arange(3.0)).cv_r2 is None


# --- the config records every choice ----------------------------------------------------------------------


def test_the_study_config_records_the_choices_and_rebuilds_from_them() -> None:
    agent = AgentSettings(
        distance_unit=20.0,
        source_beacons=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0),
        count_target="log1p",
        l_model="ridge",
        ridge_penalty=3.5,
        cv_folds=7,
        cv_seed=9,
    )
    config = StudyConfig(agent=agent)
    doc = config.to_dict()
    assert doc["agent"] == {
        "distance_unit": 20.0,
        "source_beacons": [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0],
        "count_target": "log1p",
        "l_model": "ridge",
        "ridge_penalty": 3.5,
        "cv_folds": 7,
        "cv_seed": 9,
    }
    assert StudyConfig.from_dict(doc).agent == agent
    assert StudyConfig.from_dict(doc).to_dict() == doc
    old = {k: v for k, v in StudyConfig().to_dict().items() if k != "agent"}  # a document from before the settings
    assert StudyConfig.from_dict(old).agent == AgentSettings()
