"""Demonstrations JSON Lines: round trip, and errors that name the line and field."""

from __future__ import annotations

import json

import pytest

from demoshape.core import demos_format
from demoshape.core.demonstrator import play
from demoshape.core.demos_format import DemosFormatError
from demoshape.core.flappy import replay


def _line() -> dict:
    game = play(1, 2, max_ticks=400)
    return demos_format.from_game(game, "g1", "ann", "bot")[0].to_json()


def test_round_trip_keeps_every_value_and_the_states_replay() -> None:
    game = play(11, 12, max_ticks=2000)
    demos = demos_format.from_game(game, "g", "p", "human")
    back = demos_format.loads(demos_format.dumps(demos))
    assert [d.to_json() for d in back] == [d.to_json() for d in demos]
    again = replay(back[0].seed, back[0].physics, game.flap_ticks, n_ticks=game.state.t)
    assert again.episodes[0].arrays() == {k: v.tolist() for k, v in back[0].arrays.items()}


@pytest.mark.parametrize(
    ("change", "field", "message"),
    [
        (lambda d: d.pop("success"), "success", "missing"),
        (lambda d: d.update(success="yes"), "success", "expected true or false"),
        (lambda d: d.update(source="robot"), "source", "expected one of"),
        (lambda d: d.update(seed=-1), "seed", "expected 0 <= seed"),
        (lambda d: d.update(dx=d["dx"][:-1]), "dx", "entries"),
        (lambda d: d.update(flap=[2] * len(d["flap"])), "flap", "0 or 1"),
        (lambda d: d.update(y=["a"] * len(d["y"])), "y", "finite numbers"),
        (lambda d: d.update(physics={"gravity": "down"}), "physics", "finite number"),
        (lambda d: d.update(physics={"warp": 1}), "physics", "unknown physics"),
        (lambda d: d.update(t=[]), "t", "at least one state"),
    ],
)
def test_a_bad_line_is_named_with_its_field(change, field: str, message: str) -> None:
    good = _line()
    bad = _line()
    change(bad)
    text = json.dumps(good) + "\n\n" + json.dumps(bad) + "\n"
    with pytest.raises(DemosFormatError, match=message) as info:
        demos_format.loads(text)
    assert info.value.line == 3 and info.value.field == field
    assert str(info.value).startswith(f"line 3, field {field!r}")


@pytest.mark.parametrize("raw", ["{not json", "[1, 2]", "[" * 100_000])
def test_lines_that_are_not_objects(raw: str) -> None:
    with pytest.raises(DemosFormatError) as info:
        demos_format.loads(raw)
    assert info.value.line == 1 and info.value.field is None
