"""Layouts: parsing with errors that point at the line and column, the dynamics table, the BFS optimum."""

from __future__ import annotations

import pytest

from demoshape.core import maze
from demoshape.core.maze import CLIFF_REWARD, LayoutError, parse

SMALL = """\
# a comment line is skipped
S..C
.W..
...G
"""


def test_tables_follow_the_rules() -> None:
    m = parse(SMALL)
    nxt, rew, terminal = m.tables()
    s = m.index((0, 0))
    assert nxt[s, 0] == s and rew[s, 0] == -1  # off the grid: stay
    assert nxt[m.index((0, 1)), 1] == m.index((0, 1))  # into the wall: stay
    assert nxt[m.index((0, 2)), 3] == m.index(m.start) and rew[m.index((0, 2)), 3] == CLIFF_REWARD
    assert nxt[m.index((2, 2)), 3] == m.index(m.goal) and terminal[m.index(m.goal)]
    assert terminal.sum() == 1


def test_optimal_return_is_minus_the_shortest_path() -> None:
    assert parse(SMALL).optimal_return() == -5.0
    assert parse("S.C.G\n.....\n").optimal_return() == -6.0


@pytest.mark.parametrize("name", maze.SHIPPED)
def test_shipped_layouts_load_with_five_beacons(name: str) -> None:
    m = maze.load(name)
    assert m.agent_space.beacons.shape == (5, 2)
    assert m.optimal_return() < 0
    r, c = m.agent_space.beacons[4]
    assert abs(r - m.goal[0]) + abs(c - m.goal[1]) == 1


def test_the_default_is_the_papers_60_by_60() -> None:
    m = maze.load("fig3")
    assert (m.rows, m.cols) == (60, 60)
    assert sum(row.count("C") for row in m.grid) > 300


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("S.x\n..G\n", "line 1, column 3: unknown character 'x'"),
        ("...\n..G\n", "no start"),
        ("S..\n...\n", "no goal"),
        ("S.S\n..G\n", "line 1, column 3: a second 'S'"),
        ("S..\n..\n..G\n", "line 2 has 2 columns"),
        ("S.C\nCCC\n.CG\n", "line 3, column 3: the goal cannot be reached"),
        ("SWG\n", "line 1, column 3: the goal cannot be reached"),
        ("S.1.G\n", "beacons ['2', '3', '4', '5'] are missing"),
        ("# only comments\n", "no rows"),
    ],
)
def test_bad_layouts_name_the_problem(text: str, message: str) -> None:
    with pytest.raises(LayoutError, match=message.replace("[", r"\[").replace("]", r"\]")):
        parse(text)


def test_a_layout_without_beacons_gets_seeded_ones() -> None:
    a, b = parse(SMALL, beacon_seed=1), parse(SMALL, beacon_seed=1)
    assert a.agent_space.beacons.tolist() == b.agent_space.beacons.tolist()
