"""Demonstrations as a Minari dataset of ``demoshape/FlappyBeacon-v0`` episodes, and back (replayed first).

The unit is the game: every game with at least one demonstration the filter selects is one Minari episode,
replayed from tick 0 (``seed`` = the game seed, so ``recover_environment`` then ``reset(seed=...)`` and the
episode's actions give its observations again), ``T + 1`` observations for ``T`` ticks. Its tube-to-tube
stretches (the stored demonstrations) are named in the episode's metadata as parallel arrays (``stretch_*``),
with ``stretch_selected`` marking those the filter matched. The dataset's env spec carries the physics, so one
dataset holds games of one physics. Layout and metadata: docs/gymnasium-minari.md.
"""

from __future__ import annotations

import copy
import functools
import json
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import minari
import numpy as np
from minari.data_collector.episode_buffer import EpisodeBuffer
from minari.dataset.minari_dataset import parse_dataset_id
from minari.dataset.minari_storage import MinariStorage
from minari.namespace import NAMESPACE_METADATA_FILENAME
from sqlalchemy.orm import Session

from demoshape.core.analysis import source_agent_space
from demoshape.core.demos_format import Demonstration, from_episode
from demoshape.core.flappy import Game, Physics, replay_from, start_state
from demoshape.core.replay_check import compare_with_replay
from demoshape.envs import FLAPPY_BEACON_ID
from demoshape.envs.flappy_beacon import OBSERVATION_FIELDS, FlappyBeaconEnv, Rollout, rollout_of
from demoshape.storage import data

DEFAULT_DATASET_ID = "demoshape/FlappyBeacon/demonstrations-v0"
AUTHOR = "demoshape"
BATCH = 200
"""Episodes handed to Minari's storage per call (each call rewrites the metadata file once)."""
RANDOM_EPISODES = 100
"""Games of the uniformly random policy averaged for ``ref_min_score`` (seeds 0..99)."""


class DatasetError(ValueError):
    """An export or import that cannot be done; ``details`` go into the API's error body."""

    def __init__(self, message: str, **details: Any) -> None:
        self.details = details
        super().__init__(message)


@dataclass(frozen=True)
class Exported:
    """What an export wrote."""

    path: Path
    """The dataset's folder (``<root>/<dataset_id>``; Minari's own files are in its ``data/``)."""
    games: int
    steps: int
    demonstrations: int


def _selected_games(db: Session, f: data.DemoFilter) -> dict[str, set[int]]:
    """Game id -> indices of its selected demonstrations, in the export's order (oldest first)."""
    games: dict[str, set[int]] = {}
    for eid in data.episode_ids_matching(db, f):
        parts = data.split_episode_id(eid)
        if parts is not None:
            games.setdefault(parts[0], set()).add(parts[1])
    return games


@dataclass(frozen=True)
class _Game:
    game_id: str
    player: str
    source: str
    status: str
    seed: int
    physics: Physics
    replayed: Game
    stored: list[Demonstration]
    selected: set[int]
    verified: bool


def _load(db: Session, game_id: str, selected: set[int]) -> _Game:
    g = data.get_game(db, game_id)
    if g is None:  # deleted between the two reads
        raise DatasetError(f"game {game_id!r} is gone", game_id=game_id)
    stored = [data.to_demonstration(e, g, g.player.name) for e in g.episodes]
    indices = [d.episode_index for d in stored]
    if indices != list(range(len(indices))):
        raise DatasetError(
            f"game {game_id!r} is stored from episode {indices[0]} on only (an import of part of a game): it cannot "
            "be replayed from its seed as one environment episode; leave it out with the filter",
            game_id=game_id,
        )
    physics = Physics.from_dict(g.physics)
    replayed = replay_from(g.seed, physics, start_state(physics), 0, list(g.flap_ticks), g.n_ticks)
    verified = compare_with_replay(g.id, stored, replayed) is None
    return _Game(g.id, g.player.name, g.source, g.status, g.seed, physics, replayed, stored, selected, verified)


