"""``demoshape export`` and ``demoshape import``: the stored demonstrations in and out, in one of :data:`FORMATS`.

Every import replays each game from its seed, physics and inputs before anything is stored, in one
transaction: a file that does not replay is refused whole (exit 2, naming the game or episode, the first
divergent step and the field). An export whose filter matches nothing, an unknown format, a file that is not
of its format and a game id already stored also exit 2.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

from demoshape.cli.parquet_command import add_parquet_options
from demoshape.cli.server_commands import add_database_options, settings_from

USAGE_ERROR = 2


class CommandError(Exception):
    """A refusal the command reports on stderr with exit code 2."""


@dataclass(frozen=True)
class Format:
    """How one format exports a selection to a path and reads a path back into demonstrations."""

    export: Callable[[Any, Any, Path, argparse.Namespace], str]
    """(db session, DemoFilter, out path, args) -> a one-line summary; raises CommandError."""
    read: Callable[[Path], list[Any]] | None
    """path -> demonstrations, before the replay check; raises CommandError (None: export only)."""
    help: str


def _selected(db: Any, f: Any) -> list[Any]:
    from demoshape.storage import data

    demos = list(data.iter_demonstrations(db, f))
    if not demos:
        raise CommandError("the filter matches no demonstration: nothing to export")
    return demos


def _export_jsonl(db: Any, f: Any, out: Path, args: argparse.Namespace) -> str:
    from demoshape.core import demos_format

    demos = _selected(db, f)
    demos_format.write(str(out), demos)
    return f"{len(demos)} demonstrations -> {out}"


def _read_jsonl(path: Path) -> list[Any]:
    from demoshape.core import demos_format

    try:
        return demos_format.read(str(path))
    except (demos_format.DemosFormatError, UnicodeDecodeError) as exc:
        raise CommandError(f"{path}: {exc}") from None


def _export_npz(db: Any, f: Any, out: Path, args: argparse.Namespace) -> str:
    from demoshape.datasets.npz_format import to_npz

    demos = _selected(db, f)
    out.write_bytes(to_npz(demos))
    return f"{len(demos)} demonstrations -> {out}"


def _read_npz(path: Path) -> list[Any]:
    from demoshape.datasets.npz_format import NpzFormatError, from_npz

    try:
        return from_npz(path.read_bytes())
    except NpzFormatError as exc:
        raise CommandError(f"{path}: {exc}") from None


def _minari() -> Any:
    try:
        from demoshape.datasets import minari_format
    except ImportError as exc:
        raise CommandError(f"the minari format needs the gym extra (pip install 'demoshape[gym]'): {exc}") from None
    return minari_format


def _export_minari(db: Any, f: Any, out: Path, args: argparse.Namespace) -> str:
    m = _minari()
    try:
        done = m.export_minari(db, f, out, dataset_id=args.dataset_id, description=args.description)
    except m.DatasetError as exc:
        raise CommandError(str(exc)) from None
    return (
        f"{done.games} games ({done.demonstrations} selected demonstrations, {done.steps} steps) -> {done.path}; "
        f"load with MINARI_DATASETS_PATH={out} and minari.load_dataset({args.dataset_id!r})"
    )


def _read_minari(path: Path) -> list[Any]:
    m = _minari()
    try:
        demos: list[Any] = m.read_minari(path)
    except m.DatasetError as exc:
        raise CommandError(f"{path}: {exc}") from None
    return demos


def _export_parquet(db: Any, f: Any, out: Path, args: argparse.Namespace) -> str:
    from demoshape.cli.parquet_command import ParquetExportRefused, registry_export

    try:
        return registry_export(db, f, out, args)
    except ParquetExportRefused as exc:
        raise CommandError(str(exc)) from None


FORMATS: dict[str, Format] = {
    "jsonl": Format(_export_jsonl, _read_jsonl, "demonstrations JSON Lines (docs/formats.md); OUT is a file"),
    "npz": Format(_export_npz, _read_npz, "one NumPy .npz (docs/formats.md); OUT is a file"),
    "minari": Format(
        _export_minari, _read_minari, "a Minari dataset of FlappyBeacon-v0 games; OUT is a datasets folder"
    ),
    "parquet": Format(_export_parquet, None, "a LeRobot-v3-style Parquet folder (docs/formats.md); export only"),
}
"""The formats by name; each knows how to export and how to read (importing always replays first)."""


def _iso(value: str) -> datetime:
    try:
        return datetime.fromisoformat(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an ISO 8601 date or date-time, got {value!r}") from None


def _bool(value: str) -> bool:
    if value.lower() in ("true", "1", "yes"):
        return True
    if value.lower() in ("false", "0", "no"):
        return False
    raise argparse.ArgumentTypeError(f"expected true or false, got {value!r}")


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    """Adds ``export`` and ``import``."""
    formats = ", ".join(f"{name}: {fmt.help}" for name, fmt in FORMATS.items())
    p = sub.add_parser("export", help="write the stored demonstrations (the API's filter) in a format")
    p.add_argument("--format", required=True, help=f"one of {formats}")
    p.add_argument("--out", required=True, type=Path, help="file (jsonl, npz) or datasets folder (minari)")
    add_database_options(p)
    p.add_argument("--player")
    p.add_argument("--success", type=_bool, help="true or false")
    p.add_argument("--source", choices=("human", "bot"))
    p.add_argument("--since", type=_iso, help="ISO 8601")
    p.add_argument("--until", type=_iso, help="ISO 8601")
    p.add_argument("--min-length", type=int)
    p.add_argument("--game-id")
    p.add_argument("--dataset-id", default="demoshape/FlappyBeacon/demonstrations-v0", help="minari: its id")
    p.add_argument("--description", help="minari: the dataset's description")
    add_parquet_options(p)
    p.set_defaults(run=_export)

    p = sub.add_parser("import", help="store demonstrations from a file, each game replayed first (all or nothing)")
    p.add_argument("path", type=Path, help="file (jsonl, npz) or dataset folder (minari)")
    p.add_argument("--format", required=True, help=f"one of {', '.join(n for n, f in FORMATS.items() if f.read)}")
    add_database_options(p)
    p.set_defaults(run=_import)


def _format(name: str) -> Format:
    fmt = FORMATS.get(name)
    if fmt is None:
        raise CommandError(f"unknown format {name!r}; expected one of {', '.join(FORMATS)}")
    return fmt


def _sessions(args: argparse.Namespace) -> Any:
    from demoshape.storage.db import make_engine, make_sessionmaker, upgrade

    engine = make_engine(settings_from(args).resolved_database_url())
    upgrade(engine)
    return engine, make_sessionmaker(engine)


def _export(args: argparse.Namespace) -> int:
    from demoshape.storage import data

    try:
        fmt = _format(args.format)
        f = data.DemoFilter(
            player=args.player,
            success=args.success,
            source=args.source,
            since=args.since,
            until=args.until,
            min_length=args.min_length,
            game_id=args.game_id,
        )
        engine, sessions = _sessions(args)
        try:
            start = time.perf_counter()
            with sessions.begin() as db:
                summary = fmt.export(db, f, args.out, args)
            print(f"exported {summary} in {time.perf_counter() - start:.2f} s")
        finally:
            engine.dispose()
    except CommandError as exc:
        print(f"demoshape export: {exc}", file=sys.stderr)
        return USAGE_ERROR
    return 0


def _check_ids(demos: list[Any]) -> None:
    """What the database cannot store: ids and names longer than its columns, or empty."""
    for d in demos:
        for name, value in (("game_id", d.game_id), ("player", d.player)):
            if not 1 <= len(value) <= 64 or "\x00" in value:
                raise CommandError(f"game {d.game_id[:64]!r}: {name} must be 1 to 64 characters, no NUL")


def _import(args: argparse.Namespace) -> int:
    from demoshape.core.replay_check import NotReplayable
    from demoshape.storage import data

    try:
        fmt = _format(args.format)
        if fmt.read is None:
            raise CommandError(f"the {args.format} format is export only; import jsonl, npz or minari")
        if not args.path.exists():
            raise CommandError(f"{args.path}: no such file or folder")
        demos = fmt.read(args.path)
        if not demos:
            raise CommandError(f"{args.path}: holds no demonstrations")
        _check_ids(demos)
        engine, sessions = _sessions(args)
        try:
            with sessions.begin() as db:  # one transaction: a refusal stores nothing
                taken = data.existing_game_ids(db, {d.game_id for d in demos})
                if taken:
                    raise CommandError(f"games already stored: {sorted(taken)[:5]}")
                try:
                    n = data.import_demonstrations(db, demos)
                except NotReplayable as exc:
                    raise CommandError(f"refused, nothing stored: {exc}") from None
        finally:
            engine.dispose()
    except CommandError as exc:
        print(f"demoshape import: {exc}", file=sys.stderr)
        return USAGE_ERROR
    print(f"imported {n} demonstrations of {len({d.game_id for d in demos})} games, every one replayed")
    return 0
