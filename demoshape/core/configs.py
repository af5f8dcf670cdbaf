"""The settings of a study, of its learning runs and of its analyses, defined once.

Each field has its default, bounds (:func:`~demoshape.core.settings_spec.setting`) and help (the docstring below
it). With
:class:`~demoshape.core.transfer.ValueScale` (beside the code that applies it), these are every run setting; the
CLI's flags, the API's request models and, through ``/openapi.json``, the dashboards' forms are generated from them.

A module of its own so that it stays light (numpy at most, through the kinds registry of ``transfer``):
``demoshape --help`` builds its flags from here without loading numba or scipy. ``experiment`` and ``study``
re-export their settings from here, and :func:`plan` lives here because :attr:`StudyConfig.units` needs it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from demoshape.core.settings_spec import Bounds, check, like, setting
from demoshape.core.transfer import KINDS, NEEDS_MODEL, ValueScale


@dataclass(frozen=True)
class LearningSettings:
    """The Q-learning parameters shared by every condition of a study."""

    runs: int = setting(40, ge=1, server=Bounds(le=1000))
    """Independent runs per condition."""
    episodes: int = setting(100, ge=1, server=Bounds(le=1_000_000))
    """Episodes per run."""
    alpha: float = setting(0.1, gt=0, le=1)
    """Learning rate of eq. 1."""
    gamma: float = setting(0.99, ge=0, le=1)
    """Discount factor."""
    epsilon: float = setting(0.05, ge=0, le=1)
    """Probability of a random action."""
    max_steps: int = setting(5_000_000, ge=1, server=Bounds(le=50_000_000))
    """Agent steps after which an episode is cut (counted in ``truncated``)."""
    seed: int = setting(0, ge=0, server=Bounds(le=2**31))
    """Seed of the runs' generators."""
    block: int = setting(10, ge=1)
    """Episodes per kernel call: progress granularity only."""

    def __post_init__(self) -> None:
        check(self)

    def to_dict(self) -> dict[str, float | int]:
        """Plain numbers for the results document."""
        return asdict(self)


L_MODELS = ("lstsq", "ridge", "nnls")
"""How L is fitted: the paper's least squares, ridge (``ridge_penalty``), non-negative beacon weights."""
COUNT_TARGETS = ("n", "log1p")
"""What L is fitted to in a counting analysis: the visit counts ``n`` or ``log(1 + n)``."""
SOURCE_BEACON_VALUES = 2 * 4
"""``source_beacons`` gives the four random beacons as x1, y1, ..., x4, y4."""


@dataclass(frozen=True)
class AgentSettings:
    """The researcher's choices of the agent space and of L (sec. 3.3); the defaults are the paper's method."""

    distance_unit: float = setting(1.0, gt=0, server=Bounds(le=1e6))
    """Length that counts as 1 in eq. 10 in both tasks: a reading is ``1 / ((dist / unit)^2 + 0.1)``. A larger
    unit spreads each beacon's signal over more states (1: the paper's spike)."""
    source_beacons: tuple[float, ...] = setting((), server=Bounds(ge=-1e6, le=1e6), server_max_items=8)
    """The source task's four random beacons given as x1, y1, ..., x4, y4 in counting coordinates (dx, dy);
    empty: placed by ``beacon_seed``. Beacon 5 stays next to the goal."""
    count_target: str = setting("n", choices=COUNT_TARGETS)
    """What L is fitted to in a counting analysis: the visit counts ``n``, or ``log1p`` = log(1 + n), which
    tames the peaks (an ``rl-value`` analysis always fits the state values)."""
    l_model: str = setting("lstsq", choices=L_MODELS)
    """How L is fitted: ``lstsq`` (the paper's least squares), ``ridge`` (penalty ``ridge_penalty`` on the
    beacon weights) or ``nnls`` (least squares with every beacon weight >= 0; the constant is free)."""
    ridge_penalty: float = setting(1.0, ge=0, server=Bounds(le=1e12))
    """Ridge's penalty on the squared beacon weights (the constant is not penalised); 0 is least squares."""
    cv_folds: int = setting(5, ge=2, server=Bounds(le=100))
    """Folds of the cross-validated R^2 reported beside the in-sample one (states split at random)."""
    cv_seed: int = setting(0, ge=0, server=Bounds(le=2**31))
    """Seeds the split of the states into the cross-validation folds."""

    def __post_init__(self) -> None:
        check(self)
        if len(self.source_beacons) not in (0, SOURCE_BEACON_VALUES):
            raise ValueError(
                f"source_beacons needs {SOURCE_BEACON_VALUES} values (x, y of 4 beacons) or none, "
                f"got {len(self.source_beacons)}"
            )

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON values, for the results and analysis documents."""
        out = asdict(self)
        out["source_beacons"] = list(self.source_beacons)
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> AgentSettings:
        """The inverse of :meth:`to_dict`; missing keys (a document older than these settings) are defaults."""
        d = dict(data)
        if "source_beacons" in d:
            d["source_beacons"] = tuple(d["source_beacons"])
        return cls(**d)


@dataclass(frozen=True)
class AnalysisSettings:
    """What an analysis job asks for: one :func:`analyze` per radius, all with the same beacons."""

    radii: tuple[float, ...] = setting(
        (0.0, 2.0, 5.0, 10.0), ge=0, server=Bounds(le=50), min_items=1, server_max_items=20
    )
    """Counting radii: visits within this distance of a state count for it; L is fitted once per radius."""
    beacon_seed: int = setting(0, ge=0, server=Bounds(le=2**31))
    """Places the source task's four random beacons."""
    agent: AgentSettings = field(default_factory=AgentSettings)

    def __post_init__(self) -> None:
        check(self)


