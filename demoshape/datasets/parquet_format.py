"""Demonstrations as a Parquet dataset laid out like LeRobot v3 (``docs/formats.md``, "Parquet dataset").

``meta/info.json`` (schema, tick rate, physics, counts, the filter), ``meta/stats.json`` (per-column min, max, mean,
std), ``meta/episodes/chunk-000/file-000.parquet`` (one row per episode, with the row range it occupies in the data
table) and ``data/chunk-000/file-000.parquet`` (one row per tick, many episodes per file). The writer streams: each
batch of episodes becomes one row group of each table, and a file rolls over after ``rows_per_file`` rows (an
episode never straddles two files), so memory holds one batch whatever the export's size.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from demoshape.core.flappy import Physics
from demoshape.storage.data.batches import StoredEpisode
from demoshape.storage.data.demonstrations import DemoFilter

FORMAT = "demoshape-parquet"
FORMAT_VERSION = "1.0"
CHUNK_FILE = "chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
DATA_PATH = "data/" + CHUNK_FILE
EPISODES_PATH = "meta/episodes/" + CHUNK_FILE

DATA_SCHEMA = pa.schema(
    [
        pa.field("index", pa.int64()),
        pa.field("episode_index", pa.int64()),
        pa.field("frame_index", pa.int64()),
        pa.field("timestamp", pa.float64()),
        pa.field("t", pa.int64()),
        pa.field("x", pa.float64()),
        pa.field("y", pa.float64()),
        pa.field("v", pa.float64()),
        pa.field("flap", pa.int64()),
        pa.field("dx", pa.float64()),
        pa.field("dy", pa.float64()),
    ]
)
DATA_DESCRIPTIONS = {
    "index": "row of the whole data table (0-based, across files)",
    "episode_index": "the episode (a row of meta/episodes), 0-based in export order",
    "frame_index": "state within the episode (0-based)",
    "timestamp": "seconds since the episode's first state at the game's tick rate (frame_index / tick_rate)",
    "t": "tick of the state (0 = the start of the game)",
    "x": "the bird's horizontal position",
    "y": "the bird's height (0 = floor)",
    "v": "the bird's vertical speed",
    "flap": "1 where a flap was applied on the tick that leaves this state",
    "dx": "counting state: distance to the next tube's right edge",
    "dy": "counting state: height above the next window's middle line",
}
EPISODES_SCHEMA = pa.schema(
    [
        pa.field("episode_index", pa.int64()),
        pa.field("episode_id", pa.string()),
        pa.field("game_id", pa.string()),
        pa.field("game_episode_index", pa.int64()),
        pa.field("seed", pa.int64()),
        pa.field("length", pa.int64()),
        pa.field("dataset_from_index", pa.int64()),
        pa.field("dataset_to_index", pa.int64()),
        pa.field("data/chunk_index", pa.int64()),
        pa.field("data/file_index", pa.int64()),
        pa.field("success", pa.bool_()),
        pa.field("complete", pa.bool_()),
        pa.field("verified", pa.bool_()),
        pa.field("player", pa.string()),
        pa.field("source", pa.string()),
        pa.field("start_tick", pa.int64()),
        pa.field("window_middle", pa.float64()),
        pa.field("created_at", pa.timestamp("us", tz="UTC")),
        pa.field("physics", pa.string()),
        pa.field("label_excluded", pa.bool_()),
        pa.field("label_quality", pa.string()),
        pa.field("label_reason", pa.string()),
    ]
)


class EmptySelection(ValueError):
    """The filter selects no episode: nothing is written."""


@dataclass(frozen=True)
class Layout:
    """How the tables are cut into files (LeRobot cuts by megabytes; rows are predictable and cheap to count)."""

    rows_per_file: int = 5_000_000
    episodes_per_file: int = 1_000_000
    files_per_chunk: int = 1000
    compression: str = "zstd"


@dataclass
class ExportSummary:
    episodes: int = 0
    frames: int = 0
    games: int = 0
    files: list[str] = field(default_factory=list)
    """Every file written, relative to the dataset's folder."""
    bytes: int = 0


