"""A sweep: one base study and the settings that vary, run as independent studies (cells), resumably.

A researcher asks "how does the transfer change with the scale of V, the learning rate, the maze ...?" by
naming settings and their values: a grid (every combination) or an explicit list of cells. Any setting of a
study can vary, by its field name on :class:`~demoshape.core.configs.StudyConfig`, ``LearningSettings``,
``ValueScale`` or ``AgentSettings`` (``radius`` is a shorthand for one counting radius: ``radii`` and
``fig6_radius`` at once). Each value is checked against the setting's bounds (:mod:`.settings_spec`) before
anything runs, so a typo fails in a second, not after an hour.

A cell is a whole study (:func:`~demoshape.core.study.run_study`); its key hashes its resolved config, so a
cell's results can be found again whatever order the cells run in: :func:`run_sweep` skips the cells it is
given as finished, which is how a cancelled or crashed sweep resumes with the same numbers (every study is
deterministic in its config). A cell's summary is its scorecard against the study's baseline, without the
per-episode test arrays (those stay in the cell's results document).
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from demoshape.core import maze as maze_mod
from demoshape.core.configs import AgentSettings, LearningSettings, StudyConfig
from demoshape.core.demos_format import Demonstration
from demoshape.core.settings_spec import Spec, specs
from demoshape.core.study import Executor, local_executor, results_document, run_study
from demoshape.core.transfer import ValueScale

MAX_CELLS = 200
"""The most cells one sweep may have: a grid is a product, and a slip of the pen should not queue a week."""
SWEEP_FORMAT_VERSION = 1
"""The ``format_version`` of :func:`sweep_document`."""

SECTIONS: dict[str, type] = {
    "": StudyConfig,
    "learning": LearningSettings,
    "value_scale": ValueScale,
    "agent": AgentSettings,
}
"""Where a factor's field lives: the study itself or one of its nested settings."""
ALIASES = {"radius": ("radii", "fig6_radius")}
"""Shorthands: ``radius`` = r sets ``radii`` = (r,) and ``fig6_radius`` = r."""


class SweepError(ValueError):
    """A sweep that cannot run; the message starts with the factor (setting) it is about."""


def factors() -> dict[str, tuple[str, Spec]]:
    """Every setting a sweep may vary: name -> (section, spec)."""
    out: dict[str, tuple[str, Spec]] = {}
    for section, cls in SECTIONS.items():
        for name, spec in specs(cls).items():
            out.setdefault(name, (section, spec))
    return out


def _coerce(name: str, spec: Spec, value: Any, item: bool = False) -> Any:
    """A JSON or CLI value as the setting's type; a SweepError naming ``name`` when it is not one."""
    if spec.is_tuple and not item:
        items = value if isinstance(value, list | tuple) else [value]
        return tuple(_coerce(name, spec, v, item=True) for v in items)
    kind = spec.item_type
    ok = (
        (kind is int and isinstance(value, int) and not isinstance(value, bool))
        or (kind is float and isinstance(value, int | float) and not isinstance(value, bool))
        or (kind is str and isinstance(value, str))
    )
    if not ok:
        raise SweepError(f"{name}: expected {getattr(kind, '__name__', kind)}, got {value!r}")
    if kind is float:
        try:
            return float(value)
        except OverflowError:
            raise SweepError(f"{name}: {value!r} is too large") from None
    return value


def check_value(name: str, value: Any, server: bool = False) -> Any:
    """One factor value, coerced and checked against the setting's bounds (and the server's, if ``server``)."""
    known = factors()
    targets = ALIASES.get(name, (name,))
    if targets[0] not in known:
        raise SweepError(f"{name}: unknown setting; a sweep may vary {', '.join(sorted([*known, *ALIASES]))}")
    spec = known[targets[0]][1]
    if name in ALIASES:  # one radius: an item of radii
        spec = dataclasses.replace(spec, type=spec.item_type, min_items=None)
    coerced = _coerce(name, spec, value)
    if server:
        spec = dataclasses.replace(spec, bounds=spec.server_bounds)
        if spec.server_max_items is not None and spec.is_tuple and len(coerced) > spec.server_max_items:
            raise SweepError(f"{name}: at most {spec.server_max_items} items on this server")
    why = spec.problem(coerced)
    if why:
        raise SweepError(f"{name}: {why}")
    return coerced


@dataclass(frozen=True)
class Cell:
    """One study of a sweep: the settings that differ from the base, and the whole config."""

    settings: dict[str, Any]
    config: StudyConfig

    @property
    def key(self) -> str:
        """A stable name for the cell: its config's hash (the same config always gets the same key)."""
        return config_key(self.config)