def _metadata(game: _Game, rollout: Rollout) -> dict[str, Any]:
    stored = {d.episode_index: d for d in game.stored}
    starts = [int(d.arrays["t"][0]) for d in game.stored]
    return {
        "game_id": game.game_id,
        "player": game.player,
        "source": game.source,
        "status": game.status,
        "verified": game.verified,
        "tubes_passed": int(rollout.rewards.sum()),
        "stretch_index": np.asarray(sorted(stored), dtype=np.int64),
        "stretch_start": np.asarray(starts, dtype=np.int64),
        "stretch_length": np.asarray([stored[i].length for i in sorted(stored)], dtype=np.int64),
        "success": np.asarray([stored[i].success for i in sorted(stored)], dtype=bool),
        "stretch_complete": np.asarray([stored[i].complete for i in sorted(stored)], dtype=bool),
        "stretch_selected": np.asarray([i in game.selected for i in sorted(stored)], dtype=bool),
    }


def env_spec(physics: Physics, beacon_seed: int = 0) -> gym.envs.registration.EnvSpec:
    """The registered FlappyBeacon spec with these physics and beacons as its kwargs (what recovery makes)."""
    spec = copy.deepcopy(gym.spec(FLAPPY_BEACON_ID))
    spec.kwargs = {"physics": physics.to_dict(), "beacon_seed": beacon_seed}
    return spec


@functools.lru_cache(maxsize=16)
def reference_scores(physics: Physics, beacon_seed: int = 0) -> tuple[float, float]:
    """``ref_min_score``: the mean return (tubes passed) of a policy flapping at random with p = 1/2 over seeds
    0..99; ``ref_max_score``: the tubes whose right edge lies within the episode cap, what a perfect player passes."""
    env = FlappyBeaconEnv(physics.to_dict(), beacon_seed)
    rng = np.random.default_rng(0)
    cap = gym.spec(FLAPPY_BEACON_ID).max_episode_steps or 0
    total = 0.0
    for seed in range(RANDOM_EPISODES):
        env.reset(seed=seed)
        for _ in range(cap):
            _, reward, terminated, _, _ = env.step(int(rng.integers(2)))
            total += float(reward)
            if terminated:
                break
    best = (cap - physics.first_tube) // physics.tube_spacing + 1 if cap >= physics.first_tube else 0
    return total / RANDOM_EPISODES, float(best)


def export_minari(
    db: Session,
    f: data.DemoFilter,
    root: Path,
    dataset_id: str = DEFAULT_DATASET_ID,
    description: str | None = None,
    beacon_seed: int = 0,
) -> Exported:
    """Write the games of the selected demonstrations as a Minari dataset under ``root`` (as its datasets path)."""
    selection = _selected_games(db, f)
    if not selection:
        raise DatasetError("the filter matches no demonstration: nothing to export")
    _namespaces(root, dataset_id)
    path = root / dataset_id
    if (path / "data").exists():
        raise DatasetError(f"a dataset already exists at {path}")
    first = _load(db, next(iter(selection)), set())
    physics = first.physics
    spec = env_spec(physics, beacon_seed)
    agent_space = source_agent_space(physics, beacon_seed)
    env = FlappyBeaconEnv(physics.to_dict(), beacon_seed)
    (path / "data").mkdir(parents=True)
    storage = MinariStorage.new(
        path / "data", observation_space=env.observation_space, action_space=env.action_space, env_spec=spec
    )
    low, high = reference_scores(physics, beacon_seed)
    games = steps = demos = 0
    batch: list[EpisodeBuffer] = []
    metadatas: list[dict[str, Any]] = []
    for game_id, selected in selection.items():
        game = _load(db, game_id, selected)
        if game.physics != physics:
            raise DatasetError(
                f"game {game_id!r} has other physics than game {first.game_id!r}: one dataset holds one "
                "environment; export each physics with its own filter",
                game_id=game_id,
            )
        rollout = rollout_of(game.replayed, agent_space)
        if rollout.steps == 0:
            continue  # a game that never ticked has no transition to give
        batch.append(
            EpisodeBuffer(
                seed=game.seed,
                observations=rollout.observations,
                actions=rollout.actions,
                rewards=list(rollout.rewards),
                terminations=[False] * (rollout.steps - 1) + [rollout.terminated],
                truncations=[False] * (rollout.steps - 1) + [not rollout.terminated],
            )
        )
        metadatas.append(_metadata(game, rollout))
        games, steps, demos = games + 1, steps + rollout.steps, demos + len(selected)
        if len(batch) >= BATCH:
            _flush(storage, batch, metadatas, games)
    _flush(storage, batch, metadatas, games)
    storage.update_metadata(
        {
            "dataset_id": dataset_id,
            "author": {AUTHOR},
            "algorithm_name": "people and the scripted demonstrator playing in the browser, recorded by demoshape",
            "description": description
            or (
                "Flappy Bird games recorded by demoshape, one episode per game from its seed; each episode's "
                "metadata names its tube-to-tube demonstrations (stretch_*), its player, source and whether its "
                "stored states replay bit for bit (verified)."
            ),
            "ref_min_score": low,
            "ref_max_score": high,
            "num_episodes_average_score": RANDOM_EPISODES,
            "requirements": ["demoshape[gym]"],
            "minari_version": minari.__version__,
        }
    )
    return Exported(path=path, games=games, steps=steps, demonstrations=demos)


