"""Minari: stored games -> ``demoshape export --format minari`` -> ``minari.load_dataset`` -> ``recover_environment``
-> each episode's actions from its seed give its observations again; and ``demoshape import`` of the dataset into
a fresh database gives the same episodes. Tampered datasets and datasets of other environments are refused whole."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import h5py
import minari
import numpy as np
import pytest
from minari.data_collector.episode_buffer import EpisodeBuffer
from minari.dataset.minari_storage import MinariStorage

from demoshape.cli import main
from demoshape.core.demonstrator import play
from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.datasets.minari_format import DEFAULT_DATASET_ID
from demoshape.storage import data
from tests.support.recorded import record_game, sqlite_sessions

GAMES = {  # crashed games, and one cut at its tick cap (its last stretch incomplete)
    "game-ann": (play(41, 42, max_ticks=3000), "ann", "human"),
    "game-bob": (play(43, 44, max_ticks=3000), "bob", "bot"),
    "game-cut": (play(45, 46, max_ticks=300), "cat", "human"),
}


def stored_episodes(db_file: Path) -> dict[tuple[str, int], dict[str, Any]]:
    """Every stored episode by (game, index): arrays, flags, player, source, seed, physics."""
    sessions = sqlite_sessions(str(db_file))
    with sessions.begin() as db:
        return {
            (d.game_id, d.episode_index): {
                **{n: d.arrays[n].tolist() for n in TRAJECTORY_FIELDS},
                "flags": (d.success, d.complete),
                "who": (d.player, d.source, d.seed, d.physics),
            }
            for d in data.iter_demonstrations(db, data.DemoFilter())
        }


@pytest.fixture(scope="module")
def source_db(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("source") / "demoshape.sqlite3"
    sessions = sqlite_sessions(str(path))
    for game_id, (game, player, source) in GAMES.items():
        record_game(sessions, game_id, game, player, source)
    return path


@pytest.fixture(scope="module")
def exported(source_db: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("datasets")
    assert main(["export", "--format", "minari", "--out", str(root), "--database", f"sqlite:///{source_db}"]) == 0
    return root


def test_load_recover_and_replay_give_the_same_observations(exported: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(exported))
    dataset = minari.load_dataset(DEFAULT_DATASET_ID)
    assert dataset.total_episodes == len(GAMES)
    meta = dataset.storage.metadata
    assert meta["author"] == {"demoshape"} and "Flappy Bird" in meta["description"]
    assert meta["ref_min_score"] == 0.0 and meta["ref_max_score"] == 675.0
    env = dataset.recover_environment()
    assert env.spec is not None and env.spec.id == "demoshape/FlappyBeacon-v0"
    episodes = list(dataset.iterate_episodes())
    metas = list(dataset.storage.get_episode_metadata(range(dataset.total_episodes)))
    for episode, m in zip(episodes, metas, strict=True):
        game, player, source = GAMES[m["game_id"]]
        assert (m["seed"], m["player"], m["source"], bool(m["verified"])) == (game.seed, player, source, True)
        assert list(m["success"]) == [e.success for e in game.episodes]
        assert len(episode.observations) == len(episode.actions) + 1 == game.state.t + 1
        obs, _ = env.reset(seed=int(m["seed"]))
        seen, rewards, ends = [obs], [], []
        for a in episode.actions:
            obs, reward, terminated, truncated, _ = env.step(a)
            seen.append(obs)
            rewards.append(reward)
            ends.append((terminated, truncated))
        assert np.array_equal(np.asarray(seen), episode.observations)  # bit for bit
        assert rewards == list(episode.rewards)
        recorded = [(bool(a), bool(b)) for a, b in zip(episode.terminations, episode.truncations, strict=True)]
        assert ends[:-1] == recorded[:-1] == [(False, False)] * (len(ends) - 1)
        crashed = game.episodes[-1].complete
        assert recorded[-1] == ((True, False) if crashed else (False, True))  # a cut recording ends truncated
        assert ends[-1] == ((True, False) if crashed else (False, False))  # where the env itself would go on


def test_recover_environment_works_in_an_interpreter_that_never_imported_demoshape(exported: Path) -> None:
    code = (
        "import sys, minari\n"
        "assert 'demoshape' not in sys.modules\n"
        f"dataset = minari.load_dataset({DEFAULT_DATASET_ID!r})\n"
        "env = dataset.recover_environment()\n"
        "episode = dataset[0]\n"
        "seed = next(iter(dataset.storage.get_episode_metadata([0])))['seed']\n"
        "obs, _ = env.reset(seed=int(seed))\n"
        "print(env.spec.id, bool((obs == episode.observations[0]).all()))\n"
    )
    env = {"MINARI_DATASETS_PATH": str(exported), "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["demoshape/FlappyBeacon-v0", "True"]


def test_import_of_the_dataset_gives_the_same_episodes(exported: Path, source_db: Path, tmp_path: Path) -> None:
    fresh = tmp_path / "fresh.sqlite3"
    folder = exported / DEFAULT_DATASET_ID
    assert main(["import", "--format", "minari", str(folder), "--database", f"sqlite:///{fresh}"]) == 0
    assert stored_episodes(fresh) == stored_episodes(source_db)


def _copy(exported: Path, tmp_path: Path) -> Path:
    folder = tmp_path / "copy"
    shutil.copytree(exported / DEFAULT_DATASET_ID, folder)
    return folder


def test_a_tampered_observation_is_refused_whole_naming_episode_step_and_field(
    exported: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = _copy(exported, tmp_path)
    with h5py.File(folder / "data" / "main_data.hdf5", "a") as f:
        obs = f["episode_1/observations"]
        obs[40, 1] += 1e-9  # dy of step 40 of the second episode
    fresh = tmp_path / "fresh.sqlite3"
    assert main(["import", "--format", "minari", str(folder), "--database", f"sqlite:///{fresh}"]) == 2
    err = capsys.readouterr().err
    assert "Minari episode 1 (game 'game-bob'), step 40, field 'dy'" in err
    assert stored_episodes(fresh) == {}  # not even episode 0, which replays


def test_a_flipped_action_or_a_relabelled_stretch_is_refused(
    exported: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = _copy(exported, tmp_path)
    with h5py.File(folder / "data" / "main_data.hdf5", "a") as f:
        actions = f["episode_0/actions"]
        actions[10] = 1 - actions[10]
    fresh = tmp_path / "fresh.sqlite3"
    assert main(["import", "--format", "minari", str(folder), "--database", f"sqlite:///{fresh}"]) == 2
    assert "Minari episode 0 (game 'game-ann'), step 11" in capsys.readouterr().err
    folder = tmp_path / "again"
    shutil.copytree(exported / DEFAULT_DATASET_ID, folder)
    with h5py.File(folder / "data" / "main_data.hdf5", "a") as f:
        labels = f["episode_2"].attrs["success"].copy()
        labels[-1] = True  # the cut stretch "succeeded"
        f["episode_2"].attrs["success"] = labels
    assert main(["import", "--format", "minari", str(folder), "--database", f"sqlite:///{fresh}"]) == 2
    assert "Minari episode 2 (game 'game-cut'), field 'success[" in capsys.readouterr().err
    assert stored_episodes(fresh) == {}


def test_a_dataset_of_another_environment_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import gymnasium as gym

    env = gym.make("CartPole-v1")
    folder = tmp_path / "cartpole" / "data"
    folder.mkdir(parents=True)
    storage = MinariStorage.new(folder, env_spec=env.spec)
    obs, _ = env.reset(seed=0)
    observations, actions = [obs], []
    for _ in range(5):
        obs, *_ = env.step(0)
        observations.append(obs)
        actions.append(0)
    storage.update_episodes(
        [
            EpisodeBuffer(
                seed=0,
                observations=np.asarray(observations),
                actions=np.asarray(actions),
                rewards=[1.0] * 5,
                terminations=[False] * 5,
                truncations=[False] * 4 + [True],
            )
        ]
    )
    storage.update_metadata({"dataset_id": "cartpole/test-v0", "minari_version": minari.__version__})
    fresh = tmp_path / "fresh.sqlite3"
    assert main(["import", "--format", "minari", str(folder.parent), "--database", f"sqlite:///{fresh}"]) == 2
    assert "of environment 'CartPole-v1', not 'demoshape/FlappyBeacon-v0': refused" in capsys.readouterr().err
