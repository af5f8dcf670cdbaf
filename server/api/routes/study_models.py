"""What the studies and participants routes take and answer, as pydantic models (docs/studies.md).

Every field is bounded and checked here, so that a bad study or a bad join is a 422 before any route logic runs.
"""

from __future__ import annotations

import unicodedata
from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, HttpUrl, StrictBool, model_validator

SLUG = r"^[a-z0-9](?:[a-z0-9-]{0,62}[a-z0-9])?$"
PARAM_NAME = r"^[A-Za-z][A-Za-z0-9_]{0,31}$"
PANEL_ID = r"^[A-Za-z0-9_-]{1,64}$"
"""A panel id (Prolific's are 24 hex characters; MTurk's and SONA's are alphanumeric too)."""
CODE = r"^[A-Za-z0-9_-]{1,128}$"


def _printable(value: str) -> str:
    if any(unicodedata.category(c) == "Cs" for c in value):  # a lone surrogate: no database can store it
        raise ValueError("unpaired surrogates are not allowed")
    return value


TEXT_CHARS = r"^[^\x00-\x08\x0b\x0c\x0e-\x1f\x7f]*$"
"""Text: no control characters but tab, newline and carriage return (the consent text has paragraphs)."""
LINE_CHARS = r"^[^\x00-\x1f\x7f-\x9f]*$"
"""One line (a name): no control characters at all."""
Printable = Annotated[str, Field(pattern=TEXT_CHARS), AfterValidator(_printable)]
Line = Annotated[str, Field(pattern=LINE_CHARS), AfterValidator(_printable)]
Url = Annotated[HttpUrl, Field(max_length=2048)]


class Strict(BaseModel):
    """No unknown fields; booleans are :data:`StrictBool` (``0`` is not ``false``)."""

    model_config = ConfigDict(extra="forbid")


class CompletionRule(Strict):
    """What completes a participant, counted by the server from their stored episodes and games."""

    min_successes: int | None = Field(None, ge=1, le=100_000, description="successful episodes (tubes passed)")
    min_play_minutes: float | None = Field(None, gt=0, le=600, description="minutes of stored play")
    combine: Literal["all", "any"] = Field("all", description="all: every part must hold; any: one is enough")

    @model_validator(mode="after")
    def _one_part(self) -> CompletionRule:
        if self.min_successes is None and self.min_play_minutes is None:
            raise ValueError("the rule needs min_successes, min_play_minutes or both")
        return self


class Outcome(Strict):
    """A code the participant is shown (and pastes into the panel) and/or a URL they are sent on to."""

    code: str | None = Field(None, pattern=CODE)
    url: Url | None = None


class PanelParams(Strict):
    """The URL parameter names that carry the panel's ids (defaults: Prolific's)."""

    participant: str = Field("PROLIFIC_PID", pattern=PARAM_NAME)
    study: str = Field("STUDY_ID", pattern=PARAM_NAME)
    session: str = Field("SESSION_ID", pattern=PARAM_NAME)


class Inactivity(Strict):
    """When a participant counts as idle, and when that (or time) screens them out."""

    idle_seconds: int = Field(60, ge=5, le=3600, description="no game running and no episode stored this long")
    max_idle_strikes: int | None = Field(None, ge=1, le=100, description="idle stretches that screen out")
    max_minutes: float | None = Field(None, gt=0, le=1440, description="minutes after consent to meet the rule")


class StudyIn(Strict):
    slug: str = Field(pattern=SLUG, description="the study link's part: /study/<slug> (a-z, 0-9, -)")
    name: Line = Field(min_length=1, max_length=128)
    consent_text: Printable = Field(min_length=1, max_length=20_000, description="version 1 of the consent text")
    rule: CompletionRule
    completion: Outcome
    screen_out: Outcome = Outcome()
    participant_cap: int | None = Field(None, ge=1, le=1_000_000)
    panel_required: StrictBool = True
    panel_params: PanelParams = PanelParams()
    inactivity: Inactivity = Inactivity()
    open: StrictBool = True

    @model_validator(mode="after")
    def _completion_says_something(self) -> StudyIn:
        if self.completion.code is None and self.completion.url is None:
            raise ValueError("completion needs a code, a url or both")
        p = self.panel_params
        if len({p.participant, p.study, p.session}) != 3:
            raise ValueError("panel_params: the three parameter names must differ")
        return self


