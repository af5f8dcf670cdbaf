"""Request and response models of the jobs routes (analyses, runs, jobs).

The settings of a request come from the domain's dataclasses (:mod:`server.api.setting_fields`), so their
defaults and bounds are the CLI's. The response models describe exactly the JSON the routes have always
returned; the routes declare them with ``response_model_exclude_unset`` so a key a document leaves out (the
run-only counts of an analysis job) stays out.
"""

from __future__ import annotations

from datetime import datetime
from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import BaseModel, Field, create_model

from demoshape.core import maze as maze_mod
from demoshape.core.configs import AgentSettings, AnalysisSettings, LearningSettings, StudyConfig
from demoshape.core.settings_spec import specs
from demoshape.core.transfer import CONDITION_KINDS, KINDS, ValueScale
from demoshape.server.api import setting_fields
from demoshape.server.api.types import MAX_INT, NO_NUL
from demoshape.storage.models import JobKind, JobStatus

MAX_LAYOUT_CHARS = 250_000
Kind = setting_fields.choice_type(KINDS, tuple(k.description for k in CONDITION_KINDS))
"""A condition kind, from the domain's registry; its schema lists each kind's description."""

STUDY, LEARNING, SCALE, ANALYSIS, AGENT = (
    specs(c) for c in (StudyConfig, LearningSettings, ValueScale, AnalysisSettings, AgentSettings)
)
AGENT_GROUP = "agent"
AGENT_FIELDS: dict[str, Any] = {name: setting_fields.field(spec, group=AGENT_GROUP) for name, spec in AGENT.items()}
"""The agent space and L choices: the same fields in an analysis and in a run request (the forms build them from
the schema's ``x-group: agent``)."""


# --- requests ------------------------------------------------------------------------------------------------


class DemoFilterIn(BaseModel):
    player: str | None = Field(None, max_length=64, pattern=NO_NUL)
    source: Literal["human", "bot"] | None = None
    success: bool | None = Field(True, description="analyses count successful episodes: the default")
    since: datetime | None = None
    until: datetime | None = None
    min_length: Annotated[int, Field(ge=0, le=MAX_INT), setting_fields.NUMBER_NOT_BOOL] | None = None


_AnalysisFields: Any = create_model(
    "AnalysisIn",
    name=(str, Field("", max_length=128, pattern=NO_NUL)),
    filter=(DemoFilterIn, Field(default_factory=DemoFilterIn)),
    radii=setting_fields.field(ANALYSIS["radii"]),
    beacon_seed=setting_fields.field(ANALYSIS["beacon_seed"]),
    **AGENT_FIELDS,
)


class AnalysisIn(_AnalysisFields):
    """An analysis: which demonstrations (a filter), the counting radii, the beacon seed and the agent space and
    L choices."""

    if TYPE_CHECKING:  # the fields are generated from the settings; pydantic checks them, mypy cannot see them

        def __getattr__(self, name: str) -> Any: ...


_run_fields: dict[str, Any] = dict(
    name=(str, Field("", max_length=128, pattern=NO_NUL)),
    maze=(
        setting_fields.choice_type(maze_mod.SHIPPED),
        Field(STUDY["maze"].default, description="a shipped layout (ignored with layout)"),
    ),
    layout=(
        str | None,
        Field(None, max_length=MAX_LAYOUT_CHARS, pattern=NO_NUL, description="an uploaded ASCII layout"),
    ),
    analysis_id=(
        str | None,
        Field(
            None,
            max_length=32,
            pattern=NO_NUL,
            description="whose demonstrations to use; none: the scripted demonstrator",
        ),
    ),
    conditions=setting_fields.field(STUDY["conditions"], item=Kind),
    demos=setting_fields.field(
        STUDY["demos"],
        optional=True,
        description=f"{STUDY['demos'].help} Null: {', '.join(map(str, STUDY['demos'].default))} with the scripted "
        "demonstrator, all the analysis' successful demonstrations with an analysis.",
    ),
    radii=setting_fields.field(
        STUDY["radii"],
        optional=True,
        description=f"{STUDY['radii'].help} Null: the analysis' radii, or "
        f"{', '.join(f'{r:g}' for r in STUDY['radii'].default)} without one.",
    ),
    fig6_radius=setting_fields.field(
        STUDY["fig6_radius"],
        optional=True,
        description=f"{STUDY['fig6_radius'].help} Null: {STUDY['fig6_radius'].default:g} if it is one of the radii, "
        "else the first radius.",
    ),
    fig7_demos=setting_fields.field(STUDY["fig7_demos"], optional=True),
    **{name: setting_fields.field(LEARNING[name]) for name in ("runs", "episodes", "alpha", "gamma", "epsilon")},
    **{name: setting_fields.field(SCALE[name]) for name in ("scale", "offset")},
    seed=setting_fields.field(LEARNING["seed"], description=f"{LEARNING['seed'].help} It also seeds the demonstrator."),
    beacon_seed=setting_fields.field(STUDY["beacon_seed"]),
    beacon_draws=setting_fields.field(STUDY["beacon_draws"]),
    max_steps=setting_fields.field(LEARNING["max_steps"]),
    baseline=setting_fields.field(STUDY["baseline"]),
    **AGENT_FIELDS,
)
_RunFields: Any = create_model("RunIn", **_run_fields)


