"""``demoshape sweep``: one study per cell of a grid over settings, resumable from its output folder.

``--grid NAME=V1,V2,...`` (repeatable) names a setting (any of reproduce's, by its field name: ``scale``,
``alpha``, ``distance_unit``, ``maze``, ``radius`` ...) and its values; the other flags set the base study as
for ``reproduce``. For a list setting one value's items are joined by ``+`` (``--grid demos=5+20,100``).
The folder gets ``cells/<key>/results.json`` per finished cell and ``sweep.json`` (rewritten after each
cell); rerun the same command to resume: cells whose results are there are not run again.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from demoshape.cli import setting_flags
from demoshape.core.configs import AgentSettings, LearningSettings, StudyConfig
from demoshape.core.settings_spec import specs
from demoshape.core.transfer import ValueScale

BASE_SETTINGS: tuple[tuple[type, tuple[str, ...]], ...] = (
    (StudyConfig, tuple(n for n in specs(StudyConfig) if n not in ("layout", "demo_seed"))),
    (LearningSettings, tuple(specs(LearningSettings))),
    (ValueScale, tuple(specs(ValueScale))),
    (AgentSettings, tuple(specs(AgentSettings))),
)
"""The base study's flags: every setting; as in ``reproduce``, ``--seed`` seeds the demonstrator's games too."""


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    """Adds ``sweep``; the base study's flags are generated from the domain's dataclasses."""
    p = sub.add_parser("sweep", help="one study per cell of a grid over settings; writes sweep.json, resumable")
    p.add_argument(
        "--grid",
        action="append",
        default=[],
        metavar="NAME=V1,V2",
        help="a setting and its values (repeat for more factors; every combination is a cell; list items joined by +)",
    )
    p.add_argument(
        "--cells-file",
        metavar="JSON",
        help='instead of --grid: a JSON list of cells, each {"setting": value, ...} (a list setting\'s value a list)',
    )
    for cls, names in BASE_SETTINGS:
        setting_flags.add_all(p, cls, names)
    p.add_argument("--demos-file", help="demonstrations (JSON Lines) for every cell; default: the demonstrator")
    p.add_argument("--out", required=True, help="output folder (finished cells in it are kept)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_sweep)


def _fail(message: str) -> int:
    print(f"demoshape: {message}", file=sys.stderr)
    return 2


def parse_grid(items: list[str]) -> dict[str, list[Any]]:
    """``NAME=V1,V2`` texts -> name -> values typed as the setting (bounds are checked by the sweep)."""
    from demoshape.core.sweep import SweepError, factors

    known = factors()
    grid: dict[str, list[Any]] = {}
    for text in items:
        name, sep, values = text.partition("=")
        name = name.strip().replace("-", "_")
        if not sep:
            raise SweepError(f"{name or text}: expected NAME=V1,V2,..., got {text!r}")
        if name in grid:
            raise SweepError(f"{name}: given twice; list all its values in one --grid")
        target = "radii" if name == "radius" else name
        if target not in known:
            raise SweepError(f"{name}: unknown setting; a sweep may vary {', '.join(sorted([*known, 'radius']))}")
        spec = known[target][1]
        kind = spec.item_type

        def one(x: str, name: str = name, kind: Any = kind) -> Any:
            try:
                return kind(x.strip())
            except ValueError:
                raise SweepError(f"{name}: expected {kind.__name__}, got {x.strip()!r}") from None

        parts = [v for v in values.split(",") if v.strip()]
        listed = spec.is_tuple and name != "radius"
        grid[name] = [[one(x) for x in v.split("+") if x.strip()] if listed else one(v) for v in parts]
    return grid


def _sweep(args: argparse.Namespace) -> int:
    from demoshape.core import demos_format, sweep

    try:
        learning = LearningSettings(**setting_flags.values(args, LearningSettings))
        base = StudyConfig(
            **setting_flags.values(args, StudyConfig),
            learning=learning,
            value_scale=ValueScale(**setting_flags.values(args, ValueScale)),
            agent=AgentSettings(**setting_flags.values(args, AgentSettings)),
            demo_seed=args.seed,
        )
        if args.cells_file and args.grid:
            raise sweep.SweepError("grid: give --grid or --cells-file, not both")
        if args.cells_file:
            plan = sweep.expand(base, cells=_read_cells(Path(args.cells_file)))
        else:
            plan = sweep.expand(base, grid=parse_grid(args.grid))
        demos = demos_format.read(args.demos_file) if args.demos_file else None
    except (OSError, ValueError) as exc:
        return _fail(str(exc))
    out = Path(args.out)
    finished = _finished_cells(out, {c.key for c in plan.cells})
    (out / "cells").mkdir(parents=True, exist_ok=True)
    stored: dict[str, Any] = dict(finished)

    def reference(cell: sweep.Cell) -> str:
        return f"cells/{cell.key}/results.json"

    def write_sweep() -> None:
        doc = sweep.sweep_document(plan, stored, reference)
        _write(out / "sweep.json", json.dumps(doc, indent=1))

    def on_cell(cell: sweep.Cell, doc: dict[str, Any]) -> None:
        folder = out / "cells" / cell.key
        folder.mkdir(parents=True, exist_ok=True)
        _write(folder / "results.json", json.dumps(doc))
        stored[cell.key] = doc
        write_sweep()

    write_sweep()
    print(f"{len(plan.cells)} cells, {len(finished)} already finished in {out}", file=sys.stderr)
    bar = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=plan.units, unit=" run-episodes", unit_scale=True, dynamic_ncols=True, file=sys.stderr)
        bar.update(sum(c.config.units for c in plan.cells if c.key in finished))

    def progress(stage: str, done: int, total: int) -> None:
        if bar is not None:
            bar.set_description(stage[:60])
            bar.update(done - bar.n)

    try:
        sweep.run_sweep(plan, finished, on_cell, progress, demos=demos)
    except ValueError as exc:
        return _fail(str(exc))
    finally:
        if bar is not None:
            bar.close()
    print(table(sweep.sweep_document(plan, stored, reference)))
    print(f"wrote {out / 'sweep.json'} and {len(plan.cells)} cells' results.json under {out / 'cells'}")
    return 0


def _read_cells(path: Path) -> list[dict[str, Any]]:
    from demoshape.core.sweep import SweepError

    try:
        cells = json.loads(path.read_text())
    except ValueError as exc:
        raise SweepError(f"cells: {path} is not JSON ({exc})") from None
    if not isinstance(cells, list) or not all(isinstance(c, dict) for c in cells):
        raise SweepError(f"cells: {path} must hold a JSON list of objects (setting -> value)")
    return cells


def _write(path: Path, text: str) -> None:
    """Whole or not at all: a crash mid-write leaves the old file (or none), never half of one."""
    part = path.with_name(path.name + ".part")
    part.write_text(text)
    part.replace(path)


def _finished_cells(out: Path, keys: set[str]) -> dict[str, Any]:
    """The cells of this sweep already in ``out``: a results.json whose config hashes to its folder's key."""
    from demoshape.core.sweep import document_key

    found: dict[str, Any] = {}
    for key in keys:
        path = out / "cells" / key / "results.json"
        try:
            doc = json.loads(path.read_text())
        except (OSError, ValueError):
            continue  # not run yet, or cut off while being written: run it again
        if isinstance(doc, dict) and document_key(doc.get("config", {})) == key and "scorecard" in doc:
            found[key] = doc
    return found