class _RollingWriter:
    """One table's files: ``write`` appends a table as one row group, rolling to a new file when this one is full."""

    def __init__(self, root: Path, template: str, schema: pa.Schema, per_file: int, layout: Layout) -> None:
        self.root, self.template, self.schema, self.per_file, self.layout = root, template, schema, per_file, layout
        self.chunk = self.file = self.rows = 0
        self.writer: pq.ParquetWriter | None = None
        self.paths: list[str] = []

    def place(self, rows: int) -> tuple[int, int]:
        """The (chunk, file) the next ``rows`` rows go to, opening a new file if they would overflow this one."""
        if self.writer is not None and self.rows > 0 and self.rows + rows > self.per_file:
            self.writer.close()
            self.writer, self.rows = None, 0
            self.file += 1
            if self.file == self.layout.files_per_chunk:
                self.chunk, self.file = self.chunk + 1, 0
        return self.chunk, self.file

    def write(self, table: pa.Table) -> None:
        self.place(table.num_rows)
        if self.writer is None:
            rel = self.template.format(chunk_index=self.chunk, file_index=self.file)
            path = self.root / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            self.writer = pq.ParquetWriter(path, self.schema, compression=self.layout.compression)
            self.paths.append(rel)
        self.writer.write_table(table, row_group_size=max(1, table.num_rows))
        self.rows += table.num_rows

    def close(self) -> None:
        if self.writer is not None:
            self.writer.close()
            self.writer = None


class _Stats:
    """Running min, max, sum and sum of squares per data column (``meta/stats.json``)."""

    def __init__(self) -> None:
        self.n = 0
        self.acc: dict[str, list[float]] = {}

    def add(self, columns: dict[str, np.ndarray]) -> None:
        self.n += len(next(iter(columns.values())))
        for name, values in columns.items():
            v = values.astype(np.float64)
            lo, hi, s, ss = (
                float(v.min()),
                float(v.max()),
                float(v.sum()),
                float(np.square(v).sum()),
            )  # not np.dot: BLAS threads spin on a busy machine
            a = self.acc.setdefault(name, [math.inf, -math.inf, 0.0, 0.0])
            a[0], a[1], a[2], a[3] = min(a[0], lo), max(a[1], hi), a[2] + s, a[3] + ss

    def document(self) -> dict[str, dict[str, float | int]]:
        out: dict[str, dict[str, float | int]] = {}
        for name, (lo, hi, s, ss) in self.acc.items():
            mean = s / self.n
            out[name] = {"min": lo, "max": hi, "mean": mean, "std": math.sqrt(max(0.0, ss / self.n - mean * mean))}
            out[name]["count"] = self.n
        return out


def write_parquet(
    out_dir: Path,
    batches: Iterable[Sequence[StoredEpisode]],
    *,
    filter_used: dict[str, Any],
    layout: Layout | None = None,
) -> ExportSummary:
    """Writes the episodes of ``batches`` (export order) as a dataset in ``out_dir`` (absent or empty).

    Raises :class:`EmptySelection` (and writes nothing) when the batches hold no episode.
    """
    layout = layout or Layout()
    out_dir = Path(out_dir)
    if out_dir.exists() and any(out_dir.iterdir()):
        raise FileExistsError(f"{out_dir} is not empty")
    data = _RollingWriter(out_dir, DATA_PATH, DATA_SCHEMA, layout.rows_per_file, layout)
    episodes = _RollingWriter(out_dir, EPISODES_PATH, EPISODES_SCHEMA, layout.episodes_per_file, layout)
    stats = _Stats()
    summary = ExportSummary()
    games: set[str] = set()
    physics: list[dict[str, Any]] = []  # the distinct physics, in the order met (almost always one)
    try:
        for batch in batches:
            if not batch:
                continue
            chunk, file = data.place(sum(e.length for e in batch))
            rates = np.array([_tick_rate(e) for e in batch])
            columns = _data_columns(batch, summary.episodes, summary.frames, rates)
            data.write(pa.table(columns, schema=DATA_SCHEMA))
            episodes.write(_episodes_table(batch, summary.episodes, summary.frames, chunk, file))
            stats.add({k: v for k, v in columns.items() if k not in ("index", "episode_index")})
            for e in batch:
                games.add(e.game_id)
                if e.physics not in physics:
                    physics.append(e.physics)
            summary.episodes += len(batch)
            summary.frames += len(columns["index"])
    finally:
        data.close()
        episodes.close()
    if summary.episodes == 0:
        raise EmptySelection("the filter matches no demonstration: nothing to export")
    summary.games = len(games)
    meta = out_dir / "meta"
    (meta / "stats.json").write_text(json.dumps(stats.document(), indent=2) + "\n")
    info = _info(summary, physics, filter_used, layout)
    (meta / "info.json").write_text(json.dumps(info, indent=2) + "\n")
    summary.files = ["meta/info.json", "meta/stats.json", *episodes.paths, *data.paths]
    summary.bytes = sum((out_dir / p).stat().st_size for p in summary.files)
    return summary


def _tick_rate(e: StoredEpisode) -> float:
    return float(e.physics.get("tick_rate", Physics.tick_rate))


