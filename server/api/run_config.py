"""A run request -> the :class:`StudyConfig` it runs, with the demonstrations it uses; 422 if it cannot run.

The request's settings map one to one onto the domain's dataclasses (same names); what a request leaves null is
derived here: ``demos`` and ``radii`` from the analysis (or the study's defaults), ``fig6_radius`` from the radii.
"""

from __future__ import annotations

from typing import Any

from sqlalchemy.orm import Session

from demoshape.core import maze as maze_mod
from demoshape.core.configs import AgentSettings, LearningSettings, StudyConfig, plan
from demoshape.core.settings_spec import specs
from demoshape.core.transfer import NEEDS_DEMONSTRATIONS, ValueScale
from demoshape.server.api.deps import get_or_404
from demoshape.server.api.job_schemas import STUDY, RunIn
from demoshape.server.errors import ApiError
from demoshape.storage import data, labels
from demoshape.storage.models import Analysis

MAX_WORK = 50_000_000
"""Most run-episodes one run job may ask for."""


def _given(body: RunIn, cls: type) -> dict[str, Any]:
    """The request's values of the settings of ``cls`` it has fields for (the rest keep their defaults)."""
    return {name: getattr(body, name) for name in specs(cls) if name in RunIn.model_fields}


def run_config(body: RunIn, db: Session) -> tuple[StudyConfig, list[str] | None]:
    layout = ""
    if body.layout is not None:
        try:
            maze_mod.parse(body.layout, name=body.name or "uploaded")
        except maze_mod.LayoutError as exc:
            raise ApiError(422, "invalid_layout", str(exc)) from None
        layout = body.layout
    ids: list[str] | None = None
    wins = 0
    radii: tuple[float, ...] = STUDY["radii"].default
    demos: tuple[int, ...] = STUDY["demos"].default
    if body.analysis_id is not None:
        analysis = get_or_404(db, Analysis, body.analysis_id, "analysis")
        ids = labels.usable_ids(db, list(analysis.params["episode_ids"]))  # none withdrawn or excluded since
        radii = tuple(analysis.params["radii"])
        wins = sum(1 for d in data.demonstrations_by_ids(db, ids) if d.success)
        if wins == 0 and set(body.conditions) & set(NEEDS_DEMONSTRATIONS):
            raise ApiError(422, "no_demonstrations", "the analysis has no successful demonstrations")
        demos = (max(wins, 1),)
    demos = tuple(body.demos) if body.demos else demos
    radii = tuple(body.radii) if body.radii else radii
    default_fig6 = STUDY["fig6_radius"].default
    fig6 = body.fig6_radius if body.fig6_radius is not None else (default_fig6 if default_fig6 in radii else radii[0])
    try:
        config = StudyConfig(
            maze=(body.name or "uploaded") if layout else body.maze,
            layout=layout,
            demos=demos,
            radii=radii,
            conditions=tuple(body.conditions),
            fig6_radius=fig6,
            fig7_demos=body.fig7_demos or STUDY["fig7_demos"].default,
            learning=LearningSettings(**_given(body, LearningSettings)),
            value_scale=ValueScale(**_given(body, ValueScale)),
            agent=AgentSettings.from_dict(_given(body, AgentSettings)),
            beacon_seed=body.beacon_seed,
            beacon_draws=body.beacon_draws,
            demo_seed=body.seed,
            baseline=body.baseline,
        )
    except ValueError as exc:
        raise ApiError(422, "invalid_run", str(exc)) from None
    if ids is not None:
        need = max([d for d, _ in plan(config)[0]], default=0)
        if need > wins:
            raise ApiError(
                422,
                "too_few_demonstrations",
                f"the run needs {need} successful demonstrations, the analysis has {wins}",
            )
    if config.units > MAX_WORK:
        raise ApiError(422, "too_much_work", f"{config.units} run-episodes asked; at most {MAX_WORK} per run")
    return config, ids
