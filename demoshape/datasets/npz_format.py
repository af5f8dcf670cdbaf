"""Demonstrations as one NumPy ``.npz``: the per-tick arrays concatenated, ``offsets`` cutting them into episodes,
and one entry per episode for its provenance (``physics`` as JSON text, so an import can replay it)."""

from __future__ import annotations

import io
import json
import zipfile
from collections.abc import Sequence
from typing import Any

import numpy as np

from demoshape.core.demos_format import SOURCES, Demonstration
from demoshape.core.flappy import TRAJECTORY_FIELDS, Physics

INT_FIELDS = ("t", "flap")
PER_EPISODE = ("episode_id", "game_id", "player", "source", "success", "complete", "episode_index", "seed")


class NpzFormatError(ValueError):
    """An ``.npz`` that is not a demonstrations file; the message names the array (and episode)."""


def to_npz(demos: Sequence[Demonstration]) -> bytes:
    """The ``.npz`` of these demonstrations (the REST ``export.npz`` body)."""
    offsets = np.zeros(len(demos) + 1, dtype=np.int64)
    offsets[1:] = np.cumsum([d.length for d in demos])
    arrays: dict[str, Any] = {"offsets": offsets}
    for name in TRAJECTORY_FIELDS:
        dtype = np.int64 if name in INT_FIELDS else np.float64
        parts = [d.arrays[name] for d in demos]
        arrays[name] = np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype=dtype)
    arrays["episode_id"] = np.array([d.episode_id for d in demos], dtype=str)
    arrays["game_id"] = np.array([d.game_id for d in demos], dtype=str)
    arrays["player"] = np.array([d.player for d in demos], dtype=str)
    arrays["source"] = np.array([d.source for d in demos], dtype=str)
    arrays["success"] = np.array([d.success for d in demos], dtype=bool)
    arrays["complete"] = np.array([d.complete for d in demos], dtype=bool)
    arrays["episode_index"] = np.array([d.episode_index for d in demos], dtype=np.int64)
    arrays["seed"] = np.array([d.seed for d in demos], dtype=np.int64)
    arrays["physics"] = np.array([json.dumps(d.physics.to_dict(), sort_keys=True) for d in demos], dtype=str)
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    return buf.getvalue()


def from_npz(raw: bytes) -> list[Demonstration]:
    """The demonstrations of an ``.npz`` written by :func:`to_npz`; an older file without ``physics`` is read
    with today's default physics (the replay then refuses it if its games were played with others)."""
    try:
        npz = np.load(io.BytesIO(raw), allow_pickle=False)
        arrays = {name: npz[name] for name in npz.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise NpzFormatError(f"not a NumPy .npz file ({exc})") from None
    missing = [n for n in ("offsets", *TRAJECTORY_FIELDS, *PER_EPISODE) if n not in arrays]
    if missing:
        raise NpzFormatError(f"arrays missing: {missing}")
    offsets = arrays["offsets"]
    n = len(offsets) - 1
    if offsets.ndim != 1 or n < 0 or offsets[0] != 0 or np.any(np.diff(offsets) < 1):
        raise NpzFormatError("'offsets' must start at 0 and grow by at least 1 per episode")
    for name in TRAJECTORY_FIELDS:
        if arrays[name].shape != (offsets[-1],):
            raise NpzFormatError(f"array {name!r} has shape {arrays[name].shape}, 'offsets' ends at {offsets[-1]}")
        if not np.all(np.isfinite(arrays[name].astype(np.float64))):
            raise NpzFormatError(f"array {name!r} holds a value that is not a finite number")
    for name in (*PER_EPISODE, *(["physics"] if "physics" in arrays else [])):
        if arrays[name].shape != (n,):
            raise NpzFormatError(f"array {name!r} has {arrays[name].shape} entries, expected one per episode ({n})")
    if not np.isin(arrays["flap"], (0, 1)).all():
        raise NpzFormatError("array 'flap': entries must be 0 or 1")
    out: list[Demonstration] = []
    for i in range(n):
        lo, hi = int(offsets[i]), int(offsets[i + 1])
        source = str(arrays["source"][i])
        if source not in SOURCES:
            raise NpzFormatError(f"episode {i}, array 'source': expected one of {list(SOURCES)}, got {source!r}")
        try:
            physics = Physics.from_dict(json.loads(str(arrays["physics"][i]))) if "physics" in arrays else Physics()
        except (ValueError, TypeError) as exc:
            raise NpzFormatError(f"episode {i}, array 'physics': {exc}") from None
        for key, value in physics.to_dict().items():
            if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
                raise NpzFormatError(f"episode {i}, array 'physics': {key} must be a finite number, got {value!r}")
        out.append(
            Demonstration(
                episode_id=str(arrays["episode_id"][i]),
                game_id=str(arrays["game_id"][i]),
                player=str(arrays["player"][i]),
                source=source,
                success=bool(arrays["success"][i]),
                physics=physics,
                seed=int(arrays["seed"][i]),
                arrays={
                    name: arrays[name][lo:hi].astype(np.int64 if name in INT_FIELDS else np.float64)
                    for name in TRAJECTORY_FIELDS
                },
                episode_index=int(arrays["episode_index"][i]),
                complete=bool(arrays["complete"][i]),
            )
        )
    return out