def _flush(storage: MinariStorage, batch: list[EpisodeBuffer], metadatas: list[dict[str, Any]], games: int) -> None:
    if not batch:
        return
    storage.update_episodes(batch)
    storage.update_episode_metadata(metadatas, range(games - len(batch), games))
    batch.clear()
    metadatas.clear()


def data_path(path: Path) -> Path:
    """The folder holding Minari's ``metadata.json``: ``path`` itself or its ``data/``."""
    return path if (path / "metadata.json").exists() else path / "data"


def read_minari(path: Path) -> list[Demonstration]:
    """The demonstrations of a Minari dataset written by :func:`export_minari`, each game replayed and compared
    with the dataset (observations, rewards, ends, stretch flags) first; the first difference raises."""
    where = data_path(path)
    if not (where / "metadata.json").exists():
        raise DatasetError(f"no Minari dataset at {path} (no metadata.json in it or in its data/)")
    try:
        dataset = minari.MinariDataset(where)
    except (ValueError, KeyError, OSError, AssertionError) as exc:
        raise DatasetError(f"{path} is not a Minari dataset this Minari can read ({exc})") from None
    spec = dataset.env_spec
    if spec is None or spec.id != FLAPPY_BEACON_ID:
        raise DatasetError(
            f"the dataset is of environment {getattr(spec, 'id', None)!r}, not {FLAPPY_BEACON_ID!r}: refused",
            field="env_spec",
        )
    try:
        physics = Physics.from_dict(dict(spec.kwargs.get("physics") or {}))
        beacon_seed = int(spec.kwargs.get("beacon_seed", 0))
    except (TypeError, ValueError) as exc:
        raise DatasetError(f"the dataset's env spec has unusable kwargs ({exc})", field="env_spec") from None
    agent_space = source_agent_space(physics, beacon_seed)
    metas = list(dataset.storage.get_episode_metadata(range(dataset.total_episodes)))
    out: list[Demonstration] = []
    for episode, meta in zip(_episodes(dataset), metas, strict=True):
        out += _episode_demonstrations(episode, meta, physics, agent_space)
    return out


def _episodes(dataset: minari.MinariDataset) -> Iterator[Any]:
    yield from dataset.iterate_episodes()


def _refuse(i: int, game_id: str, step: int | None, field: str, stored: Any, replayed: Any) -> DatasetError:
    at = f", step {step}" if step is not None else ""
    return DatasetError(
        f"Minari episode {i} (game {game_id!r}){at}, field {field!r}: the dataset has {stored!r}, but replaying the "
        f"game from its seed and actions gives {replayed!r}",
        episode=i,
        game_id=game_id,
        step=step,
        field=field,
    )