@dataclass(frozen=True)
class StudyConfig:
    """Everything that decides a study's numbers; stored in its results document so it can be rerun."""

    maze: str = setting("fig3")
    """A shipped layout name or a layout file (or, with ``layout``, just the maze's name)."""
    layout: str = setting("")
    """An ASCII layout given as text (an uploaded maze); empty: load ``maze``."""
    demos: tuple[int, ...] = setting((5, 20, 100), ge=1, server=Bounds(le=1_000_000), min_items=1, server_max_items=20)
    """Numbers of successful demonstrations compared in Fig. 6."""
    radii: tuple[float, ...] = like(AnalysisSettings, "radii")
    """Counting radii compared in Fig. 7."""
    conditions: tuple[str, ...] = setting(KINDS, choices=KINDS, min_items=1, server_max_items=len(KINDS))
    """Condition kinds to run."""
    fig6_radius: float = setting(2.0, ge=0, server=Bounds(le=50))
    """Counting radius of the Fig. 6 sweep (and of shaping and flat)."""
    fig7_demos: int = setting(0, ge=0)
    """Demonstrations of the Fig. 7 sweep; 0 means the largest of ``demos``."""
    learning: LearningSettings = field(default_factory=LearningSettings)
    value_scale: ValueScale = field(default_factory=ValueScale)
    agent: AgentSettings = field(default_factory=AgentSettings)
    beacon_seed: int = like(AnalysisSettings, "beacon_seed")
    demo_seed: int = setting(0, ge=0)
    """Seeds the demonstrator's games when no demonstrations are given."""
    source_rl_ticks: int = setting(10_000_000, ge=1)
    """Ticks of Q-learning in the source task for ``rl-value``."""
    beacon_draws: int = setting(1, ge=1, server=Bounds(le=20))
    """Independent placements of the four random beacons the study is run over, in both tasks (draw 0 is the
    study as configured; draw j >= 1 uses ``beacon_seed + j`` for the source task and the same seed for random
    open maze cells). K draws cost up to K studies; results.json's ``draws`` reports the spread across draws
    beside the spread across runs."""
    baseline: str = setting("")
    """The condition the transfer scorecard compares every condition with (``none`` is shown too); empty:
    ``reward-only`` if the study runs it, else ``none``, else its first condition."""

    def __post_init__(self) -> None:
        check(self)
        names = [name for name, *_ in plan(self)[1]]
        if self.baseline and self.baseline not in names:
            shown = repr(self.baseline[:80]) + ("..." if len(self.baseline) > 80 else "")
            raise ValueError(f"baseline {shown} is not one of the study's conditions: {', '.join(names)}")

    @property
    def scorecard_baseline(self) -> str:
        """The scorecard's baseline: ``baseline``, or the first of ``reward-only``, ``none`` the study runs."""
        names = [name for name, *_ in plan(self)[1]]
        if self.baseline:
            return self.baseline
        return next((n for n in ("reward-only", "none") if n in names), names[0] if names else "")

    @property
    def sweep_demos(self) -> int:
        """Demonstrations used by the radius sweep (Fig. 7): ``fig7_demos``, or the most asked for."""
        return self.fig7_demos or max(self.demos)

    def to_dict(self) -> dict[str, Any]:
        """The config as plain JSON values (``fig7_demos`` and ``baseline`` resolved), for the results document."""
        out = asdict(self)
        out["fig7_demos"] = self.sweep_demos
        out["baseline"] = self.scorecard_baseline
        out["agent"] = self.agent.to_dict()
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> StudyConfig:
        """The inverse of :meth:`to_dict` (a results document's ``config`` reruns the study)."""
        d = dict(data)
        learning = LearningSettings(**d.pop("learning", {}))
        scale = ValueScale(**d.pop("value_scale", {}))
        agent = AgentSettings.from_dict(d.pop("agent", {}))
        for key in ("demos", "radii", "conditions"):
            if key in d:
                d[key] = tuple(d[key])
        return cls(learning=learning, value_scale=scale, agent=agent, **d)

    @property
    def units(self) -> int:
        """Run-episodes the study computes: its progress total (draws >= 1 rerun only what the beacons change)."""
        wanted = plan(self)[1]
        placed = sum(1 for _, kind, *_ in wanted if kind in NEEDS_MODEL)
        per_run = self.learning.runs * self.learning.episodes
        return (len(wanted) + (self.beacon_draws - 1) * placed) * per_run


def plan(config: StudyConfig) -> tuple[list[tuple[int, float]], list[tuple[str, str, int | None, float | None]]]:
    """The analyses (demos, radius) and conditions (name, kind, demos, radius) a config asks for."""
    kinds = set(config.conditions)
    d7, r6 = config.sweep_demos, config.fig6_radius
    wanted: list[tuple[str, str, int | None, float | None]] = []
    if "none" in kinds:
        wanted.append(("none", "none", None, None))
    if "init" in kinds:
        pairs = [(d, r6) for d in config.demos] + [(d7, r) for r in config.radii]
        for d, r in dict.fromkeys(pairs):
            wanted.append((f"init d={d} r={r:g}", "init", d, r))
    if "rl-value" in kinds:
        wanted.append(("rl-value", "rl-value", None, None))
    for kind in ("shaping", "flat"):
        if kind in kinds:
            wanted.append((f"{kind} d={d7} r={r6:g}", kind, d7, r6))
    if "reward-only" in kinds:
        wanted.append(("reward-only", "reward-only", None, None))
    if "init-v" in kinds:
        wanted.append((f"init-v d={d7} r={r6:g}", "init-v", d7, r6))
    for kind in ("oracle-shape", "oracle-q"):
        if kind in kinds:
            wanted.append((kind, kind, None, None))
    analyses = list(dict.fromkeys((d, r) for _, k, d, r in wanted if d is not None and r is not None))
    return analyses, wanted
