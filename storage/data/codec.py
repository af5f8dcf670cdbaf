"""How an episode's per-tick arrays are stored (little-endian bytes) and how episodes are named."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.storage.models import EpisodeRecord

INT_FIELDS = ("t", "flap")


def pack(name: str, values: Sequence[float] | np.ndarray) -> bytes:
    """A per-tick array as little-endian bytes: int64 for ``t`` and ``flap``, float64 otherwise."""
    dtype = "<i8" if name in INT_FIELDS else "<f8"
    return np.asarray(values, dtype=dtype).tobytes()


def unpack(name: str, raw: bytes) -> np.ndarray:
    dtype = "<i8" if name in INT_FIELDS else "<f8"
    return np.frombuffer(raw, dtype=dtype).astype(np.int64 if name in INT_FIELDS else np.float64)


def arrays_of(e: EpisodeRecord) -> dict[str, np.ndarray]:
    return {name: unpack(name, getattr(e, name)) for name in TRAJECTORY_FIELDS}


def episode_id(game_id: str, index: int) -> str:
    return f"{game_id}:{index}"


def split_episode_id(value: str) -> tuple[str, int] | None:
    game_id, sep, index = value.rpartition(":")
    if not sep or not game_id or not index.isdigit() or len(index) > 9:
        return None
    return game_id, int(index)