class RunIn(_RunFields):
    """A learning run: the maze, the demonstrations (an analysis or the scripted demonstrator), the conditions
    and the learning settings (the CLI's reproduce flags, with the server's limits on one request)."""

    if TYPE_CHECKING:  # the fields are generated from the settings; pydantic checks them, mypy cannot see them

        def __getattr__(self, name: str) -> Any: ...


class SweepIn(BaseModel):
    """A sweep: a base run (``POST /api/runs``'s body) and either a grid (setting -> values; every combination
    is a cell) or an explicit list of cells (setting -> value). Any run setting may vary by its field name
    (``scale``, ``alpha``, ``distance_unit``, ``maze``, ``radius`` = one counting radius ...); a list setting's
    value is a list."""

    name: str = Field("", max_length=128, pattern=NO_NUL)
    base: RunIn = Field(default_factory=lambda: RunIn())
    grid: dict[Annotated[str, Field(max_length=64)], Annotated[list[Any], Field(max_length=200)]] | None = Field(
        None, max_length=20, description="setting -> its values; every combination is a cell (at most 200)"
    )
    cells: list[dict[Annotated[str, Field(max_length=64)], Any]] | None = Field(
        None, max_length=200, description="the cells, each setting -> value (instead of a grid)"
    )


# --- responses -----------------------------------------------------------------------------------------------


class JobOut(BaseModel):
    """A job's status and progress. ``runs_*`` and ``episodes_*`` only for runs."""

    id: str
    kind: JobKind
    status: JobStatus
    done: int
    total: int
    progress: float
    stage: str | None
    attempts: int
    eta_s: float | None
    error: str | None
    result: dict[str, Any]
    links: dict[str, str]
    created_at: str | None
    started_at: str | None
    finished_at: str | None
    idempotency_key: str | None
    runs_total: int | None = Field(None, description="runs only: runs over all conditions")
    episodes_total: int | None = Field(None, description="runs only: run-episodes over all conditions")
    runs_done: int | None = Field(None, description="runs only")
    episodes_done: int | None = Field(None, description="runs only")


class JobList(BaseModel):
    total: int
    items: list[JobOut]


class AnalysisOut(BaseModel):
    """An analysis with its result: per radius (``"2"``) the counts, beacons, coefficients and R^2."""

    id: str
    name: str
    params: dict[str, Any]
    job: JobOut | None
    created_at: str | None
    result: dict[str, Any] | None
    withdrawn: dict[str, Any] | None = Field(
        None, description="set when built on withdrawn data (docs/curation.md): episodes, withdrawals"
    )


class RadiusSummary(BaseModel):
    coefficients: list[float]
    r2: float
    demos: int


class AnalysisListItem(BaseModel):
    """An analysis in a list: the number of its demonstrations instead of their ids, a summary per radius."""

    id: str
    name: str
    params: dict[str, Any]
    job: JobOut | None
    created_at: str | None
    demonstrations: int
    summary: dict[str, RadiusSummary] | None
    withdrawn: dict[str, Any] | None = Field(
        None, description="set when built on withdrawn data (docs/curation.md): episodes, withdrawals"
    )


class AnalysisList(BaseModel):
    total: int
    items: list[AnalysisListItem]


class RunOut(BaseModel):
    id: str
    name: str
    analysis_id: str | None
    params: dict[str, Any]
    """The run's settings (``config``), its analysis and the number of its demonstrations (null: the bot's)."""
    job: JobOut | None
    created_at: str | None
    has_results: bool
    partial: bool
    withdrawn: dict[str, Any] | None = Field(
        None, description="set when built on withdrawn data (docs/curation.md): episodes, withdrawals"
    )


class RunList(BaseModel):
    total: int
    items: list[RunOut]


class ResultsDocument(BaseModel):
    """``results.json`` (docs/formats.md); ``partial`` is true while the run is still going."""

    config: dict[str, Any]
    maze: dict[str, Any]
    demonstrations: dict[str, Any]
    analyses: list[dict[str, Any]]
    conditions: list[dict[str, Any]]
    timing: dict[str, Any]
    scorecard: Annotated[dict[str, Any] | None, Field(description="the transfer scorecard (docs/formats.md)")] = None
    partial: Annotated[bool | None, Field(description="present (true) only in a partial document")] = None


class SweepCellOut(BaseModel):
    """One cell: its settings, ``status`` (pending, running, done), its scorecard summary and run once done."""

    key: str
    settings: dict[str, Any]
    status: Literal["pending", "running", "done"]
    summary: dict[str, Any] | None
    run_id: str | None
    finished_at: str | None
    links: dict[str, str]


class SweepOut(BaseModel):
    """A sweep: its settings (``base`` config, ``grid`` or ``cells``), its job and its cells."""

    id: str
    name: str
    params: dict[str, Any]
    job: JobOut | None
    created_at: str | None
    cells_done: int
    cells_total: int
    cells: list[SweepCellOut] | None = None
    withdrawn: dict[str, Any] | None = Field(
        None, description="set when built on withdrawn data (docs/curation.md): episodes, withdrawals"
    )


class SweepList(BaseModel):
    total: int
    items: list[SweepOut]
