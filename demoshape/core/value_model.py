"""L, the portable value-like function (eq. 11): a linear map from agent-space readings to visit counts.

``n_i ~ b0 + sum_j b_j d_ij`` fitted by least squares over every state of the counting domain. L is fitted in
the source task and evaluated in the target task, where it knows nothing but the beacon readings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LinearValueModel:
    """L fitted to one analysis: linear in the five beacon readings, so it reads any task's states."""

    coefficients: np.ndarray
    """``[b0, b1, ..., b5]``: the constant, then one weight per beacon."""
    r2: float
    """Fraction of the targets' variance the fit explains (1 - SSres / SStot; 0 when the targets are constant)."""

    def predict(self, readings: np.ndarray) -> np.ndarray:
        """L at each row of ``(n, 5)`` readings."""
        predicted: np.ndarray = self.coefficients[0] + np.asarray(readings, dtype=float) @ self.coefficients[1:]
        return predicted

    def to_dict(self) -> dict[str, object]:
        """Coefficients and fit quality as JSON."""
        return {"coefficients": self.coefficients.tolist(), "r2": self.r2}


def fit(readings: np.ndarray, targets: np.ndarray) -> LinearValueModel:
    """Least squares of ``targets`` on ``[1, readings]``; ``readings`` is ``(n, 5)``, ``targets`` ``(n,)``."""
    d = np.asarray(readings, dtype=float)
    y = np.asarray(targets, dtype=float).ravel()
    if d.ndim != 2 or d.shape[0] != y.shape[0]:
        raise ValueError(f"readings {d.shape} do not match targets {y.shape}")
    features = np.column_stack([np.ones(len(y)), d])
    beta, *_ = np.linalg.lstsq(features, y, rcond=None)
    residual = y - features @ beta
    total = float(((y - y.mean()) ** 2).sum())
    r2 = 1.0 - float((residual**2).sum()) / total if total > 0 else 0.0
    return LinearValueModel(coefficients=beta, r2=r2)
