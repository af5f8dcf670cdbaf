"""``GET /api/demonstrations/export.parquet`` in this process: the zipped Parquet dataset, researcher only."""

from __future__ import annotations

import io
import json
import sys
import zipfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import dumps, from_game
from demoshape.core.flappy import TRAJECTORY_FIELDS
from tests.api.conftest import AUTH, TestClient, error, open_client

ANN = from_game(play(21, 22, max_ticks=2000), "game-ann", "ann", "human")
BOB = from_game(play(23, 24, max_ticks=2000), "game-bob", "bob", "bot")
URL = "/api/demonstrations/export.parquet"


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with open_client(tmp_path_factory.mktemp("parquet")) as c:
        r = c.post("/api/demonstrations/import", content=dumps(ANN + BOB), headers=AUTH)
        assert r.status_code == 201, r.text
        yield c


def test_the_download_is_the_dataset_of_the_filtered_episodes(client: TestClient, tmp_path: Path) -> None:
    r = client.get(URL, params={"player": "bob"}, headers=AUTH)
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "application/zip"
    assert 'filename="demonstrations-parquet.zip"' in r.headers["content-disposition"]
    with zipfile.ZipFile(io.BytesIO(r.content)) as z:
        names = set(z.namelist())
        z.extractall(tmp_path)
    root = tmp_path / "demonstrations"
    assert {
        "demonstrations/meta/info.json",
        "demonstrations/meta/stats.json",
        "demonstrations/meta/episodes/chunk-000/file-000.parquet",
        "demonstrations/data/chunk-000/file-000.parquet",
    } == names
    info = json.loads((root / "meta/info.json").read_text())
    assert (info["total_episodes"], info["filter"]) == (len(BOB), {"player": "bob"})
    episodes = pq.read_table(root / "meta/episodes").to_pydict()
    rows = pq.read_table(root / "data").to_pydict()
    assert episodes["episode_id"] == [d.episode_id for d in BOB]
    for k, d in enumerate(BOB):
        lo, hi = episodes["dataset_from_index"][k], episodes["dataset_to_index"][k]
        for name in TRAJECTORY_FIELDS:
            assert np.array_equal(rows[name][lo:hi], d.arrays[name])


def test_the_download_needs_the_researcher_token(client: TestClient) -> None:
    assert client.get(URL).status_code == 401
    assert client.get(URL, headers={"Authorization": "Bearer wrong"}).status_code == 403


def test_an_empty_selection_is_404_and_a_bad_filter_422(client: TestClient) -> None:
    r = client.get(URL, params={"player": "nobody"}, headers=AUTH)
    assert (r.status_code, r.json()) == (
        404,
        error("no_demonstrations", "the filter matches no demonstration: nothing to export"),
    )
    assert client.get(URL, params={"min_length": "-1"}, headers=AUTH).status_code == 422
    assert client.get(URL, params={"colour": "red"}, headers=AUTH).status_code == 422


def test_without_pyarrow_the_download_says_how_to_get_it(client: TestClient, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # what Python does for a package that is not installed
    r = client.get(URL, headers=AUTH)
    assert r.status_code == 501
    assert r.json() == error(
        "extra_missing", "the Parquet export needs the parquet extra (pip install 'demoshape[parquet]')"
    )
