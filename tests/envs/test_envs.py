"""The Gymnasium environments: Gymnasium's own checker, determinism, the stored games they reproduce, and a
tabular learner written against the Gymnasium API that finds the BFS optimum of the kernel's task."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any, cast

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape.core.configs import LearningSettings
from demoshape.core.demonstrator import play
from demoshape.core.maze import load, parse
from demoshape.envs import FLAPPY_BEACON_ID, GRID_MAZE_ID
from demoshape.envs.flappy_beacon import FlappyBeaconEnv
from demoshape.envs.grid_maze import GridMazeEnv
from demoshape.server.settings import Settings
from demoshape.storage import data
from demoshape.storage.models import GameRecord
from tests.support.recorded import record_game, sqlite_sessions

SMALL = """\
S...C
.W..C
.W...
...WG
"""


@pytest.mark.parametrize(
    ("env_id", "kwargs"),
    [(GRID_MAZE_ID, {}), (GRID_MAZE_ID, {"readings": True, "layout": "rooms"}), (FLAPPY_BEACON_ID, {})],
)
def test_gymnasiums_checker_passes_without_a_warning(env_id: str, kwargs: dict[str, Any]) -> None:
    env = gym.make(env_id, **kwargs)  # pytest turns every warning into an error (pyproject's filterwarnings)
    check_env(env.unwrapped)


def test_the_ids_make_in_a_fresh_interpreter_that_never_imported_demoshape() -> None:
    code = (
        "import sys, gymnasium as gym\n"
        "assert 'demoshape' not in sys.modules\n"
        "env = gym.make('demoshape.envs:demoshape/GridMaze-v0', layout='cliff-walk')\n"
        "obs, _ = env.reset(seed=0)\n"
        "flappy = gym.make('demoshape/FlappyBeacon-v0')\n"
        "print(type(env.unwrapped).__name__, obs, flappy.spec.max_episode_steps, env.spec.max_episode_steps)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    cliff = load("cliff-walk")
    assert out.stdout.split() == ["GridMazeEnv", str(cliff.index(cliff.start)), "54000", "5000000"]


def test_the_registered_caps_are_the_studys_and_the_servers() -> None:
    assert gym.spec(GRID_MAZE_ID).max_episode_steps == LearningSettings().max_steps
    assert gym.spec(FLAPPY_BEACON_ID).max_episode_steps == Settings().max_game_ticks


def _rollout(env: gym.Env[Any, Any], seed: int, actions: list[int]) -> list[Any]:
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, _, terminated, truncated, _ = env.step(a)
        out.append(obs)
        if terminated or truncated:
            break
    return out


@pytest.mark.parametrize("env_id", [GRID_MAZE_ID, FLAPPY_BEACON_ID])
def test_the_same_seed_and_actions_give_the_same_observations(env_id: str) -> None:
    actions = [int(a) for a in np.random.default_rng(3).integers(0, 2, 400)]
    a = _rollout(gym.make(env_id), 12345, actions)
    b = _rollout(gym.make(env_id), 12345, actions)
    assert len(a) == len(b) > 1
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    if env_id == FLAPPY_BEACON_ID:  # and another seed is another tube course
        c = _rollout(gym.make(env_id), 12346, actions)
        assert not all(np.array_equal(x, y) for x, y in zip(a, c, strict=False))


def test_reset_without_a_seed_draws_game_seeds_from_the_seeded_generator() -> None:
    env, twin = FlappyBeaconEnv(), FlappyBeaconEnv()
    env.reset(seed=7)
    twin.reset(seed=7)
    assert [env.reset()[1]["game_seed"] for _ in range(3)] == [twin.reset()[1]["game_seed"] for _ in range(3)]


def test_a_rollout_of_a_stored_games_seed_and_flaps_gives_its_stored_states(tmp_path: Path) -> None:
    sessions = sqlite_sessions(str(tmp_path / "demoshape.sqlite3"))
    game = play(31, 32, max_ticks=3000)
    record_game(sessions, "game-stored", game)
    with sessions.begin() as db:
        g = db.get(GameRecord, "game-stored")
        assert g is not None
        seed, flaps, n_ticks = g.seed, set(g.flap_ticks), g.n_ticks
        stored = [data.arrays_of(e) for e in g.episodes]
        successes = sum(e.success for e in g.episodes)
    # the state at each tick: the passing state ends one stretch and starts the next; the env is in the next
    want: dict[int, tuple[float, ...]] = {}
    for e in stored:
        for t, x, y, dx, dy, v in zip(e["t"], e["x"], e["y"], e["dx"], e["dy"], e["v"], strict=True):
            want[int(t)] = (x, y, dx, dy, v)
    env = FlappyBeaconEnv()

    def seen(obs: np.ndarray) -> tuple[float, ...]:
        assert env.game is not None
        return (env.game.state.x, env.game.state.y, *obs[:3])

    obs, _ = env.reset(seed=seed)
    got = {0: seen(obs)}
    total, terminated = 0.0, False
    for t in range(n_ticks):
        obs, reward, terminated, _, _ = env.step(int(t in flaps))
        got[t + 1] = seen(obs)
        total += float(reward)
    assert got == want  # exactly: the same floating-point steps
    assert total == successes
    assert terminated == game.episodes[-1].complete  # crashed, or cut at the tick cap


@settings(max_examples=60, deadline=None)
@given(st.lists(st.booleans(), min_size=1, max_size=600), st.integers(0, 2**63 - 1))
def test_every_observation_lies_in_the_documented_bounds(flaps: list[bool], seed: int) -> None:
    env = FlappyBeaconEnv()
    obs, _ = env.reset(seed=seed)
    assert env.observation_space.contains(obs)
    for i in range(2_000):
        obs, _, terminated, _, _ = env.step(int(flaps[i % len(flaps)]))
        assert env.observation_space.contains(obs), obs
        if terminated:
            break


def test_grid_maze_steps_are_the_kernels_table() -> None:
    env = GridMazeEnv(layout=SMALL)
    nxt, rew, terminal = parse(SMALL).tables()
    rng = np.random.default_rng(0)
    s = cast(int, env.reset()[0])
    for _ in range(500):
        a = int(rng.integers(4))
        obs, r, terminated, truncated, _ = env.step(a)
        s2 = cast(int, obs)
        assert (s2, r, terminated, truncated) == (nxt[s, a], rew[s, a], terminal[s2], False)
        s = cast(int, env.reset()[0]) if terminated else s2


def test_tabular_q_learning_through_the_gymnasium_api_reaches_the_bfs_optimum() -> None:
    env = gym.make(GRID_MAZE_ID, layout=SMALL)
    maze = env.unwrapped.maze  # type: ignore[attr-defined]
    n_states = int(env.observation_space.n)  # type: ignore[attr-defined]
    q = np.zeros((n_states, 4))
    rng = np.random.default_rng(0)
    for episode in range(300):
        s, _ = env.reset(seed=episode)
        done = False
        while not done:
            a = int(rng.integers(4)) if rng.random() < 0.1 else int(np.argmax(q[s]))
            s2, r, terminated, truncated, _ = env.step(a)
            q[s, a] += 0.5 * (float(r) + 0.99 * (0.0 if terminated else q[s2].max()) - q[s, a])
            s, done = s2, terminated or truncated
    s, _ = env.reset()
    steps, done = 0, False
    while not done and steps < 100:
        s, _, done, _, _ = env.step(int(np.argmax(q[s])))
        steps += 1
    assert done and steps == maze.shortest_path() == 7
