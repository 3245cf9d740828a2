"""The study layer's vocabulary: one typed model per thing that crosses a boundary.

The request schemas (what a researcher may send, with every constraint) are in
:mod:`swarmatlas.api.study_schemas`; these are what the server answers, exported through OpenAPI
into ``frontend/src/api/schema.d.ts``. Positions and condition indices are 0-based, like every
index of the API: ``position`` is the place in a participant's order, ``condition`` the index
into the study's ``conditions``.
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field

from swarmatlas.sessions.vocabulary import Mode

#: ``fixed``: every participant does the conditions in the order given; ``counterbalanced``:
#: participant k follows row k (mod the rows) of a balanced Latin square.
Order = Literal["fixed", "counterbalanced"]
#: Where a participant is: reading the ``instructions`` of the next condition, ``working`` on
#: it, answering its ``questionnaire``, or ``done`` with the study.
Stage = Literal["instructions", "working", "questionnaire", "done"]
#: Why a condition ended: the participant chose to move on, the budget (generations / pages,
#: or the last one of the session) was used, or its minutes were over.
EndReason = Literal["participant", "budget", "time"]


class BudgetPublic(BaseModel):
    """How much of a condition a participant gets; unset parts do not limit."""

    generations: int | None = Field(default=None, description="HIL-NS, Swarm Chemistry")
    pages: int | None = Field(default=None, description="HIL-Rand")
    minutes: float | None = Field(default=None, description="from the first shown generation")


class LikertItemPublic(BaseModel):
    kind: Literal["likert"] = "likert"
    id: str
    text: str
    scale: int = Field(description="answers are the integers 1..scale")
    low: str = Field(description="what 1 means")
    high: str = Field(description="what scale means")
    required: bool


class FreeTextItemPublic(BaseModel):
    kind: Literal["free-text"] = "free-text"
    id: str
    text: str
    required: bool
    max_length: int


QuestionItemPublic = Annotated[LikertItemPublic | FreeTextItemPublic, Field(discriminator="kind")]


class QuestionnairePublic(BaseModel):
    items: list[QuestionItemPublic]


class ConditionPublic(BaseModel):
    """One condition of a study as stored: the session options have every default filled in."""

    index: int
    title: str
    mode: Mode
    options: dict[str, Any] = Field(description="the session options (seed, run size, mode's)")
    budget: BudgetPublic
    questionnaire: QuestionnairePublic | None
    vary_seed: bool = Field(description="participant k's session seed is the options' seed + k")


class StudyPublic(BaseModel):
    id: int
    name: str
    instructions: str = Field(description="markdown, shown before each condition")
    order: Order
    conditions: list[ConditionPublic]
    labels: list[str] = Field(description="the labels each participant's taxonomy starts with")
    show_gallery: bool = Field(description="participants may look at the paper's gallery")
    own_suggestions: bool = Field(
        description="label suggestions drawn from the participant's own labels are on"
    )
    created_at: datetime
    participants: int
    finished: int = Field(description="participants who finished every condition")


class ParticipantPublic(BaseModel):
    """A participant as the researcher sees them (never their token)."""

    id: int
    study_id: int
    code: str = Field(description="the participant's pseudonym in results and exports")
    number: int = Field(description="0-based, in order of creation")
    order: list[int] = Field(description="the conditions in the order this participant does them")
    created_at: datetime
    joined_at: datetime | None
    revoked: bool
    revoked_at: datetime | None
    stage: Stage
    position: int = Field(description="the place in the order now (= total when done)")
    done: int = Field(description="conditions finished (questionnaire answered)")
    total: int
    session_id: int | None = Field(description="the session of the condition in progress")


class ParticipantLink(BaseModel):
    """A new participant link; the token is shown once and only its hash is kept."""

    participant_id: int
    code: str
    token: str = Field(description="the participant's secret (256 random bits, URL-safe)")
    url: str = Field(description="the link to hand out: <base>/join/<code>#<token>")


class BudgetUse(BaseModel):
    """How much of the condition in progress is used."""

    generations_used: int | None = Field(description="generations seen (HIL-NS) or made")
    generations_limit: int | None
    pages_used: int | None
    pages_limit: int | None
    started_at: datetime | None = Field(description="when the first generation was shown")
    deadline: datetime | None = Field(description="started_at + the budget's minutes")
    remaining_s: float | None = Field(description="seconds left before the deadline")
    reached: bool = Field(description="the budget (or the session's last generation) is used")
    time_up: bool
    why: str | None = Field(description="a sentence saying what was used up")


class ConditionState(BaseModel):
    """One condition in a participant's order."""

    position: int
    condition: int
    title: str
    mode: Mode
    budget: BudgetPublic
    status: Literal["pending", "current", "done"]
    session_id: int | None
    finished_at: datetime | None
    end_reason: EndReason | None
    answered: bool
    has_questionnaire: bool


class ParticipantState(BaseModel):
    """``GET /api/me``: where the participant is in their study."""

    study_id: int
    study_name: str
    instructions: str
    code: str
    stage: Stage
    position: int
    total: int
    conditions: list[ConditionState] = Field(description="in this participant's order")
    current: ConditionState | None = Field(description="the condition at position (not done)")
    use: BudgetUse | None = Field(description="stage working: the budget used so far")
    questionnaire: QuestionnairePublic | None = Field(description="stage questionnaire: its items")
    taxonomy_id: int = Field(description="the participant's own taxonomy for this study")
    show_gallery: bool
    own_suggestions: bool


# --- results ---------------------------------------------------------------------------------


class Stat(BaseModel):
    """Mean and standard error (sample std / sqrt(n); 0 for n = 1; null for n = 0)."""

    n: int
    mean: float | None
    se: float | None


class ParticipantResult(BaseModel):
    participant_id: int
    code: str
    position: int = Field(description="where in this participant's order the condition came")
    session_id: int
    finished: bool
    distinct_behaviours: int = Field(description='distinct labels saved, except "Random"')
    labels: list[str]
    time_on_task_s: float | None = Field(description="first shown generation to the end")
    decisions: int = Field(
        description='decisions made: logged events except "shown" (a save with its label: one)'
    )
    decisions_per_minute: float | None


class LabelAgreement(BaseModel):
    """One behaviour (label, compared case-insensitively) and who found it."""

    label: str
    participants: list[str] = Field(description="codes of the participants who saved it")
    share: float = Field(description="of the condition's finished participants")


class PairOverlap(BaseModel):
    a: str
    b: str
    shared: int = Field(description="behaviours (labels) both found")
    union: int
    jaccard: float | None = Field(description="shared / union; null when neither found any")


class ConditionResults(BaseModel):
    """A condition's results; the statistics are over the participants who finished it."""

    condition: int
    title: str
    mode: Mode
    started: int
    finished: int
    participants: list[ParticipantResult]
    distinct_behaviours: Stat
    time_on_task_s: Stat
    decisions_per_minute: Stat
    labels: list[LabelAgreement] = Field(description="most often found first")
    overlap: list[PairOverlap] = Field(description="every pair of finished participants")
    mean_jaccard: float | None


class StudyResults(BaseModel):
    study_id: int
    name: str
    participants: int
    finished: int
    conditions: list[ConditionResults]