def _episode_demonstrations(
    episode: Any, meta: dict[str, Any], physics: Physics, agent_space: Any
) -> list[Demonstration]:
    i = int(episode.id)
    try:
        game_id, player, source = str(meta["game_id"]), str(meta["player"]), str(meta["source"])
        seed = int(meta["seed"])
        indices = [int(x) for x in np.atleast_1d(meta["stretch_index"])]
        success = [bool(x) for x in np.atleast_1d(meta["success"])]
        complete = [bool(x) for x in np.atleast_1d(meta["stretch_complete"])]
    except (KeyError, TypeError, ValueError) as exc:
        raise DatasetError(f"Minari episode {i}: metadata without {exc} (not a demoshape export)", episode=i) from None
    actions = np.asarray(episode.actions)
    if actions.ndim != 1 or not np.isin(actions, (0, 1)).all():
        raise _refuse(i, game_id, None, "actions", "actions other than 0 and 1", "0 or 1 per step")
    flaps = [int(t) for t in np.flatnonzero(actions == 1)]
    game = replay_from(seed, physics, start_state(physics), 0, flaps, len(actions))  # never raises
    rollout = rollout_of(game, agent_space)
    observations = np.asarray(episode.observations)
    if observations.shape != rollout.observations.shape:
        n = min(len(observations), len(rollout.observations))
        raise _refuse(i, game_id, n, "observations", f"{len(observations)} of them", len(rollout.observations))
    bad = np.argwhere(observations != rollout.observations)
    if bad.size:
        step, col = (int(v) for v in bad[0])
        name = OBSERVATION_FIELDS[col]
        raise _refuse(i, game_id, step, name, float(observations[step, col]), float(rollout.observations[step, col]))
    ends = np.zeros(len(actions), dtype=bool)
    ends[-1] = True
    for name, stored, replayed in (
        ("rewards", np.asarray(episode.rewards, dtype=float), rollout.rewards),
        ("terminations", np.asarray(episode.terminations, dtype=bool), ends & rollout.terminated),
        ("truncations", np.asarray(episode.truncations, dtype=bool), ends & (not rollout.terminated)),
    ):
        differs = np.flatnonzero(stored != replayed)
        if differs.size:
            s = int(differs[0])
            raise _refuse(i, game_id, s, name, stored[s].item(), replayed[s].item())
    stretches = {e.index: e for e in game.episodes}
    out: list[Demonstration] = []
    for k, ok, whole in zip(indices, success, complete, strict=True):
        e = stretches.get(k)
        if e is None:
            raise _refuse(i, game_id, None, "stretch_index", k, f"stretches 0..{len(game.episodes) - 1}")
        for name, value in (("success", ok), ("stretch_complete", whole)):
            theirs = e.success if name == "success" else e.complete
            if value != theirs:
                raise _refuse(i, game_id, None, f"{name}[{k}]", value, theirs)
        out.append(from_episode(e, seed, physics, game_id, player, source))
    return out


def zip_dataset(root: Path, out: Path) -> Path:
    """Everything under ``root`` (a datasets path holding one export) as ``out``.zip, for a download: unzipped
    into ``MINARI_DATASETS_PATH`` it is a local dataset that ``minari.load_dataset`` finds."""
    return Path(shutil.make_archive(str(out), "zip", root_dir=root))


def _namespaces(root: Path, dataset_id: str) -> None:
    """Minari's namespace files for every namespace level of the id (what ``create_namespace`` writes)."""
    try:
        namespace = parse_dataset_id(dataset_id)[0]
    except ValueError as exc:
        raise DatasetError(str(exc), field="dataset_id") from None
    parts = namespace.split("/") if namespace else []
    for level in range(1, len(parts) + 1):
        folder = root.joinpath(*parts[:level])
        folder.mkdir(parents=True, exist_ok=True)
        meta = folder / NAMESPACE_METADATA_FILENAME
        if not meta.exists():
            meta.write_text(json.dumps({"description": "demonstrations recorded by demoshape"}))


def dataset_summary(path: Path) -> dict[str, Any]:
    """Episodes, steps and size of a written dataset (for the CLI's report)."""
    meta = json.loads((data_path(path) / "metadata.json").read_text())
    return {"episodes": meta["total_episodes"], "steps": meta["total_steps"], "size_mb": meta.get("dataset_size")}
