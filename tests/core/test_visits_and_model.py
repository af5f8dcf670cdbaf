"""Visit counting against its definition, and L recovering what was planted."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from demoshape.core.agent_space import AgentSpace, beacons_around
from demoshape.core.value_model import fit
from demoshape.core.visits import Domain, count_visits, count_visits_brute, disc_offsets

points = hnp.arrays(np.float64, st.tuples(st.integers(0, 60), st.just(2)), elements=st.floats(-14, 14, allow_nan=False))


@settings(max_examples=80, deadline=None)
@given(
    pts=points,
    radius=st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.0, 3.7, 5.0]),
    x0=st.integers(-5, 0),
    y0=st.integers(-5, 0),
)
def test_fast_counts_equal_the_brute_force(pts: np.ndarray, radius: float, x0: int, y0: int) -> None:
    domain = Domain(x0, x0 + 9, y0, y0 + 7)
    np.testing.assert_array_equal(count_visits(pts, domain, radius), count_visits_brute(pts, domain, radius))


def test_radius_zero_counts_each_state_itself_and_halves_round_to_even() -> None:
    domain = Domain(0, 3, 0, 3)
    counts = count_visits(np.array([[1.0, 1.0], [1.4, 0.6], [2.5, 2.5], [9.0, 9.0]]), domain, 0)
    assert counts[1, 1] == 2 and counts[2, 2] == 1 and counts.sum() == 3


def test_a_visit_outside_the_domain_still_counts_for_states_within_the_radius() -> None:
    counts = count_visits(np.array([[-1.0, 0.0]]), Domain(0, 2, 0, 0), 1.0)
    assert counts.tolist() == [[1], [0], [0]]


def test_disc_offsets() -> None:
    assert len(disc_offsets(0)) == 1
    assert len(disc_offsets(1)) == 5
    assert len(disc_offsets(2)) == 13
    with pytest.raises(ValueError):
        disc_offsets(-1)


def test_signal_is_eq10() -> None:
    space = AgentSpace(np.array([[0.0, 0.0], [3.0, 4.0], [1.0, 0.0], [0.0, 2.0], [10.0, 10.0]]))
    d = space.readings(np.array([[0.0, 0.0]]))[0]
    np.testing.assert_allclose(d, [1 / 0.1, 1 / 25.1, 1 / 1.1, 1 / 4.1, 1 / 200.1])


def test_beacon_five_sits_next_to_the_goal() -> None:
    space = beacons_around((3, 4), (1, 0), (0, 0), (10, 10), seed=1)
    assert space.beacons[4].tolist() == [4.0, 4.0]
    assert ((space.beacons[:4] >= 0) & (space.beacons[:4] <= 10)).all()


@settings(max_examples=40, deadline=None)
@given(beta=hnp.arrays(np.float64, 6, elements=st.floats(-50, 50)), seed=st.integers(0, 1000))
def test_least_squares_recovers_planted_coefficients(beta: np.ndarray, seed: int) -> None:
    rng = np.random.default_rng(seed)
    space = AgentSpace(rng.uniform(0, 20, (5, 2)))
    readings = space.readings(rng.uniform(0, 20, (400, 2)))
    model = fit(readings, beta[0] + readings @ beta[1:])
    np.testing.assert_allclose(model.coefficients, beta, atol=1e-6 * (1 + np.abs(beta).max()))
    assert model.r2 == pytest.approx(1.0) or np.ptp(readings @ beta[1:]) < 1e-9


def test_r2_is_low_for_noise_and_zero_for_constant_targets() -> None:
    rng = np.random.default_rng(0)
    readings = rng.random((500, 5))
    assert fit(readings, rng.random(500)).r2 < 0.05
    assert fit(readings, np.full(500, 3.0)).r2 == 0.0
