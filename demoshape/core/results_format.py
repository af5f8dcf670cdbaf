"""The per-run part of ``results.json`` and the one reader of every version of the document.

Format 1 (no ``format_version`` key) kept only summaries over the runs; format 2 adds, per condition,
``per_run``: every run's per-episode returns and agent steps and the generator state each run started from, so
that any statistic (a band, a test, a scorecard) can be recomputed from the file alone. The arrays are JSON
integer lists, ``per_run["returns"][i][e]`` = run ``i``, episode ``e``: the maze's rewards are integers, so its
returns are too, and as decimal text they are shorter than base64 of float64 and readable by any JSON reader
(docs/formats.md gives the sizes). A non-integral return (none in this maze) is written as a float.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

FORMAT_VERSION = 2
"""The ``format_version`` :func:`~demoshape.core.study.results_document` writes."""
READABLE_VERSIONS = (1, 2)
"""The versions :func:`load_results` reads; 1 is a document without ``format_version``."""


class ResultsFormatError(ValueError):
    """A results document this demoshape cannot read; the message names the field."""


@dataclass(frozen=True)
class RunData:
    """One condition's runs, as learnt: what every statistic of the document is computed from."""

    returns: np.ndarray
    """``(runs, episodes)`` float64 undiscounted returns."""
    steps: np.ndarray
    """``(runs, episodes)`` int64 agent steps."""
    rng_state: np.ndarray
    """``(runs,)`` uint64: the xorshift64* state run ``i`` started from (the same in every condition)."""


@dataclass(frozen=True)
class Results:
    """A loaded results document: the document itself (unchanged) and, from format 2 on, the runs' data."""

    version: int
    doc: Mapping[str, Any]
    runs: Mapping[str, RunData | None]
    """Per condition name; None for a format-1 document (it has no per-run data)."""

    def run_data(self, name: str) -> RunData:
        """The runs of condition ``name``; a clear error when the document has none."""
        if name not in self.runs:
            raise KeyError(f"no condition {name!r}; the document has {list(self.runs)}")
        data = self.runs[name]
        if data is None:
            raise ResultsFormatError(f"format {self.version} keeps no per-run data; rerun the study to get it")
        return data


def _integral_list(values: np.ndarray) -> list[Any]:
    if np.issubdtype(values.dtype, np.integer) or bool(np.all(values == np.round(values))):
        out: list[Any] = values.astype(np.int64).tolist()
        return out
    floats: list[Any] = values.tolist()
    return floats


def per_run_document(returns: np.ndarray, steps: np.ndarray, rng_state: np.ndarray) -> dict[str, Any]:
    """``per_run`` of one condition: returns and steps as integer lists, start states as 16-digit hex.

    Hex strings, because a JSON number above 2**53 loses digits in JavaScript (and the states are 64-bit).
    """
    return {
        "returns": _integral_list(np.asarray(returns)),
        "steps": np.asarray(steps, dtype=np.int64).tolist(),
        "rng_state": [f"{int(s):016x}" for s in np.asarray(rng_state, dtype=np.uint64)],
    }


def _version(doc: Mapping[str, Any]) -> int:
    version = doc.get("format_version", 1)
    if isinstance(version, bool) or not isinstance(version, int):
        raise ResultsFormatError(f"field 'format_version': expected an integer, got {version!r}")
    if version not in READABLE_VERSIONS:
        newest = max(READABLE_VERSIONS)
        why = "newer than this demoshape reads: upgrade demoshape" if version > newest else "not a known version"
        raise ResultsFormatError(f"field 'format_version': {version} is {why} (it reads {list(READABLE_VERSIONS)})")
    return version


def _run_data(c: Mapping[str, Any], where: str) -> RunData:
    per_run = c.get("per_run")
    if not isinstance(per_run, Mapping):
        raise ResultsFormatError(f"{where}, field 'per_run': missing (format 2 keeps every run)")
    try:
        returns = np.asarray(per_run["returns"], dtype=np.float64)
        steps = np.asarray(per_run["steps"], dtype=np.int64)
        rng = np.array([int(s, 16) for s in per_run["rng_state"]], dtype=np.uint64)
    except (KeyError, TypeError, ValueError) as exc:
        raise ResultsFormatError(f"{where}, field 'per_run': {exc!r}") from None
    runs, episodes = int(c["runs"]), len(c["mean_return"])
    for name, arr, shape in (("returns", returns, (runs, episodes)), ("steps", steps, (runs, episodes))):
        if arr.shape != shape:
            raise ResultsFormatError(f"{where}, field 'per_run.{name}': shape {arr.shape}, expected {shape}")
    if rng.shape != (runs,):
        raise ResultsFormatError(f"{where}, field 'per_run.rng_state': {rng.shape[0]} states, expected {runs}")
    return RunData(returns, steps, rng)


def load_results(doc: Mapping[str, Any]) -> Results:
    """Read a results document of any readable version; :class:`ResultsFormatError` for any other.

    The document is returned as it is (format 1 still has every summary the figures and tables read); the
    per-run arrays come out as numpy arrays, checked against the condition's ``runs`` and episode count.
    """
    if not isinstance(doc, Mapping):
        raise ResultsFormatError(f"a results document is a JSON object, got {type(doc).__name__}")
    version = _version(doc)
    conditions = doc.get("conditions")
    if not isinstance(conditions, list):
        raise ResultsFormatError("field 'conditions': missing or not a list")
    runs: dict[str, RunData | None] = {}
    for i, c in enumerate(conditions):
        where = f"conditions[{i}]"
        if not isinstance(c, Mapping) or "name" not in c:
            raise ResultsFormatError(f"{where}: expected an object with a 'name'")
        runs[str(c["name"])] = _run_data(c, f"{where} ({c['name']})") if version >= 2 else None
    return Results(version, doc, runs)
