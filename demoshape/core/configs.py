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
from demoshape.core.transfer import KINDS, ValueScale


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


@dataclass(frozen=True)
class AnalysisSettings:
    """What an analysis job asks for: one :func:`analyze` per radius, all with the same beacons."""

    radii: tuple[float, ...] = setting(
        (0.0, 2.0, 5.0, 10.0), ge=0, server=Bounds(le=50), min_items=1, server_max_items=20
    )
    """Counting radii: visits within this distance of a state count for it; L is fitted once per radius."""
    beacon_seed: int = setting(0, ge=0, server=Bounds(le=2**31))
    """Places the source task's four random beacons."""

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
    beacon_seed: int = like(AnalysisSettings, "beacon_seed")
    demo_seed: int = setting(0, ge=0)
    """Seeds the demonstrator's games when no demonstrations are given."""
    source_rl_ticks: int = setting(10_000_000, ge=1)
    """Ticks of Q-learning in the source task for ``rl-value``."""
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
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> StudyConfig:
        """The inverse of :meth:`to_dict` (a results document's ``config`` reruns the study)."""
        d = dict(data)
        learning = LearningSettings(**d.pop("learning", {}))
        scale = ValueScale(**d.pop("value_scale", {}))
        for key in ("demos", "radii", "conditions"):
            if key in d:
                d[key] = tuple(d[key])
        return cls(learning=learning, value_scale=scale, **d)

    @property
    def units(self) -> int:
        """Run-episodes the study computes: its progress total."""
        return len(plan(self)[1]) * self.learning.runs * self.learning.episodes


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
