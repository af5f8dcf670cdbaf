"""``demoshape export --format parquet``: the selected demonstrations as a Parquet dataset folder (docs/formats.md).

Kept apart from the other export formats so it merges cleanly: ``add_commands`` registers a parquet-only
``export`` until the formats share one registry; then the registry's ``parquet`` entry calls
:func:`registry_export` (turning :class:`ParquetExportRefused` into its own refusal) and its export parser takes
:func:`add_parquet_options`. Exit codes: 0 written, 2 bad arguments, an empty selection, a non-empty ``--out``
or no pyarrow.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from datetime import datetime
from pathlib import Path
from typing import Any

from demoshape.cli.server_commands import add_database_options, settings_from

FORMAT = "parquet"


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    p = sub.add_parser("export", help="the stored demonstrations (a filter selects them) as a dataset")
    p.add_argument("--format", choices=[FORMAT], required=True, help="parquet: a LeRobot-v3-style folder")
    p.add_argument("--out", required=True, help="folder to write (absent or empty)")
    add_filter_options(p)
    add_parquet_options(p)
    add_database_options(p)
    p.set_defaults(run=run_parquet_export)


def add_filter_options(p: argparse.ArgumentParser) -> None:
    """The REST export's filter (``GET /api/demonstrations?...``) as flags."""
    p.add_argument("--player", default=None)
    p.add_argument("--success", choices=["true", "false"], default=None)
    p.add_argument("--source", choices=["human", "bot"], default=None)
    p.add_argument("--since", type=datetime.fromisoformat, default=None, help="ISO 8601 date or date-time")
    p.add_argument("--until", type=datetime.fromisoformat, default=None, help="ISO 8601 date or date-time")
    p.add_argument("--min-length", type=int, default=None)
    p.add_argument("--game-id", default=None)


def add_parquet_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--batch", type=int, default=500, help="episodes per read and per row group (default 500)")
    p.add_argument("--rows-per-file", type=int, default=5_000_000, help="data rows per Parquet file")


def demo_filter(args: argparse.Namespace) -> Any:
    from demoshape.storage.data import DemoFilter

    success = None if args.success is None else args.success == "true"
    return DemoFilter(
        player=args.player,
        success=success,
        source=args.source,
        since=args.since,
        until=args.until,
        min_length=args.min_length,
        game_id=args.game_id,
    )


class ParquetExportRefused(Exception):
    """Why nothing was written (the command prints it and exits 2)."""


def export_to(db: Any, f: Any, out: Path, batch: int = 500, rows_per_file: int = 5_000_000) -> str:
    """Writes the selection of ``f`` as a Parquet dataset folder ``out``; a one-line summary. What a formats
    registry calls (``demoshape.cli.data_commands``: ``(db, filter, out, args) -> summary``)."""
    if importlib.util.find_spec("pyarrow") is None:
        raise ParquetExportRefused("the parquet format needs the parquet extra (pip install 'demoshape[parquet]')")
    if batch < 1 or rows_per_file < 1:
        raise ParquetExportRefused("--batch and --rows-per-file must be at least 1")
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise ParquetExportRefused(f"{out} exists and is not an empty folder")
    from demoshape.datasets.parquet_format import EmptySelection, Layout, filter_document, write_parquet
    from demoshape.storage import data

    start = time.perf_counter()
    try:
        summary = write_parquet(
            out,
            data.iter_episode_batches(db, f, batch),
            filter_used=filter_document(f),
            layout=Layout(rows_per_file=rows_per_file),
        )
    except EmptySelection as exc:
        raise ParquetExportRefused(f"{exc}; nothing written") from None
    seconds = time.perf_counter() - start
    return (
        f"{summary.episodes} episodes ({summary.frames} rows, {summary.games} games) -> {out}: "
        f"{len(summary.files)} files, {summary.bytes / 1e6:.1f} MB, {summary.episodes / seconds:.0f} episodes/s"
    )


def registry_export(db: Any, f: Any, out: Path, args: argparse.Namespace) -> str:
    """:func:`export_to` with the flags of :func:`add_parquet_options` (their defaults where a parser lacks them)."""
    return export_to(db, f, Path(out), getattr(args, "batch", 500), getattr(args, "rows_per_file", 5_000_000))


def run_parquet_export(args: argparse.Namespace) -> int:
    from demoshape.storage.db import make_engine, make_sessionmaker, upgrade

    f = demo_filter(args)
    engine = make_engine(settings_from(args).resolved_database_url())
    try:
        upgrade(engine)
        with make_sessionmaker(engine).begin() as db:
            line = registry_export(db, f, Path(args.out), args)
    except ParquetExportRefused as exc:
        print(f"demoshape export: {exc}", file=sys.stderr)
        return 2
    finally:
        engine.dispose()
    print(f"wrote {line}")
    return 0