def _data_columns(
    batch: Sequence[StoredEpisode], first_episode: int, first_row: int, rates: np.ndarray
) -> dict[str, np.ndarray]:
    lengths = np.array([e.length for e in batch], dtype=np.int64)
    n = int(lengths.sum())
    starts = np.cumsum(lengths) - lengths
    frame = np.arange(n, dtype=np.int64) - np.repeat(starts, lengths)
    out: dict[str, np.ndarray] = {
        "index": np.arange(first_row, first_row + n, dtype=np.int64),
        "episode_index": np.repeat(np.arange(first_episode, first_episode + len(batch), dtype=np.int64), lengths),
        "frame_index": frame,
        "timestamp": frame / np.repeat(rates, lengths),
    }
    for name in ("t", "x", "y", "v", "flap", "dx", "dy"):
        out[name] = np.concatenate([e.arrays[name] for e in batch])
    return out


def _episodes_table(
    batch: Sequence[StoredEpisode], first_episode: int, first_row: int, chunk: int, file: int
) -> pa.Table:
    lengths = np.array([e.length for e in batch], dtype=np.int64)
    ends = first_row + np.cumsum(lengths)
    n = len(batch)
    columns: dict[str, Any] = {
        "episode_index": np.arange(first_episode, first_episode + n, dtype=np.int64),
        "episode_id": [f"{e.game_id}:{e.episode_index}" for e in batch],
        "game_id": [e.game_id for e in batch],
        "game_episode_index": [e.episode_index for e in batch],
        "seed": [e.seed for e in batch],
        "length": lengths,
        "dataset_from_index": ends - lengths,
        "dataset_to_index": ends,
        "data/chunk_index": np.full(n, chunk, dtype=np.int64),
        "data/file_index": np.full(n, file, dtype=np.int64),
        "success": [e.success for e in batch],
        "complete": [e.complete for e in batch],
        "verified": [e.recorded for e in batch],
        "player": [e.player for e in batch],
        "source": [e.source for e in batch],
        "start_tick": [e.start_tick for e in batch],
        "window_middle": [e.window_middle for e in batch],
        "created_at": [_utc(e.created_at) for e in batch],
        "physics": [json.dumps(e.physics, sort_keys=True) for e in batch],
        "label_excluded": [e.labels.excluded if e.labels else None for e in batch],
        "label_quality": [e.labels.quality if e.labels else None for e in batch],
        "label_reason": [e.labels.reason if e.labels else None for e in batch],
    }
    return pa.table(columns, schema=EPISODES_SCHEMA)


def _utc(value: datetime | None) -> datetime | None:
    """SQLite hands back naive datetimes: they were written in UTC."""
    if value is None or value.tzinfo is not None:
        return value
    return value.replace(tzinfo=UTC)


def _info(
    summary: ExportSummary, physics: list[dict[str, Any]], filter_used: dict[str, Any], layout: Layout
) -> dict[str, Any]:
    rates = sorted({float(p.get("tick_rate", Physics.tick_rate)) for p in physics})
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "modelled_on": "LeRobot dataset v3.0 (meta/info.json, meta/episodes/, data/, chunk-XXX/file-YYY.parquet)",
        "fps": rates[0] if len(rates) == 1 else None,
        "tick_rates": rates,
        "physics": physics[0] if len(physics) == 1 else None,
        "physics_variants": len(physics),
        "total_episodes": summary.episodes,
        "total_frames": summary.frames,
        "total_games": summary.games,
        "chunks_size": layout.files_per_chunk,
        "rows_per_file": layout.rows_per_file,
        "episodes_per_file": layout.episodes_per_file,
        "compression": layout.compression,
        "data_path": DATA_PATH,
        "episodes_path": EPISODES_PATH,
        "filter": filter_used,
        "exported_at": datetime.now(UTC).isoformat(),
        "features": {f.name: _feature(f, DATA_DESCRIPTIONS[f.name]) for f in DATA_SCHEMA},
        "episode_features": {f.name: {"dtype": str(f.type)} for f in EPISODES_SCHEMA},
    }


def _feature(f: pa.Field, description: str) -> dict[str, Any]:
    return {"dtype": str(f.type), "shape": [1], "description": description}


def filter_document(f: DemoFilter) -> dict[str, Any]:
    """The filter's fields that differ from the default (everything, excluded episodes left out) as JSON
    (dates as ISO 8601): ``info.json``'s ``filter``."""
    default = asdict(DemoFilter())
    out: dict[str, Any] = {}
    for name, value in asdict(f).items():
        if value != default[name]:
            out[name] = value.isoformat() if isinstance(value, datetime) else value
    return out
