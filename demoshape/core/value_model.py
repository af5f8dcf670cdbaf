"""L, the portable value-like function (eq. 11): a linear map from agent-space readings to visit counts.

``n_i ~ b0 + sum_j b_j d_ij`` fitted over every state of the counting domain. L is fitted in the source task and
evaluated in the target task, where it knows nothing but the beacon readings.

The paper fits it by least squares (``lstsq``, the default). Two variants are a researcher's choice:

- ``ridge`` adds ``penalty * sum_j b_j^2`` (the constant ``b0`` is not penalised, so a shift of the targets
  only shifts ``b0``); penalty 0 is least squares. The readings are at most 10, so a penalty around the number of
  states (16,281) and above shrinks the weights noticeably.
- ``nnls`` keeps every beacon weight ``b_j >= 0`` (``b0`` is free): L may only say "more visits near a beacon",
  never "fewer", which rules out the negative slopes least squares fits to noise.

Beside the in-sample R^2 the fit reports a k-fold cross-validated R^2 (seeded folds over the states): the
share of variance L explains on states it was not fitted to, which an in-sample R^2 overstates when the
targets are noisy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

METHODS = ("lstsq", "ridge", "nnls")
"""The fits :func:`fit` knows (``configs.L_MODELS`` lists the same names for the settings)."""


@dataclass(frozen=True)
class LinearValueModel:
    """L fitted to one analysis: linear in the five beacon readings, so it reads any task's states."""

    coefficients: np.ndarray
    """``[b0, b1, ..., b5]``: the constant, then one weight per beacon."""
    r2: float
    """Fraction of the targets' variance the fit explains (1 - SSres / SStot; 0 when the targets are constant)."""
    cv_r2: float | None = None
    """The same fraction on held-out states (k-fold, out-of-fold predictions); None when not computed."""
    method: str = "lstsq"
    """How the coefficients were fitted (one of :data:`METHODS`)."""

    def predict(self, readings: np.ndarray) -> np.ndarray:
        """L at each row of ``(n, 5)`` readings."""
        predicted: np.ndarray = self.coefficients[0] + np.asarray(readings, dtype=float) @ self.coefficients[1:]
        return predicted

    def to_dict(self) -> dict[str, object]:
        """Coefficients and fit quality as JSON."""
        return {"coefficients": self.coefficients.tolist(), "r2": self.r2, "cv_r2": self.cv_r2, "method": self.method}


def _check(readings: np.ndarray, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = np.asarray(readings, dtype=float)
    y = np.asarray(targets, dtype=float).ravel()
    if d.ndim != 2 or d.shape[0] != y.shape[0]:
        raise ValueError(f"readings {d.shape} do not match targets {y.shape}")
    return d, y


def coefficients(d: np.ndarray, y: np.ndarray, method: str = "lstsq", penalty: float = 0.0) -> np.ndarray:
    """``[b0, b1, ...]`` of one fit of ``y`` on ``[1, d]``."""
    if method == "lstsq":
        features = np.column_stack([np.ones(len(y)), d])
        beta: np.ndarray = np.linalg.lstsq(features, y, rcond=None)[0]
        return beta
    if method not in METHODS:
        raise ValueError(f"unknown L model {method!r}; expected one of {list(METHODS)}")
    if penalty < 0:
        raise ValueError(f"the ridge penalty must be >= 0, got {penalty}")
    # With b0 free, the best b0 for any weights b is mean(y) - mean(d) @ b: eliminating it centres both sides.
    mean_d, mean_y = d.mean(axis=0), float(y.mean())
    dc, yc = d - mean_d, y - mean_y
    if method == "ridge":
        gram = dc.T @ dc + penalty * np.eye(d.shape[1])
        weights = np.linalg.lstsq(gram, dc.T @ yc, rcond=None)[0]
    else:
        from scipy.optimize import nnls  # here: the settings (and `demoshape --help`) import this module

        weights = nnls(dc, yc)[0]
    return np.concatenate([[mean_y - float(mean_d @ weights)], weights])


def r_squared(y: np.ndarray, predicted: np.ndarray) -> float:
    """``1 - SSres / SStot`` (SStot about the mean of ``y``); 0 when ``y`` is constant."""
    total = float(((y - y.mean()) ** 2).sum())
    return 1.0 - float(((y - predicted) ** 2).sum()) / total if total > 0 else 0.0


def fold_labels(n: int, folds: int, seed: int) -> np.ndarray:
    """Each of ``n`` items' fold (0..folds-1): a seeded permutation dealt round-robin, so sizes differ by <= 1."""
    if not 2 <= folds <= n:
        raise ValueError(f"need 2 <= folds <= {n} items, got {folds} folds")
    labels = np.empty(n, dtype=np.int64)
    labels[np.random.default_rng(seed).permutation(n)] = np.arange(n) % folds
    return labels


def cross_validated_r2(
    d: np.ndarray, y: np.ndarray, method: str = "lstsq", penalty: float = 0.0, folds: int = 5, seed: int = 0
) -> float:
    """R^2 of out-of-fold predictions: each fold predicted by the fit to the other folds, pooled over folds."""
    d, y = _check(d, y)
    labels = fold_labels(len(y), folds, seed)
    predicted = np.empty_like(y)
    for k in range(folds):
        held = labels == k
        beta = coefficients(d[~held], y[~held], method, penalty)
        predicted[held] = beta[0] + d[held] @ beta[1:]
    return r_squared(y, predicted)


def fit(
    readings: np.ndarray,
    targets: np.ndarray,
    method: str = "lstsq",
    penalty: float = 0.0,
    folds: int | None = None,
    seed: int = 0,
) -> LinearValueModel:
    """L of ``targets`` on ``[1, readings]``; ``readings`` is ``(n, 5)``, ``targets`` ``(n,)``.

    ``folds``: also the cross-validated R^2 over that many seeded folds (None, or fewer targets than folds:
    not computed).
    """
    d, y = _check(readings, targets)
    beta = coefficients(d, y, method, penalty)
    features = np.column_stack([np.ones(len(y)), d])
    r2 = r_squared(y, features @ beta)
    cv = cross_validated_r2(d, y, method, penalty, folds, seed) if folds is not None and folds <= len(y) else None
    return LinearValueModel(coefficients=beta, r2=r2, cv_r2=cv, method=method)
