"""Robust aggregates of runs and their uncertainty: IQM, probability of improvement, stratified bootstrap CIs.

The formulas of Agarwal et al. (2021), "Deep reinforcement learning at the edge of the statistical precipice"
(the rliable library), written out here because rliable is archived and because each one is a few lines that a
test can check by hand. A *score* is one number per run (the scorecard uses a run's summed return).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike

RESAMPLES = 10_000
"""Bootstrap resamples per interval: the percentile interval's ends move by well under 1 % of its width
between seeds at this count (2.5 % quantile of 10,000 values), and one interval of 40 runs takes ~20 ms."""
CONFIDENCE = 0.95
"""Coverage of the bootstrap intervals."""
SEED = 0
"""Seed of every bootstrap: the same data give the same interval."""

Statistic = Callable[[list[np.ndarray]], np.ndarray]
"""Given one ``(resamples, n_k)`` array of drawn indices per stratum, the statistic of each resample."""


def iqm(scores: ArrayLike) -> float:
    """Interquartile mean: the mean of the scores left after dropping ``floor(n / 4)`` at each end.

    All scores are pooled (runs x tasks flattened), as rliable does; this is ``scipy.stats.trim_mean(x, 0.25)``.
    Robust to a few outlying runs, less noisy than the median.
    """
    x = np.sort(np.asarray(scores, dtype=float).ravel())
    if x.size == 0:
        raise ValueError("the IQM of no scores")
    cut = x.size // 4
    return float(x[cut : x.size - cut].mean())


def iqm_rows(samples: np.ndarray) -> np.ndarray:
    """:func:`iqm` of each row of a 2-D array (one resample per row)."""
    x = np.sort(samples, axis=1)
    cut = x.shape[1] // 4
    out: np.ndarray = x[:, cut : x.shape[1] - cut].mean(axis=1)
    return out


def probability_of_improvement(x: ArrayLike, y: ArrayLike) -> float:
    """P(X > Y) + P(X = Y) / 2 for X one of the scores ``x`` and Y one of ``y``, drawn independently.

    Every pair counts (the Mann-Whitney U statistic divided by ``len(x) * len(y)``): 1 for a win, 1/2 for a tie.
    So ``probability_of_improvement(x, x) == 0.5`` and swapping the arguments gives ``1 - p``.
    """
    a = np.asarray(x, dtype=float).ravel()
    b = np.asarray(y, dtype=float).ravel()
    if a.size == 0 or b.size == 0:
        raise ValueError("the probability of improvement needs scores on both sides")
    wins = np.count_nonzero(a[:, None] > b[None, :])
    ties = np.count_nonzero(a[:, None] == b[None, :])
    return float((wins + 0.5 * ties) / (a.size * b.size))


def counts(indices: np.ndarray, size: int) -> np.ndarray:
    """How often each of ``size`` items is drawn in each row of ``indices`` (``(rows, size)`` integers)."""
    rows = indices.shape[0]
    flat = (indices + size * np.arange(rows)[:, None]).ravel()
    return np.bincount(flat, minlength=rows * size).reshape(rows, size)


PAIRWISE_LIMIT = 20_000
"""Up to this many (x, y) pairs a resample's P(improve) is a product with the pairs' credit matrix (fast for a
study's 40 x 40 runs); beyond it, a cumulative count that grows with n + m instead of n m."""


def improvement_rows(
    x: np.ndarray, y: np.ndarray, ix: np.ndarray, iy: np.ndarray, pairwise: bool | None = None
) -> np.ndarray:
    """:func:`probability_of_improvement` of ``x[ix[b]]`` against ``y[iy[b]]`` for each resample ``b``.

    From how often each score is drawn: ``P_b = cx_b . W . cy_b / (n m)`` with ``W[i, j]`` the credit of x_i
    against y_j (1, 1/2, 0). Without ``W`` (``pairwise`` False; default: when ``n m`` exceeds
    :data:`PAIRWISE_LIMIT`), with y sorted once, the y-draws below each x (ties counting 1/2) are a cumulative
    sum of the y-draw counts read at the x's fixed positions in that order.
    """
    cx, cy = counts(ix, x.size), counts(iy, y.size)
    if pairwise is None:
        pairwise = x.size * y.size <= PAIRWISE_LIMIT
    if pairwise:
        credit = (x[:, None] > y[None, :]) + 0.5 * (x[:, None] == y[None, :])
        total = ((cx.astype(float) @ credit) * cy).sum(axis=1)
    else:
        order = np.argsort(y, kind="stable")
        ys = y[order]
        lo = np.searchsorted(ys, x, side="left")
        hi = np.searchsorted(ys, x, side="right")
        below = np.concatenate([np.zeros((cy.shape[0], 1)), np.cumsum(cy[:, order], axis=1)], axis=1)
        total = (cx * (0.5 * (below[:, lo] + below[:, hi]))).sum(axis=1)
    out: np.ndarray = total / (ix.shape[1] * iy.shape[1])
    return out


def stratified_bootstrap(
    strata: Sequence[int],
    statistic: Statistic,
    resamples: int = RESAMPLES,
    seed: int = SEED,
) -> np.ndarray:
    """The statistic on ``resamples`` resamples, each stratum resampled with replacement within itself.

    ``strata`` are the strata's sizes; ``statistic`` gets one ``(resamples, size)`` array of drawn indices per
    stratum. A stratum is what must keep its size: the runs of one task (rliable's strata), or the runs of each
    of two conditions for a comparison. Returns the ``(resamples,)`` bootstrap distribution.
    """
    if resamples < 1:
        raise ValueError(f"resamples must be >= 1, got {resamples}")
    if any(n < 1 for n in strata):
        raise ValueError("an empty stratum cannot be resampled")
    rng = np.random.default_rng(seed)
    return statistic([rng.integers(0, n, size=(resamples, n)) for n in strata])


def percentile_interval(distribution: np.ndarray, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """The central ``confidence`` interval of a bootstrap distribution (the percentile method)."""
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    low, high = np.quantile(distribution, [(1 - confidence) / 2, (1 + confidence) / 2])
    return float(low), float(high)


def iqm_interval(
    scores: ArrayLike, resamples: int = RESAMPLES, confidence: float = CONFIDENCE, seed: int = SEED
) -> tuple[float, float, float]:
    """IQM of ``(runs,)`` or ``(runs, tasks)`` scores and its stratified bootstrap interval (runs resampled per task).

    Returns ``(iqm, low, high)``.
    """
    a = np.asarray(scores, dtype=float)
    columns = [a] if a.ndim == 1 else [a[:, t] for t in range(a.shape[1])]

    def statistic(drawn: list[np.ndarray]) -> np.ndarray:
        return iqm_rows(np.concatenate([c[i] for c, i in zip(columns, drawn, strict=True)], axis=1))

    dist = stratified_bootstrap([c.size for c in columns], statistic, resamples, seed)
    return (iqm(a), *percentile_interval(dist, confidence))


def improvement_interval(
    x: ArrayLike, y: ArrayLike, resamples: int = RESAMPLES, confidence: float = CONFIDENCE, seed: int = SEED
) -> tuple[float, float, float]:
    """:func:`probability_of_improvement` and its bootstrap interval (the runs of each side resampled apart).

    Returns ``(p, low, high)``.
    """
    a = np.asarray(x, dtype=float).ravel()
    b = np.asarray(y, dtype=float).ravel()
    dist = stratified_bootstrap([a.size, b.size], lambda d: improvement_rows(a, b, d[0], d[1]), resamples, seed)
    return (probability_of_improvement(x, y), *percentile_interval(dist, confidence))
