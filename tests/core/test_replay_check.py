"""Imports replay first: real play passes whole or in part, and any tampering is named at its first step."""

from __future__ import annotations

import dataclasses

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import Demonstration, from_game
from demoshape.core.flappy import TRAJECTORY_FIELDS, Physics
from demoshape.core.replay_check import first_divergence
from demoshape.core.study import bot_demonstrations

GAME = from_game(play(11, 12, max_ticks=3000), "g", "ann", "human")


def _with(d: Demonstration, **arrays: np.ndarray) -> Demonstration:
    return dataclasses.replace(d, arrays={**d.arrays, **arrays})


def test_real_play_replays_whole_and_in_any_part() -> None:
    assert len(GAME) >= 3
    assert first_divergence(GAME) is None
    bots = bot_demonstrations(30, seed=5)  # its last game stops after the 30th success: a prefix of a game
    assert first_divergence(bots) is None
    assert first_divergence([d for d in bots if d.success]) is None  # runs starting mid-game
    assert first_divergence(GAME[1:2] + GAME[3:]) is None


def test_a_hovering_bird_labelled_successful_is_refused_at_its_second_state() -> None:
    d = GAME[1]
    hover = _with(d, y=np.full(d.length, d.arrays["y"][0]), v=np.zeros(d.length), flap=np.zeros(d.length, np.int64))
    found = first_divergence([hover])
    assert found is not None and (found.episode_index, found.step, found.field) == (
        1,
        1,
        "v",
    )  # y still equals y0 + v0 = y0
    assert "game 'g', episode 1, step 1, field 'v'" in found.message()


def test_a_seed_that_does_not_give_the_stored_tubes_is_refused_at_the_first_state() -> None:
    found = first_divergence([dataclasses.replace(d, seed=d.seed + 1) for d in GAME])
    assert found is not None and (found.episode_index, found.step, found.field) == (0, 0, "dy")


def test_a_gravity_that_contradicts_the_states_is_refused() -> None:
    found = first_divergence([dataclasses.replace(d, physics=Physics(gravity=-0.2)) for d in GAME])
    assert found is not None and (found.episode_index, found.field) == (0, "v")


def test_flags_seeds_and_duplicates_are_checked_too() -> None:
    last = GAME[-1]
    found = first_divergence([dataclasses.replace(last, success=not last.success)])
    assert found is not None and (found.field, found.step) == ("success", None)
    found = first_divergence([GAME[0], dataclasses.replace(GAME[1], seed=GAME[1].seed + 1)])
    assert found is not None and found.field == "seed"
    found = first_divergence([GAME[0], GAME[0]])
    assert found is not None and found.field == "episode_index"
    mid = GAME[2]
    found = first_divergence([_with(mid, x=mid.arrays["x"] + 1, t=mid.arrays["t"] + 1)])
    assert found is not None and (found.step, found.field) == (0, "t")  # not where tube 1 is passed


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_any_changed_value_is_found_at_or_before_its_step(data: st.DataObject) -> None:
    k = data.draw(st.integers(0, len(GAME) - 1))
    d = GAME[k]
    name = data.draw(st.sampled_from(TRAJECTORY_FIELDS))
    step = data.draw(st.integers(0, d.length - 1))
    values = d.arrays[name].copy()
    if name == "flap":
        values[step] = 1 - values[step]
    elif name == "t":
        values[step] += data.draw(st.sampled_from([1, -1]))
    else:
        values[step] += data.draw(st.sampled_from([1, -1, 1e-9, 0.5]))
    tampered = [*GAME[:k], _with(d, **{name: values}), *GAME[k + 1 :]]
    found = first_divergence(tampered)
    assert found is not None
    limit = step + 1 if name == "flap" else step  # a flap is an input: what it changes is the next state
    assert found.episode_index < k or (found.episode_index == k and (found.step is None or found.step <= limit))
