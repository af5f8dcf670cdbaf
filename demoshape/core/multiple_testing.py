"""Per-episode tests and their corrections for testing every episode at once (Holm, Benjamini-Hochberg).

A study tests ~100 episodes per condition; at p < 0.05 about five of them differ by chance where two curves
are the same. Holm controls the chance of any false "better" (family-wise error), Benjamini-Hochberg the
expected share of false ones among those declared (false discovery rate); both keep the raw p beside them.
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike
from scipy import stats

P_DIGITS = 4
"""Significant digits of the p-values in a document (rounding keeps their order, so corrected >= raw still holds);
significance is decided on the unrounded values."""


def welch_p(returns: np.ndarray, baseline: np.ndarray) -> np.ndarray:
    """Two-sided Welch t-test p per episode (columns) over the runs (rows), as ``statistics.compare`` does.

    Where neither side varies, t is infinite if the means differ (p = 0: every run differs the same way) and
    undefined if they are equal: that p is 1 (nothing can be concluded).
    """
    with np.errstate(invalid="ignore", divide="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        _, p = stats.ttest_ind(returns, baseline, axis=0, equal_var=False)
    out: np.ndarray = np.nan_to_num(np.atleast_1d(np.asarray(p, dtype=float)), nan=1.0)
    return out


def _sorted(p: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    values = np.asarray(p, dtype=float).ravel()
    if np.any(np.isnan(values)) or np.any((values < 0) | (values > 1)):
        raise ValueError("p-values must lie in [0, 1]")
    order = np.argsort(values, kind="stable")
    return values, order


def holm(p: ArrayLike) -> np.ndarray:
    """Holm's step-down adjusted p: the i-th smallest becomes ``max_{j<=i} min(1, (m - j + 1) p_(j))``.

    Reject where the adjusted p < alpha: the family-wise error rate stays <= alpha under any dependence.
    """
    values, order = _sorted(p)
    m = values.size
    factor = m - np.arange(m)
    adjusted = np.empty(m)
    adjusted[order] = np.minimum(1.0, np.maximum.accumulate(factor * values[order]))
    return adjusted


def benjamini_hochberg(p: ArrayLike) -> np.ndarray:
    """Benjamini-Hochberg adjusted p (q-values): the i-th smallest becomes ``min_{j>=i} min(1, m p_(j) / j)``.

    Reject where it is < alpha: the false discovery rate stays <= alpha for independent or positively
    dependent tests. Never above Holm's (``(m - j + 1) j >= m``), never below the raw p.
    """
    values, order = _sorted(p)
    m = values.size
    scaled = values[order] * (m / np.arange(1, m + 1))  # the factor first: p * 1.0 is p, exactly
    adjusted = np.empty(m)
    adjusted[order] = np.minimum(1.0, np.minimum.accumulate(scaled[::-1])[::-1])
    return adjusted


def episode_tests(returns: np.ndarray, baseline: np.ndarray, alpha: float) -> dict[str, object]:
    """Raw, Holm and BH p per episode, and the 1-based episodes significantly better or worse under each.

    The p-values are written to :data:`P_DIGITS` significant digits.
    """
    raw = welch_p(returns, baseline)
    diff = returns.mean(axis=0) - baseline.mean(axis=0)
    out: dict[str, object] = {}
    counts: dict[str, dict[str, list[int]]] = {}
    for name, p in (("raw", raw), ("holm", holm(raw)), ("bh", benjamini_hochberg(raw))):
        out[f"p_{name}"] = [float(f"{v:.{P_DIGITS}g}") for v in p]
        significant = p < alpha
        counts[name] = {
            "better": (np.flatnonzero(significant & (diff > 0)) + 1).tolist(),
            "worse": (np.flatnonzero(significant & (diff < 0)) + 1).tolist(),
        }
    out["significant"] = counts
    return out