COLUMNS = ("AUC gain", "ratio", "IQM [95 % CI]", "P(improve) [CI]", "oracle")


def table(doc: dict[str, Any]) -> str:
    """Cells x scorecard metrics: per finished cell and condition, its gains over the cell's baseline."""
    from demoshape.presentation.scorecard_table import compact

    names = list(doc["factors"])
    rows = []
    for cell in doc["cells"]:
        if cell["summary"] is None:
            continue
        given = cell["settings"]
        settings = [
            setting_flags.shown(tuple(given[n]) if isinstance(given[n], list) else given[n]) if n in given else "-"
            for n in names
        ]
        for c in cell["summary"]["conditions"]:
            p, iqm, share = c.get("probability_of_improvement"), c["iqm"], c.get("oracle_share_auc")
            ratio = c.get("transfer_ratio")
            rows.append(
                [
                    *settings,
                    c["name"],
                    "-" if c.get("auc_gain") is None else compact(c["auc_gain"]),
                    "-" if ratio is None else f"{ratio:+.1%}",
                    f"{compact(iqm['value'])} [{compact(iqm['ci_low'])}, {compact(iqm['ci_high'])}]",
                    "-" if p is None else f"{p['value']:.2f} [{p['ci_low']:.2f}, {p['ci_high']:.2f}]",
                    "-" if share is None else f"{share:.2f}",
                ]
            )
    baselines = sorted({cell["summary"]["baseline"] for cell in doc["cells"] if cell["summary"]})
    header = [*names, "condition", *COLUMNS]
    widths = [max(len(str(r[i])) for r in [header, *rows]) for i in range(len(header))]
    lines = [f"against {', '.join(baselines) or '-'}:"]
    lines += ["  ".join(str(x).ljust(w) for x, w in zip(r, widths, strict=True)).rstrip() for r in [header, *rows]]
    return "\n".join(lines)
