"""The Parquet dataset (docs/formats.md): written in batches from a real database, read back with pyarrow and with
Hugging Face ``datasets``, every value equal to the stored episodes'."""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import datasets
import numpy as np
import pyarrow.dataset as pads
import pyarrow.parquet as pq
import pytest
from sqlalchemy import update
from sqlalchemy.orm import Session, sessionmaker

from demoshape.cli import main
from demoshape.core.demonstrator import play
from demoshape.core.demos_format import Demonstration, from_game
from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.datasets.parquet_format import EmptySelection, Layout, filter_document, write_parquet
from demoshape.storage import data
from demoshape.storage.data.batches import EpisodeLabels
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import GameRecord, GameStatus

GAMES = 6


@pytest.fixture(scope="module", params=["sqlite", "postgresql"])
def db_url(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> str:
    """One database per backend: the keyset pagination compares (created_at, id) in SQL."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path_factory.mktemp('parquet') / 'demoshape.sqlite3'}"
    url: str = request.getfixturevalue("postgres").new_database()
    return url


@pytest.fixture(scope="module")
def sessions(db_url: str) -> Iterator[sessionmaker[Session]]:
    engine = make_engine(db_url)
    upgrade(engine)
    maker = make_sessionmaker(engine)
    with maker.begin() as db:
        for k in range(GAMES):
            game = play(100 + k, 200 + k, max_ticks=1500)
            data.import_demonstrations(db, from_game(game, f"game-{k}", f"player{k % 2}", "bot" if k % 3 else "human"))
        db.execute(update(GameRecord).where(GameRecord.id == "game-0").values(status=GameStatus.OVER))
    yield maker
    engine.dispose()


def _stored(sessions: sessionmaker[Session], f: data.DemoFilter | None = None) -> list[Demonstration]:
    with sessions.begin() as db:
        return list(data.iter_demonstrations(db, f or data.DemoFilter()))


def _export(sessions: sessionmaker[Session], out: Path, batch: int, rows_per_file: int = 5_000_000) -> None:
    with sessions.begin() as db:
        write_parquet(
            out,
            data.iter_episode_batches(db, data.DemoFilter(), batch),
            filter_used={},
            layout=Layout(rows_per_file=rows_per_file),
        )


def _check_tables(
    episodes: dict[str, list[object]], rows: dict[str, list[object]], stored: list[Demonstration]
) -> None:
    assert len(episodes["episode_index"]) == len(stored)
    assert len(rows["index"]) == sum(d.length for d in stored)
    assert rows["index"] == list(range(len(rows["index"])))
    for k, d in enumerate(stored):
        assert episodes["episode_index"][k] == k
        assert episodes["episode_id"][k] == d.episode_id
        assert episodes["game_id"][k] == d.game_id
        assert episodes["game_episode_index"][k] == d.episode_index
        assert episodes["seed"][k] == d.seed
        assert episodes["success"][k] == d.success
        assert episodes["complete"][k] == d.complete
        assert episodes["verified"][k] == (d.game_id == "game-0")
        assert episodes["player"][k] == d.player
        assert episodes["source"][k] == d.source
        assert episodes["length"][k] == d.length
        assert json.loads(str(episodes["physics"][k])) == d.physics.to_dict()
        assert [episodes[f"label_{x}"][k] for x in ("excluded", "quality", "reason")] == [None, None, None]
        lo, hi = episodes["dataset_from_index"][k], episodes["dataset_to_index"][k]
        assert isinstance(lo, int) and isinstance(hi, int) and hi - lo == d.length
        assert rows["episode_index"][lo:hi] == [k] * d.length
        assert rows["frame_index"][lo:hi] == list(range(d.length))
        for name in TRAJECTORY_FIELDS:  # bit for bit: the same float64 / int64 values
            assert np.array_equal(np.asarray(rows[name][lo:hi]), d.arrays[name]), (k, name)
            assert np.asarray(rows[name][lo:hi]).dtype == d.arrays[name].dtype


def test_pyarrow_reads_every_stored_value_back(sessions: sessionmaker[Session], tmp_path: Path) -> None:
    out = tmp_path / "ds"
    _export(sessions, out, batch=7, rows_per_file=600)
    stored = _stored(sessions)
    assert len(stored) > 30
    episodes = pq.read_table(out / "meta" / "episodes").to_pydict()
    rows = pads.dataset(out / "data", format="parquet").to_table().to_pydict()
    _check_tables(episodes, rows, stored)
    # the episodes' file columns name the file holding their rows: each file starts where the previous one ended
    for k in range(len(stored)):
        path = (
            out / f"data/chunk-{episodes['data/chunk_index'][k]:03d}/file-{episodes['data/file_index'][k]:03d}.parquet"
        )
        first = pq.read_table(path, columns=["index"]).column("index")
        lo, hi = episodes["dataset_from_index"][k], episodes["dataset_to_index"][k]
        assert isinstance(lo, int) and first[0].as_py() <= lo and hi - 1 <= first[-1].as_py()
    info = json.loads((out / "meta" / "info.json").read_text())
    assert info["total_episodes"] == len(stored)
    assert info["total_frames"] == len(rows["index"])
    assert info["total_games"] == GAMES
    assert info["fps"] == 30.0 and info["physics"] == stored[0].physics.to_dict()
    assert set(info["features"]) == set(rows)
    stats = json.loads((out / "meta" / "stats.json").read_text())
    assert stats["y"]["max"] == max(rows["y"]) and stats["y"]["count"] == len(rows["y"])


def test_the_writer_streams_one_row_group_per_batch_across_files(
    sessions: sessionmaker[Session], tmp_path: Path
) -> None:
    out = tmp_path / "ds"
    _export(sessions, out, batch=5, rows_per_file=1000)
    n = len(_stored(sessions))
    files = sorted((out / "data").rglob("*.parquet"))
    assert len(files) > 1  # rolled over
    groups = sum(pq.ParquetFile(f).metadata.num_row_groups for f in files)
    assert groups == -(-n // 5)  # one row group per batch of 5 episodes: never the whole selection at once
    assert pq.ParquetFile(out / "meta/episodes/chunk-000/file-000.parquet").metadata.num_row_groups == groups


def test_hugging_face_datasets_loads_the_same_values(sessions: sessionmaker[Session], tmp_path: Path) -> None:
    out = tmp_path / "ds"
    _export(sessions, out, batch=11)
    cache = tmp_path / "hf-cache"
    eps = datasets.load_dataset(
        "parquet", data_files=str(out / "meta/episodes/*/*.parquet"), split="train", cache_dir=str(cache)
    )
    rows = datasets.load_dataset(
        "parquet", data_files=str(out / "data/*/*.parquet"), split="train", cache_dir=str(cache)
    )
    _check_tables(eps.to_dict(), rows.to_dict(), _stored(sessions))


def test_an_empty_selection_writes_nothing(sessions: sessionmaker[Session], tmp_path: Path) -> None:
    out = tmp_path / "ds"
    f = data.DemoFilter(player="nobody")
    with sessions.begin() as db, pytest.raises(EmptySelection):
        write_parquet(out, data.iter_episode_batches(db, f), filter_used=filter_document(f))
    assert not out.exists() or not any(out.rglob("*.parquet"))


def test_the_cli_writes_the_filtered_selection_and_exits_2_on_nothing(
    sessions: sessionmaker[Session], db_url: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "ds"
    code = main(["export", "--format", "parquet", "--out", str(out), "--database", db_url, "--player", "player1"])
    assert code == 0, capsys.readouterr().err
    stored = _stored(sessions, data.DemoFilter(player="player1"))
    episodes = pq.read_table(out / "meta" / "episodes").to_pydict()
    assert episodes["episode_id"] == [d.episode_id for d in stored]
    assert json.loads((out / "meta" / "info.json").read_text())["filter"] == {"player": "player1"}
    empty = tmp_path / "empty"
    assert main(["export", "--format", "parquet", "--out", str(empty), "--database", db_url, "--player", "x"]) == 2
    assert "matches no demonstration: nothing to export" in capsys.readouterr().err
    assert main(["export", "--format", "parquet", "--out", str(out), "--database", db_url]) == 2  # not empty
    assert "not an empty folder" in capsys.readouterr().err


def test_labels_in_effect_are_written_where_the_episodes_carry_them(
    sessions: sessionmaker[Session], tmp_path: Path
) -> None:
    with sessions.begin() as db:
        (batch,) = list(data.iter_episode_batches(db, data.DemoFilter(game_id="game-1"), batch=1000))
    labelled = [replace(e, labels=EpisodeLabels(excluded=True, quality="poor", reason="hovers")) for e in batch[:2]]
    write_parquet(tmp_path / "ds", [labelled + batch[2:]], filter_used={})
    episodes = pq.read_table(tmp_path / "ds" / "meta" / "episodes").to_pydict()
    assert episodes["label_excluded"] == [True, True] + [None] * (len(batch) - 2)
    assert episodes["label_quality"][:3] == ["poor", "poor", None]
    assert episodes["label_reason"][:3] == ["hovers", "hovers", None]
