"""``demoshape export`` / ``import`` in JSON Lines and npz, and the REST side: every import replays first and a
refusal stores nothing; exports of nothing, unknown formats and the Minari download."""

from __future__ import annotations

import dataclasses
import io
import subprocess
import sys
import zipfile
from pathlib import Path

import minari
import numpy as np
import pytest

from demoshape.cli import main
from demoshape.core.demonstrator import play
from demoshape.core.demos_format import Demonstration, dumps, from_game, read, write
from demoshape.core.flappy import Physics
from demoshape.datasets.minari_format import DEFAULT_DATASET_ID
from tests.api.conftest import AUTH, open_client
from tests.datasets.test_minari_round_trip import stored_episodes
from tests.support.recorded import record_game, sqlite_sessions

ANN = from_game(play(51, 52, max_ticks=3000), "game-ann", "ann", "human")
BOB = from_game(play(53, 54, max_ticks=3000), "game-bob", "bob", "bot")


def _hover(demos: list[Demonstration], k: int) -> list[Demonstration]:
    """Stretch ``k`` as a bird hovering at its first height, labelled successful."""
    d = demos[k]
    arrays = {**d.arrays, "y": np.full(d.length, d.arrays["y"][0]), "v": np.zeros(d.length)}
    arrays["flap"] = np.zeros(d.length, dtype=np.int64)
    return [*demos[:k], dataclasses.replace(d, arrays=arrays, success=True), *demos[k + 1 :]]


@pytest.mark.parametrize("fmt", ["jsonl", "npz"])
def test_export_then_import_round_trips(fmt: str, tmp_path: Path) -> None:
    src = tmp_path / "src.sqlite3"
    sessions = sqlite_sessions(str(src))
    record_game(sessions, "game-ann", play(51, 52, max_ticks=3000))
    out, dst = tmp_path / f"demos.{fmt}", tmp_path / "dst.sqlite3"
    assert main(["export", "--format", fmt, "--out", str(out), "--database", f"sqlite:///{src}"]) == 0
    assert main(["import", "--format", fmt, str(out), "--database", f"sqlite:///{dst}"]) == 0
    assert stored_episodes(dst) == stored_episodes(src)


@pytest.mark.parametrize("fmt", ["jsonl", "npz"])
def test_an_import_with_one_game_that_does_not_replay_stores_nothing(
    fmt: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    good = tmp_path / "good.jsonl"
    write(
        str(good), ANN + _hover(BOB, 2)
    )  # ann replays; bob hovers from the passing of tube 1 on: v at step 0 is not the replayed one
    path = good
    if fmt == "npz":
        from demoshape.datasets.npz_format import to_npz

        path = tmp_path / "demos.npz"
        path.write_bytes(to_npz(read(str(good))))
    db = tmp_path / "dst.sqlite3"
    assert main(["import", "--format", fmt, str(path), "--database", f"sqlite:///{db}"]) == 2
    err = capsys.readouterr().err
    assert "refused, nothing stored: game 'game-bob', episode 2, step 0, field 'v'" in err
    assert stored_episodes(db) == {}


def test_a_wrong_seed_or_gravity_is_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    db = tmp_path / "dst.sqlite3"
    for demos, where in (
        ([dataclasses.replace(d, seed=d.seed + 1) for d in ANN], "episode 0, step 0, field 'dy'"),
        (
            [dataclasses.replace(d, physics=Physics(gravity=-0.2)) for d in ANN],
            "episode 0, step 2, field 'v'",
        ),  # this player flaps on tick 0
    ):
        path = tmp_path / "bad.jsonl"
        write(str(path), demos)
        assert main(["import", "--format", "jsonl", str(path), "--database", f"sqlite:///{db}"]) == 2
        assert where in capsys.readouterr().err
    assert stored_episodes(db) == {}


def test_exports_of_nothing_and_unknown_formats_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    url = f"sqlite:///{tmp_path / 'empty.sqlite3'}"
    for fmt in ("jsonl", "npz", "minari"):
        assert main(["export", "--format", fmt, "--out", str(tmp_path / "x"), "--database", url]) == 2
        assert "the filter matches no demonstration" in capsys.readouterr().err
    assert main(["export", "--format", "csv", "--out", str(tmp_path / "x"), "--database", url]) == 2
    assert "unknown format 'csv'; expected one of jsonl, npz, minari, parquet" in capsys.readouterr().err
    assert main(["import", "--format", "npz", str(tmp_path / "nothing.npz"), "--database", url]) == 2
    assert "no such file" in capsys.readouterr().err


def test_the_api_import_refuses_a_physics_breaking_trajectory_whole(tmp_path: Path) -> None:
    with open_client(tmp_path) as c:
        r = c.post("/api/demonstrations/import", content=dumps(ANN + _hover(BOB, 2)), headers=AUTH)
        assert r.status_code == 422, r.text
        body = r.json()["error"]
        assert body["code"] == "does_not_replay"
        assert (body["game_id"], body["episode_index"], body["step"], body["field"]) == ("game-bob", 2, 0, "v")
        assert c.get("/api/demonstrations", headers=AUTH).json()["total"] == 0  # not even ann's game
        assert c.get("/api/demonstrations/export.jsonl", headers=AUTH).status_code == 404
        r = c.get("/api/demonstrations/export.minari", headers=AUTH)
        assert (r.status_code, r.json()["error"]["code"]) == (404, "no_demonstrations")


def test_the_minari_download_is_a_dataset_that_loads(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    sessions = sqlite_sessions(str(tmp_path / "demoshape.sqlite3"))
    record_game(sessions, "game-ann", play(51, 52, max_ticks=3000), "ann", "human")
    record_game(sessions, "game-bob", play(53, 54, max_ticks=3000), "bob", "bot")
    with open_client(tmp_path) as c:
        assert c.get("/api/demonstrations/export.minari").status_code == 401
        r = c.get("/api/demonstrations/export.minari", params={"player": "bob"}, headers=AUTH)
        assert r.status_code == 200, r.text
        assert r.headers["content-type"] == "application/zip"
        bad = c.get("/api/demonstrations/export.minari", params={"dataset_id": "../x"}, headers=AUTH)
        assert bad.status_code == 422
    root = tmp_path / "datasets"
    zipfile.ZipFile(io.BytesIO(r.content)).extractall(root)
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    dataset = minari.load_dataset(DEFAULT_DATASET_ID)
    meta = next(iter(dataset.storage.get_episode_metadata([0])))
    assert (dataset.total_episodes, meta["game_id"], meta["player"]) == (1, "game-bob", "bob")


def test_without_the_gym_extra_the_download_is_a_documented_501(tmp_path: Path) -> None:
    code = f"""
import sys
sys.modules["minari"] = sys.modules["gymnasium"] = None  # as without the gym extra: importing raises ImportError
sys.path.insert(0, {str(Path(__file__).resolve().parents[2])!r})
from demoshape.core.demonstrator import play
from tests.api.conftest import AUTH, open_client
from tests.support.recorded import record_game, sqlite_sessions
record_game(sqlite_sessions({str(tmp_path / "demoshape.sqlite3")!r}), "g", play(51, 52, max_ticks=600))
with open_client(__import__("pathlib").Path({str(tmp_path)!r})) as c:
    r = c.get("/api/demonstrations/export.minari", headers=AUTH)
    print(r.status_code, r.json()["error"]["code"])
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["501", "extra_missing"]
