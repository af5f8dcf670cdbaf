"""The target task: a grid maze read from an ASCII layout.

Layout characters: ``.`` free, ``C`` cliff, ``W`` wall, ``S`` start, ``G`` goal, ``1``-``5`` beacon cells
(free). Lines starting with ``#`` are comments. Rows are read top to bottom; a cell is ``(row, col)``.

Actions: 0 up, 1 down, 2 left, 3 right. A move costs -1. A move into a wall or off the grid leaves the agent
where it is (-1). A move into a cliff gives -100 and puts the agent back on the start; the episode goes on.
The episode ends on entering the goal. Like Gymnasium's cliff walking, the whole dynamics is a precomputed
table (``next_state``, ``reward``), which the learner and the tests both use.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, replace
from importlib import resources
from typing import Literal, get_args

import numpy as np

from demoshape.core.agent_space import N_BEACONS, AgentSpace, beacons_around

FREE, CLIFF, WALL, START, GOAL = ".", "C", "W", "S", "G"
BEACON_CHARS = "12345"
STEP_REWARD = -1.0
CLIFF_REWARD = -100.0
ACTIONS = ((-1, 0), (1, 0), (0, -1), (0, 1))
ACTION_ARROWS = ("↑", "↓", "←", "→")
ShippedMaze = Literal["fig3", "three-bands", "rooms", "cliff-walk"]
"""The name of a layout shipped in :mod:`demoshape.core.layouts`, as a type."""
SHIPPED: tuple[ShippedMaze, ...] = get_args(ShippedMaze)


class LayoutError(ValueError):
    """A layout that cannot be a maze; the message names the line and column."""


@dataclass(frozen=True)
class Maze:
    """A grid maze (rows of cell characters) with its start, goal and beacons: the target task."""

    name: str
    grid: tuple[str, ...]
    start: tuple[int, int]
    goal: tuple[int, int]
    agent_space: AgentSpace
    """Beacons in (row, col) cell coordinates."""

    @property
    def rows(self) -> int:
        """Number of rows of cells."""
        return len(self.grid)

    @property
    def cols(self) -> int:
        """Number of columns of cells."""
        return len(self.grid[0])

    @property
    def n_states(self) -> int:
        """One state per cell, walls included (they are never entered)."""
        return self.rows * self.cols

    def index(self, cell: tuple[int, int]) -> int:
        """State number of a (row, col) cell, row-major."""
        return cell[0] * self.cols + cell[1]

    def cell(self, index: int) -> tuple[int, int]:
        """The (row, col) cell of a state number; inverse of :meth:`index`."""
        return divmod(index, self.cols)

    def kind(self, cell: tuple[int, int]) -> str:
        """The cell's character; a beacon cell is free ground."""
        ch = self.grid[cell[0]][cell[1]]
        return FREE if ch in BEACON_CHARS else ch

    def tables(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``next_state[s, a]`` (int32), ``reward[s, a]`` (float64) and ``terminal[s]`` (bool: the goal)."""
        n = self.n_states
        nxt = np.zeros((n, 4), dtype=np.int32)
        rew = np.full((n, 4), STEP_REWARD)
        for s in range(n):
            r, c = self.cell(s)
            for a, (dr, dc) in enumerate(ACTIONS):
                tr, tc = r + dr, c + dc
                if not (0 <= tr < self.rows and 0 <= tc < self.cols) or self.kind((tr, tc)) == WALL:
                    nxt[s, a] = s
                elif self.kind((tr, tc)) == CLIFF:
                    nxt[s, a] = self.index(self.start)
                    rew[s, a] = CLIFF_REWARD
                else:
                    nxt[s, a] = self.index((tr, tc))
        terminal = np.zeros(n, dtype=bool)
        terminal[self.index(self.goal)] = True
        return nxt, rew, terminal

    def cell_centres(self) -> np.ndarray:
        """``(n_states, 2)`` (row, col) of every cell, in state order."""
        r, c = np.divmod(np.arange(self.n_states), self.cols)
        return np.column_stack([r, c]).astype(float)

    def open_cells(self) -> np.ndarray:
        """Boolean mask of the cells an agent can stand on (not walls, not cliffs)."""
        return np.array([self.kind(self.cell(s)) not in (WALL, CLIFF) for s in range(self.n_states)])

    def shortest_path(self) -> int:
        """Fewest moves from start to goal; entering a cliff never helps (it costs more and restarts)."""
        dist = self._distances_from_start()
        return dist[self.goal]

    def optimal_return(self) -> float:
        """The best undiscounted return of an episode: -1 per move of the shortest path."""
        return STEP_REWARD * self.shortest_path()

    def _distances_from_start(self) -> dict[tuple[int, int], int]:
        dist = {self.start: 0}
        queue = deque([self.start])
        while queue:
            r, c = queue.popleft()
            for dr, dc in ACTIONS:
                nb = (r + dr, c + dc)
                if (
                    0 <= nb[0] < self.rows
                    and 0 <= nb[1] < self.cols
                    and nb not in dist
                    and self.kind(nb) not in (WALL, CLIFF)
                ):
                    dist[nb] = dist[(r, c)] + 1
                    queue.append(nb)
        return dist

    def to_text(self) -> str:
        """The layout as text, as :func:`parse` reads it."""
        return "\n".join(self.grid) + "\n"


def parse(text: str, name: str = "layout", beacon_seed: int = 0) -> Maze:
    """Read a layout; every problem is a :class:`LayoutError` naming the line and column (1-based).

    A layout gives either all five beacon cells ``1``-``5`` or none; with none, beacon 5 goes next to the goal
    and the other four on seeded random cells.
    """
    grid: list[str] = []
    lines: list[int] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.rstrip()
        if not line or line.startswith("#"):
            continue
        grid.append(line)
        lines.append(lineno)
    if not grid:
        raise LayoutError(f"{name}: the layout has no rows")
    width = len(grid[0])
    found: dict[str, tuple[int, int]] = {}
    for row, (line, lineno) in enumerate(zip(grid, lines, strict=True)):
        if len(line) != width:
            raise LayoutError(f"{name}: line {lineno} has {len(line)} columns, the first row has {width}")
        for col, ch in enumerate(line):
            where = f"{name}: line {lineno}, column {col + 1}"
            if ch not in FREE + CLIFF + WALL + START + GOAL + BEACON_CHARS:
                raise LayoutError(f"{where}: unknown character {ch!r}; expected one of . C W S G 1-5")
            if ch in START + GOAL + BEACON_CHARS:
                if ch in found:
                    raise LayoutError(
                        f"{where}: a second {ch!r} (the first is at line "
                        f"{lines[found[ch][0]]}, column {found[ch][1] + 1})"
                    )
                found[ch] = (row, col)
    for ch, what in ((START, "start"), (GOAL, "goal")):
        if ch not in found:
            raise LayoutError(f"{name}: no {what} cell {ch!r}")
    beacon_cells = [found[b] for b in BEACON_CHARS if b in found]
    if beacon_cells and len(beacon_cells) != len(BEACON_CHARS):
        missing = [b for b in BEACON_CHARS if b not in found]
        raise LayoutError(f"{name}: beacons {missing} are missing; give all of 1-5 or none")
    start, goal = found[START], found[GOAL]
    if beacon_cells:
        space = AgentSpace(np.asarray(beacon_cells, dtype=float))
    else:
        rows, cols = len(grid), width
        near = (1, 0) if goal[0] + 1 < rows else (-1, 0)
        space = beacons_around(goal, near, (0, 0), (rows - 1, cols - 1), beacon_seed)
    maze = Maze(name=name, grid=tuple(grid), start=start, goal=goal, agent_space=space)
    if goal not in maze._distances_from_start():
        raise LayoutError(
            f"{name}: line {lines[goal[0]]}, column {goal[1] + 1}: the goal cannot be reached "
            "from the start without crossing walls or cliffs"
        )
    return maze


def with_random_beacons(maze: Maze, seed: int) -> Maze:
    """The maze with its four non-goal beacons moved to seeded random open cells; beacon 5 stays where it is.

    A beacon draw (``beacon_draws``) asks whether a result depends on where the researcher happened to put the
    beacons: the layout's cells ``1``-``4`` are one such choice, this is another. The four cells are distinct,
    open (neither wall nor cliff) and never the goal or beacon 5's cell; the same seed gives the same cells. The
    grid itself is unchanged (a beacon cell is free ground), so the learning tables are the same.
    """
    fifth = maze.agent_space.beacons[-1]
    taken = {maze.index(maze.goal), maze.index((int(fifth[0]), int(fifth[1])))}
    candidates = [s for s in np.flatnonzero(maze.open_cells()) if int(s) not in taken]
    if len(candidates) < N_BEACONS - 1:
        raise LayoutError(f"{maze.name}: {len(candidates)} free open cells, {N_BEACONS - 1} beacons to place")
    chosen = np.random.default_rng(seed).choice(np.asarray(candidates), size=N_BEACONS - 1, replace=False)
    cells = np.array([maze.cell(int(s)) for s in chosen], dtype=float)
    space = replace(maze.agent_space, beacons=np.vstack([cells, fifth]))
    return replace(maze, agent_space=space)


def load(name_or_path: str) -> Maze:
    """A shipped layout by name (see :data:`SHIPPED`) or a layout file by path."""
    if name_or_path in SHIPPED:
        text = resources.files("demoshape.core.layouts").joinpath(f"{name_or_path}.txt").read_text()
        return parse(text, name=name_or_path)
    with open(name_or_path, encoding="utf-8") as f:
        return parse(f.read(), name=name_or_path)
