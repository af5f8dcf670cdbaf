"""Visit frequencies of the counting states in successful demonstrations (sec. 3.3, eqs. 8-9).

Each visited state is rounded to the nearest integer state (``np.rint``). ``n_i`` is the number of those
rounded visits within Euclidean distance ``r`` of integer state ``i`` (``r = 0``: the state itself), for every
integer state of a rectangular :class:`Domain`. Visits that round to a state outside the domain still count
for the domain states within ``r`` of them.

The fast path is a histogram on the domain padded by ``r`` and a sum of shifted copies over the integer offsets
of the disc (exact integer arithmetic); :func:`count_visits_brute` is the reference it is tested against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Domain:
    """Integer states ``x_min..x_max`` by ``y_min..y_max``, both inclusive."""

    x_min: int
    x_max: int
    y_min: int
    y_max: int

    def __post_init__(self) -> None:
        if self.x_max < self.x_min or self.y_max < self.y_min:
            raise ValueError(f"empty domain {self}")

    @property
    def shape(self) -> tuple[int, int]:
        """``(x states, y states)``: the shape of a count array over the domain."""
        return (self.x_max - self.x_min + 1, self.y_max - self.y_min + 1)

    def states(self) -> np.ndarray:
        """Every integer state as an ``(n, 2)`` array, x-major (the order of ``counts.ravel()``)."""
        xs, ys = np.meshgrid(
            np.arange(self.x_min, self.x_max + 1), np.arange(self.y_min, self.y_max + 1), indexing="ij"
        )
        return np.column_stack([xs.ravel(), ys.ravel()]).astype(float)

    def to_dict(self) -> dict[str, int]:
        """The four bounds by name."""
        return {"x_min": self.x_min, "x_max": self.x_max, "y_min": self.y_min, "y_max": self.y_max}


def disc_offsets(radius: float) -> np.ndarray:
    """The integer offsets ``(i, j)`` with ``i^2 + j^2 <= radius^2``."""
    if radius < 0 or not math.isfinite(radius):
        raise ValueError(f"radius must be a finite number >= 0, got {radius}")
    k = math.floor(radius)
    i, j = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1), indexing="ij")
    keep = i * i + j * j <= radius * radius
    return np.column_stack([i[keep], j[keep]])


def count_visits(points: np.ndarray, domain: Domain, radius: float) -> np.ndarray:
    """``counts[x - x_min, y - y_min]`` = rounded visits within ``radius`` of state ``(x, y)``."""
    offsets = disc_offsets(radius)
    pad = math.floor(radius)
    pts = np.rint(np.asarray(points, dtype=float).reshape(-1, 2)).astype(np.int64)
    nx, ny = domain.shape
    ix = pts[:, 0] - domain.x_min + pad
    iy = pts[:, 1] - domain.y_min + pad
    inside = (ix >= 0) & (ix < nx + 2 * pad) & (iy >= 0) & (iy < ny + 2 * pad)
    wide = (nx + 2 * pad, ny + 2 * pad)
    flat = ix[inside] * wide[1] + iy[inside]
    hist = np.bincount(flat, minlength=wide[0] * wide[1]).astype(np.int64).reshape(wide)
    counts = np.zeros((nx, ny), dtype=np.int64)
    for di, dj in offsets:
        counts += hist[pad + di : pad + di + nx, pad + dj : pad + dj + ny]
    return counts


def count_visits_brute(points: np.ndarray, domain: Domain, radius: float) -> np.ndarray:
    """The definition, state by state: slow, obviously right."""
    pts = np.rint(np.asarray(points, dtype=float).reshape(-1, 2))
    counts = np.zeros(domain.shape, dtype=np.int64)
    for a, x in enumerate(range(domain.x_min, domain.x_max + 1)):
        for b, y in enumerate(range(domain.y_min, domain.y_max + 1)):
            d2 = (pts[:, 0] - x) ** 2 + (pts[:, 1] - y) ** 2
            counts[a, b] = int(np.count_nonzero(d2 <= radius * radius))
    return counts