def config_key(config: StudyConfig) -> str:
    """16 hex digits of the SHA-256 of the config's canonical JSON."""
    return document_key(config.to_dict())


def document_key(config: Mapping[str, Any]) -> str:
    """:func:`config_key` of a results document's ``config`` (so a stored cell is recognised by its content)."""
    text = json.dumps(config, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def apply(base: StudyConfig, settings: Mapping[str, Any]) -> StudyConfig:
    """``base`` with checked ``settings`` changed (the study's own checks, e.g. of ``baseline``, run too)."""
    known = factors()
    changes: dict[str, dict[str, Any]] = {section: {} for section in SECTIONS}
    for name, value in settings.items():
        if name in ALIASES:
            radii, radius = ALIASES[name]
            changes[""].update({radii: (value,), radius: value})
            continue
        section, _ = known[name]
        changes[section][name] = value
    nested = {
        section: dataclasses.replace(getattr(base, section), **values)
        for section, values in changes.items()
        if section and values
    }
    try:
        return dataclasses.replace(base, **changes[""], **nested)
    except ValueError as exc:
        shown = ", ".join(f"{k}={_shown(v)}" for k, v in settings.items())
        raise SweepError(f"{exc} (cell {shown})") from None


def _shown(value: Any) -> str:
    if isinstance(value, tuple):
        return "+".join(_shown(v) for v in value)
    return f"{value:g}" if isinstance(value, float) else str(value)


def _check_maze(config: StudyConfig) -> None:
    try:
        if config.layout:
            maze_mod.parse(config.layout, name=config.maze)
        else:
            maze_mod.load(config.maze)
    except (OSError, ValueError) as exc:
        field = "layout" if config.layout else "maze"
        raise SweepError(f"{field}: {exc}") from None


@dataclass(frozen=True)
class Sweep:
    """A base study and its cells, checked; :func:`expand` makes one."""

    base: StudyConfig
    factors: tuple[tuple[str, tuple[Any, ...]], ...]
    """The grid's factors in order (for an explicit list: each name with the values its cells take)."""
    cells: tuple[Cell, ...]

    @property
    def units(self) -> int:
        """Run-episodes of all the cells: the sweep's progress total."""
        return sum(c.config.units for c in self.cells)


def expand(
    base: StudyConfig,
    grid: Mapping[str, Sequence[Any]] | None = None,
    cells: Sequence[Mapping[str, Any]] | None = None,
    server: bool = False,
    max_cells: int = MAX_CELLS,
) -> Sweep:
    """The sweep of ``base`` over a grid (every combination, the first factor slowest) or an explicit cell list.

    Raises :class:`SweepError` naming the factor for an empty grid or value list, an unknown setting, a value
    out of bounds (the server's too, with ``server``), more than ``max_cells`` cells, a maze that does not
    load or a baseline that is not one of a cell's conditions. Duplicate cells (the same config) are one cell.
    """
    if (grid is None) == (cells is None):
        raise SweepError("grid: give either a grid or a list of cells")
    rows: list[dict[str, Any]]
    if grid is not None:
        if not grid:
            raise SweepError("grid: empty; name at least one setting and its values")
        for name, values in grid.items():
            if isinstance(values, str) or not isinstance(values, Sequence) or len(values) == 0:
                raise SweepError(f"{name}: needs a non-empty list of values")
        count = 1
        for values in grid.values():
            count *= len(values)
        if count > max_cells:
            raise SweepError(f"grid: {count} cells, more than the {max_cells} a sweep may have")
        checked = {name: [check_value(name, v, server) for v in values] for name, values in grid.items()}
        rows = [dict(zip(checked, combo, strict=True)) for combo in itertools.product(*checked.values())]
    else:
        assert cells is not None
        if not cells:
            raise SweepError("cells: empty; give at least one cell")
        if len(cells) > max_cells:
            raise SweepError(f"cells: {len(cells)} cells, more than the {max_cells} a sweep may have")
        rows = [{name: check_value(name, v, server) for name, v in row.items()} for row in cells]
    out: dict[str, Cell] = {}
    for row in rows:
        config = apply(base, row)
        _check_maze(config)
        cell = Cell(row, config)
        out.setdefault(cell.key, cell)
    names = list(dict.fromkeys(name for row in rows for name in row))
    used = tuple((n, tuple(dict.fromkeys(_hashable(r[n]) for r in rows if n in r))) for n in names)
    return Sweep(base, used, tuple(out.values()))


def _hashable(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


SUMMARY_KEYS = ("jumpstart", "auc_gain", "transfer_ratio", "time_to_threshold", "asymptote_gain")


def summary(doc: Mapping[str, Any]) -> dict[str, Any]:
    """A cell's scorecard in brief: per condition its own scores and, against the chosen baseline, the gains.

    From the results document's ``scorecard`` (the per-episode tests are reduced to Holm's counts).
    """
    card = doc["scorecard"]
    baseline = card["baseline"]
    against = {r["name"]: r for r in card["against"].get(baseline, {}).get("conditions", [])}
    rows = []
    for c in card["conditions"]:
        row: dict[str, Any] = {k: c[k] for k in ("name", "runs", "episodes", "first_episode", "auc", "asymptote")}
        row["iqm"] = dict(c["iqm"])
        r = against.get(c["name"])
        if r is not None:
            row.update({k: r[k] for k in SUMMARY_KEYS})
            row["oracle_share_auc"] = (r["oracle_share"] or {}).get("auc")
            row["probability_of_improvement"] = dict(r["probability_of_improvement"])
            holm = r["episodes"]["significant"]["holm"]
            row["holm_better"], row["holm_worse"] = len(holm["better"]), len(holm["worse"])
        rows.append(row)
    return {"baseline": baseline, "oracle": card.get("oracle"), "conditions": rows}


SweepProgress = Callable[[str, int, int], None]
"""Called with (the cell and condition running, run-episodes done, run-episodes of the whole sweep)."""


def cell_label(cell: Cell) -> str:
    """The cell's settings in one short line: ``scale=10 alpha=0.2``."""
    return " ".join(f"{k}={_shown(v)}" for k, v in cell.settings.items()) or "base"


def run_sweep(
    sweep: Sweep,
    finished: Mapping[str, Mapping[str, Any]] | None = None,
    on_cell: Callable[[Cell, dict[str, Any]], None] | None = None,
    progress: SweepProgress | None = None,
    executor: Executor = local_executor,
    demos: Sequence[Demonstration] | None = None,
) -> dict[str, Mapping[str, Any]]:
    """Every cell's results document by key: ``finished`` ones as given, the others run one after another.

    ``on_cell`` sees each newly finished cell's document at once (to store it, so that a later call resumes);
    ``progress`` counts the finished cells' run-episodes as done from the start. A progress callback that
    raises stops the sweep between episode blocks; the cells finished so far have been handed to ``on_cell``.
    """
    finished = finished or {}
    out: dict[str, Mapping[str, Any]] = {}
    base = sum(c.config.units for c in sweep.cells if c.key in finished)
    total = sweep.units
    for cell in sweep.cells:
        if cell.key in finished:
            out[cell.key] = finished[cell.key]
            continue
        label = cell_label(cell)

        def tick(stage: str, done: int, _all: int, label: str = label, base: int = base) -> None:
            if progress is not None:
                progress(f"{label}: {stage}", base + done, total)

        doc = results_document(run_study(cell.config, demos, tick, executor))
        base += cell.config.units
        out[cell.key] = doc
        if on_cell is not None:
            on_cell(cell, doc)
    return out


def sweep_document(
    sweep: Sweep,
    results: Mapping[str, Mapping[str, Any]],
    reference: Callable[[Cell], str] | None = None,
) -> dict[str, Any]:
    """``sweep.json``: the base config, the factors and per cell its settings, status and summary.

    With ``reference`` each finished cell points to its results document (a path or a URL) instead of
    carrying it whole.
    """
    cells = []
    for cell in sweep.cells:
        entry: dict[str, Any] = {
            "key": cell.key,
            "settings": {k: list(v) if isinstance(v, tuple) else v for k, v in cell.settings.items()},
            "status": "done" if cell.key in results else "pending",
            "summary": None,
        }
        doc = results.get(cell.key)
        if doc is not None:
            entry["summary"] = summary(doc)
            if reference is not None:
                entry["results"] = reference(cell)
            else:
                entry["results_document"] = doc
        cells.append(entry)
    return {
        "format_version": SWEEP_FORMAT_VERSION,
        "base": sweep.base.to_dict(),
        "factors": {n: [list(v) if isinstance(v, tuple) else v for v in vals] for n, vals in sweep.factors},
        "cells": cells,
        "done": sum(c["status"] == "done" for c in cells),
        "total": len(cells),
    }
