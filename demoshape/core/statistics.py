"""Summaries of learning curves: bands, totals, time to settle, and where one condition beats another."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy import stats

SETTLE_WINDOW = 10
"""Episodes in the moving mean used to decide when a curve has settled."""
SETTLE_TOLERANCE = 0.10
"""A curve has settled when its moving mean is within this fraction of its final level."""
ALPHA = 0.05
"""Significance level of the per-episode comparisons."""


@dataclass(frozen=True)
class Curve:
    """Per-episode summary of a condition's runs: mean, sample spread, and the 95 % interval of the mean."""

    mean: np.ndarray
    std: np.ndarray
    ci_low: np.ndarray
    ci_high: np.ndarray


def curve(returns: np.ndarray) -> Curve:
    """Mean, sample spread and a 95 % t-interval of the mean, per episode, over the runs (axis 0)."""
    runs = returns.shape[0]
    mean = returns.mean(axis=0)
    std = returns.std(axis=0, ddof=1) if runs > 1 else np.zeros_like(mean)
    half = stats.t.ppf(0.975, runs - 1) * std / np.sqrt(runs) if runs > 1 else np.zeros_like(mean)
    return Curve(mean, std, mean - half, mean + half)


def moving_mean(values: np.ndarray, window: int = SETTLE_WINDOW) -> np.ndarray:
    """Trailing moving mean; the first entries average what there is so far."""
    c = np.cumsum(np.insert(np.asarray(values, dtype=float), 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    lo = np.maximum(idx - window, 0)
    mean: np.ndarray = (c[idx] - c[lo]) / (idx - lo)
    return mean


def settle_episode(mean: np.ndarray, window: int = SETTLE_WINDOW, tolerance: float = SETTLE_TOLERANCE) -> int:
    """First episode (1-based) whose moving mean is within ``tolerance`` of the final level.

    The final level is the mean of the last ``window`` episodes.
    """
    ma = moving_mean(mean, window)
    final = float(np.mean(mean[-window:]))
    close = np.abs(ma - final) <= tolerance * abs(final)
    return int(np.argmax(close)) + 1 if close.any() else len(mean)


def compare(returns: np.ndarray, baseline: np.ndarray, alpha: float = ALPHA) -> dict[str, list[int]]:
    """Episodes (1-based) where ``returns`` is significantly better or worse than ``baseline``.

    Welch's t-test per episode over the runs, two-sided at ``alpha``; no correction for the many episodes,
    so expect about ``alpha`` of the episodes to differ by chance where the curves are the same.
    """
    with np.errstate(invalid="ignore", divide="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # identical episodes: no variance, p is NaN
        _, p = stats.ttest_ind(returns, baseline, axis=0, equal_var=False)
    diff = returns.mean(axis=0) - baseline.mean(axis=0)
    significant = np.nan_to_num(p, nan=1.0) < alpha
    better = np.flatnonzero(significant & (diff > 0)) + 1
    worse = np.flatnonzero(significant & (diff < 0)) + 1
    return {"better": better.tolist(), "worse": worse.tolist()}