class StudyPatch(Strict):
    open: StrictBool | None = None
    participant_cap: int | None = Field(None, ge=1, le=1_000_000)
    clear_cap: StrictBool = Field(False, description="true: no cap any more")


class ConsentIn(Strict):
    text: Printable = Field(min_length=1, max_length=20_000)


class ConsentOut(BaseModel):
    version: int
    text: str
    created_at: str | None


class ConsentVersions(BaseModel):
    current: int
    versions: list[ConsentOut]


class RuleOut(BaseModel):
    min_successes: int | None
    min_play_minutes: float | None
    combine: str


class OutcomeOut(BaseModel):
    code: str | None
    url: str | None


class StudyOut(BaseModel):
    slug: str
    name: str
    open: bool
    link: str = Field(description="the study link with Prolific-style placeholders for the panel ids")
    consent: ConsentOut
    rule: RuleOut
    completion: OutcomeOut
    screen_out: OutcomeOut
    participant_cap: int | None
    panel_required: bool
    panel_params: dict[str, str]
    inactivity: dict[str, float | int | None]
    participants: dict[str, int] = Field(description="participants by status")
    created_at: str | None


class StudyList(BaseModel):
    items: list[StudyOut]


class StudyPublic(BaseModel):
    """What the study page may know before consent: no codes, no participants."""

    slug: str
    name: str
    open: bool
    full: bool
    consent: ConsentOut
    rule: RuleOut
    panel_required: bool
    panel_params: dict[str, str]
    idle_seconds: int
    max_minutes: float | None


class PanelIds(Strict):
    participant: str | None = Field(None, max_length=200)
    study: str | None = Field(None, max_length=200)
    session: str | None = Field(None, max_length=200)


class JoinIn(Strict):
    panel: PanelIds = PanelIds()
    consent_version: int = Field(ge=1, le=1_000_000, description="the version the participant accepted")


class PlaySessionOut(BaseModel):
    session_id: str
    token: str = Field(description="Opens /api/play?v=2&session=<id>&token=<token>; shown only once")
    player: str
    source: str
    play_path: str
    tick_rate: float


class ProgressOut(BaseModel):
    games: int
    episodes: int
    successes: int
    play_seconds: float
    fraction: float = Field(description="0..1 towards the completion rule (1: met)")


class ParticipantOut(BaseModel):
    """A participant's own view: their status, the server's count, and their code once they have one."""

    participant_id: str
    study: str
    status: str
    panel_id: str
    consent_version: int
    consented_at: str | None
    progress: ProgressOut
    rule: RuleOut
    rule_met: bool
    idle_strikes: int
    seconds_left: float | None = Field(description="before the time limit screens out (null: no limit)")
    completion: OutcomeOut | None = Field(description="once completed")
    screen_out: OutcomeOut | None = Field(description="once screened out")
    screen_out_reason: str | None


class Joined(ParticipantOut):
    token: str = Field(description="the participant token (Authorization: Bearer); shown only once")
    resumed: bool = Field(description="true: this panel id had joined before (a new token replaces the old)")
    session: PlaySessionOut


class ParticipantRow(BaseModel):
    participant_id: str
    panel: str = Field(description="the panel id's SHA-256 prefix, or the id itself with reveal=true")
    status: str
    consent_version: int
    consented_at: str | None
    completed_at: str | None
    seconds_to_complete: float | None
    screen_out_reason: str | None
    idle_strikes: int
    games: int
    episodes: int
    successes: int
    play_seconds: float
    outcomes: list[int] = Field(description="success (1/0) of each stored episode, oldest first")


class ParticipantTable(BaseModel):
    study: str
    counts: dict[str, int]
    hashed: bool
    items: list[ParticipantRow]
