"""From a fitted L to what Q-learning starts with in the maze: the learning conditions.

``V(s)`` is L evaluated on the maze cell's beacon readings, rescaled so that the open cells span
``[offset, offset + scale]``: raw counts grow with the number of demonstrations and the radius, so without the
rescaling "more demonstrations" would only mean "more optimism". A negative L slope stays negative: the cells
L ranks highest get ``offset + scale``.

Each condition gives an initial Q and an optional shaping potential; :data:`CONDITION_KINDS` says what each
kind does (the CLI, the API and the dashboards list the kinds from it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from demoshape.core.maze import Maze
from demoshape.core.settings_spec import Bounds, check, setting
from demoshape.core.value_iteration import optimal_values
from demoshape.core.value_model import LinearValueModel


@dataclass(frozen=True)
class ConditionKind:
    """One entry of the registry of learning conditions: the CLI, the API and the dashboards list these."""

    name: str
    description: str
    """One line: what Q-learning starts with under this kind."""
    needs_model: bool
    """V comes from a fitted L."""
    needs_demonstrations: bool
    """That L is fitted to the demonstrations' visit counts."""
    oracle: bool = False
    """Starts from the solved target task (value iteration on its transition table): a reference, not a transfer."""


CONDITION_KINDS = (
    ConditionKind("none", "Q = 0: no transfer.", False, False),
    ConditionKind("init", "Q(s, a) = r(s, a) + gamma V(s') (eq. 13), V from L fitted to visit counts.", True, True),
    ConditionKind("shaping", "Q = 0 and F = gamma phi(s') - phi(s) (eqs. 2-3) with phi = V.", True, True),
    ConditionKind(
        "rl-value", "as init, with L fitted to the state values of Q-learning in the source task (Fig. 7).", True, False
    ),
    ConditionKind("reward-only", "eq. 13 with V = 0: only the immediate rewards are known (a control).", False, False),
    ConditionKind(
        "flat",
        "eq. 13 with V constant at V's mean over the open cells: the level without the shape (a control).",
        True,
        True,
    ),
    ConditionKind(
        "init-v",
        "Q(s, a) = V(s), V as shaping's phi: the same learning as shaping, run by run (Wiewiora 2003; a control).",
        True,
        True,
    ),
    ConditionKind(
        "oracle-shape",
        "eq. 13 with V = V* (value iteration on the maze) rescaled as V is: the true shape at V's scale (a reference).",
        False,
        False,
        oracle=True,
    ),
    ConditionKind(
        "oracle-q",
        "Q = Q* (value iteration on the maze): the ceiling of any initialisation (a reference).",
        False,
        False,
        oracle=True,
    ),
)
"""The registry of condition kinds, in the order the run form lists them (a study's order is ``plan``'s)."""
KINDS = tuple(k.name for k in CONDITION_KINDS)
NEEDS_MODEL = tuple(k.name for k in CONDITION_KINDS if k.needs_model)
NEEDS_DEMONSTRATIONS = tuple(k.name for k in CONDITION_KINDS if k.needs_demonstrations)
ORACLES = tuple(k.name for k in CONDITION_KINDS if k.oracle)


@dataclass(frozen=True)
class ValueScale:
    """How V, L's prediction on the maze, is stretched and shifted before it becomes Q's start or phi."""

    scale: float = setting(1.0, server=Bounds(ge=-1e6, le=1e6))
    """Height of V's range over the open cells, in the maze's reward units. One step's reward is enough to
    order untried actions consistently; a range of 100 or more makes V optimistic and the summed return
    worse on every shipped layout (see the README's scale figures)."""
    offset: float = setting(0.0, server=Bounds(ge=-1e6, le=1e6))
    """V's lowest value over the open cells."""

    def __post_init__(self) -> None:
        check(self)


def rescaled(raw: np.ndarray, open_: np.ndarray, value_scale: ValueScale) -> np.ndarray:
    """``raw`` stretched so that the open cells span ``[offset, offset + scale]`` (the rest follows linearly)."""
    lo, hi = float(raw[open_].min()), float(raw[open_].max())
    unit = (raw - lo) / (hi - lo) if hi > lo else np.zeros_like(raw)
    return value_scale.offset + value_scale.scale * unit


def maze_values(maze: Maze, model: LinearValueModel, value_scale: ValueScale) -> np.ndarray:
    """V for every maze state (walls and cliffs included, as L reads them), rescaled over the open cells."""
    raw = model.predict(maze.agent_space.readings(maze.cell_centres()))
    return rescaled(raw, maze.open_cells(), value_scale)


def condition_values(
    kind: str, maze: Maze, model: LinearValueModel | None, value_scale: ValueScale, gamma: float
) -> np.ndarray | None:
    """The V a condition transfers: L's (rescaled) for the transfer kinds, V* for the oracles, else None.

    ``oracle-shape`` rescales V* exactly as :func:`maze_values` rescales L's prediction, so it differs from
    ``init`` only in the shape of V; ``oracle-q`` keeps V* as it is, so eq. 13 gives Q* itself.
    """
    if kind in ORACLES:
        optimum = optimal_values(*maze.tables(), gamma)
        return rescaled(optimum, maze.open_cells(), value_scale) if kind == "oracle-shape" else optimum
    return maze_values(maze, model, value_scale) if model is not None else None


def initial_q(nxt: np.ndarray, rew: np.ndarray, terminal: np.ndarray, values: np.ndarray, gamma: float) -> np.ndarray:
    """Eq. 13 on the deterministic maze: Q(s, a) = r(s, a) + gamma V(s'), with V(goal) = 0 (nothing follows)."""
    v_next = np.where(terminal[nxt], 0.0, values[nxt])
    return rew + gamma * v_next


@dataclass(frozen=True)
class Start:
    """What one condition starts learning with."""

    q: np.ndarray
    potential: np.ndarray | None


def start_for(kind: str, maze: Maze, values: np.ndarray | None, gamma: float) -> Start:
    """The initial Q (and potential) of a condition; ``values`` is V for the transfer kinds."""
    nxt, rew, terminal = maze.tables()
    if kind == "none":
        return Start(np.zeros_like(rew), None)
    if kind == "reward-only":
        return Start(initial_q(nxt, rew, terminal, np.zeros(maze.n_states), gamma), None)
    if kind not in KINDS:
        raise ValueError(f"unknown condition {kind!r}; expected one of {list(KINDS)}")
    if values is None:
        raise ValueError(f"condition {kind!r} needs transferred values")
    phi = np.where(terminal, 0.0, values)
    if kind == "shaping":
        return Start(np.zeros_like(rew), phi)
    if kind == "init-v":
        # Q0(s, a) = phi(s): Q - Q0 then follows shaping's Q step for step (Wiewiora 2003)
        return Start(np.repeat(phi[:, None], rew.shape[1], axis=1), None)
    if kind == "flat":
        level = float(values[maze.open_cells()].mean())
        return Start(initial_q(nxt, rew, terminal, np.full(maze.n_states, level), gamma), None)
    # init, rl-value, oracle-shape; and oracle-q, whose V is V*: eq. 13 on V* is Q* (one Bellman backup)
    return Start(initial_q(nxt, rew, terminal, values, gamma), None)
