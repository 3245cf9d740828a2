"""Request schemas of studies: the definition a researcher sends, and a participant's answers.

Every constraint is in the schema: a condition's ``options`` are exactly the session options of
its mode (the ``POST /api/sessions`` fields without ``mode`` and ``taxonomy_id``, with the same
bounds and the paper's defaults), its ``budget`` the limits that mode has. The one rule a
schema cannot state: two questionnaire items of a condition may not share an ``id`` (a 422
naming the item). ``swarmatlas study create FILE.json`` reads the same schema.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import AfterValidator, Field, StrictBool, create_model

from swarmatlas.api.fields import NOT_BLANK, JsonNumber, Label, Name, Strict, _valid_text
from swarmatlas.api.schemas import SessionBase
from swarmatlas.capability.resolve import resolve_model
from swarmatlas.config import LIMITS
from swarmatlas.sessions.mode_options import MODE_OPTIONS
from swarmatlas.sessions.vocabulary import Mode

#: At most this many conditions a study, items a questionnaire.
MAX_CONDITIONS = 12
MAX_ITEMS = 50
MAX_ANSWER = 5000


def _options_model(mode: Mode, name: str) -> Any:
    """The session options of ``mode`` (its options model) without ``suggestions`` (the study's
    ``own_suggestions`` and ``show_gallery`` decide it for every condition), with the ``seed``
    a create request has; ``taxonomy_id`` is not one (a participant's sessions save into the
    participant's own taxonomy)."""
    seed = SessionBase.model_fields["seed"]
    fields: dict[str, Any] = {"seed": (seed.annotation, seed)}
    for key, info in MODE_OPTIONS[mode].model_fields.items():
        if key != "suggestions":
            fields[key] = (info.annotation, info)
    model = create_model(name, __base__=Strict, **fields)
    model.__doc__ = f"The session options of a {mode} condition (as POST /api/sessions takes)."
    return model


HilNsOptions = _options_model(Mode.HIL_NS, "HilNsOptions")
ChemistryOptions = _options_model(Mode.SWARM_CHEMISTRY, "ChemistryOptions")
HilRandOptions = _options_model(Mode.HIL_RAND, "HilRandOptions")
GuidedOptions = _options_model(Mode.GUIDED, "GuidedConditionOptions")

Text = Annotated[
    str,
    Field(min_length=1, max_length=500, pattern=NOT_BLANK),
    AfterValidator(_valid_text),
]
ShortText = Annotated[str, Field(max_length=80), AfterValidator(_valid_text)]
ItemId = Annotated[
    str,
    Field(
        min_length=1,
        max_length=40,
        pattern=r"^[A-Za-z][A-Za-z0-9_-]*$",
        description="a name for the item's column in the export; default q1, q2, ... by position",
    ),
]
Minutes = Annotated[
    float, Field(gt=0, le=600, description="minutes from the first shown generation"), JsonNumber
]
Generations = Annotated[int, Field(ge=1, le=LIMITS.generations[1]), JsonNumber]
Pages = Annotated[int, Field(ge=1, le=LIMITS.samples[1]), JsonNumber]


class GenerationsBudget(Strict):
    """HIL-NS: generations seen (at most the session's ``generations``); Swarm Chemistry:
    generations made (the first one included); Guided: rounds seen (at most its ``rounds``)."""

    generations: Generations | None = None
    minutes: Minutes | None = None


class PagesBudget(Strict):
    """HIL-Rand: pages seen (at most the session's pages)."""

    pages: Pages | None = None
    minutes: Minutes | None = None


class LikertItem(Strict):
    kind: Literal["likert"]
    id: ItemId | None = None
    text: Text
    scale: Annotated[int, Field(ge=2, le=11), JsonNumber] = Field(
        default=5, description="answers are 1..scale"
    )
    low: ShortText = Field(default="", description="what 1 means, e.g. 'not at all'")
    high: ShortText = Field(default="", description="what scale means, e.g. 'very much'")
    required: StrictBool = True


class FreeTextItem(Strict):
    kind: Literal["free-text"]
    id: ItemId | None = None
    text: Text
    required: StrictBool = False
    max_length: Annotated[int, Field(ge=1, le=MAX_ANSWER), JsonNumber] = 2000


class QuestionnaireCreate(Strict):
    """Asked after the condition; each item's answer becomes a column of the export."""

    items: Annotated[
        list[Annotated[LikertItem | FreeTextItem, Field(discriminator="kind")]],
        Field(min_length=1, max_length=MAX_ITEMS),
    ]


Title = Annotated[
    str, Field(min_length=1, max_length=80, pattern=NOT_BLANK), AfterValidator(_valid_text)
]
VarySeed = Annotated[
    StrictBool,
    Field(description="participant k's session seed is the options' seed + k (default: the same)"),
]


class HilNsCondition(Strict):
    mode: Literal[Mode.HIL_NS]
    title: Title | None = Field(default=None, description="default: the mode's name")
    options: HilNsOptions = Field(default_factory=HilNsOptions)  # type: ignore[valid-type]
    budget: GenerationsBudget = Field(default_factory=GenerationsBudget)
    questionnaire: QuestionnaireCreate | None = None
    vary_seed: VarySeed = False


class ChemistryCondition(Strict):
    mode: Literal[Mode.SWARM_CHEMISTRY]
    title: Title | None = Field(default=None, description="default: the mode's name")
    options: ChemistryOptions = Field(default_factory=ChemistryOptions)  # type: ignore[valid-type]
    budget: GenerationsBudget = Field(default_factory=GenerationsBudget)
    questionnaire: QuestionnaireCreate | None = None
    vary_seed: VarySeed = False


class HilRandCondition(Strict):
    mode: Literal[Mode.HIL_RAND]
    title: Title | None = Field(default=None, description="default: the mode's name")
    options: HilRandOptions = Field(default_factory=HilRandOptions)  # type: ignore[valid-type]
    budget: PagesBudget = Field(default_factory=PagesBudget)
    questionnaire: QuestionnaireCreate | None = None
    vary_seed: VarySeed = False


class GuidedCondition(Strict):
    mode: Literal[Mode.GUIDED]
    title: Title | None = Field(default=None, description="default: the mode's name")
    options: GuidedOptions = Field(default_factory=GuidedOptions)  # type: ignore[valid-type]
    budget: GenerationsBudget = Field(
        default_factory=GenerationsBudget,
        description="generations: rounds seen (at most the session's rounds)",
    )
    questionnaire: QuestionnaireCreate | None = None
    vary_seed: VarySeed = False


ConditionCreate = Annotated[
    HilNsCondition | ChemistryCondition | HilRandCondition | GuidedCondition,
    Field(discriminator="mode"),
]


class StudyCreate(Strict):
    """A study: what participants read, the conditions they do, in which order."""

    name: Name
    instructions: Annotated[str, Field(max_length=20000), AfterValidator(_valid_text)] = Field(
        default="", description="markdown, shown before each condition"
    )
    order: Literal["fixed", "counterbalanced"] = Field(
        default="fixed", description="counterbalanced: rows of a balanced Latin square"
    )
    conditions: Annotated[list[ConditionCreate], Field(min_length=1, max_length=MAX_CONDITIONS)]
    labels: Annotated[list[Label], Field(max_length=LIMITS.labels_per_taxonomy)] | None = Field(
        default=None,
        description="the labels each participant's taxonomy starts with; none by default (the "
        "paper's labels only if listed here)",
    )
    show_gallery: StrictBool = Field(
        default=False, description="participants may look at the paper's gallery"
    )
    own_suggestions: StrictBool = Field(
        default=False,
        description="label suggestions drawn from the participant's own labels (never from the "
        "paper's gallery)",
    )


class ParticipantsCreate(Strict):
    count: Annotated[int, Field(ge=1, le=200), JsonNumber] = Field(
        description="participants to add (each gets a link)"
    )


AnswerValue = (
    Annotated[int, Field(ge=1, le=11), JsonNumber]
    | Annotated[str, Field(max_length=MAX_ANSWER), AfterValidator(_valid_text)]
)


class AnswersCreate(Strict):
    """The answers to the questionnaire of the condition just finished: item id -> an integer
    (Likert, 1..scale) or a text."""

    answers: Annotated[
        dict[Annotated[str, Field(min_length=1, max_length=40)], AnswerValue],
        Field(max_length=MAX_ITEMS),
    ]


def _model_agents(condition: Any, options: dict[str, Any]) -> None:
    """A condition's capability model other than the paper's fixes N: ``n_agents`` left out
    is the model's (an explicit different one is refused by the session checks)."""
    given = getattr(condition, "options", None)
    if given is None or "n_agents" in given.model_fields_set:
        return
    model = resolve_model(options.get("model"))
    if not model.is_paper:
        options["n_agents"] = model.n_agents


def study_fields(body: StudyCreate) -> dict[str, Any]:
    """The keyword arguments of :func:`swarmatlas.studies.definition.create_study` (each
    condition's options name its capability model, ``"paper"`` by default)."""
    data = body.model_dump(mode="json")
    for condition, stored in zip(body.conditions, data["conditions"], strict=True):
        _model_agents(condition, stored["options"])
        if stored["options"].get("vary_types") is False:  # definitions keep their bytes
            del stored["options"]["vary_types"]
    return {
        "name": data["name"],
        "instructions": data["instructions"],
        "order": data["order"],
        "conditions": data["conditions"],
        "labels": data["labels"],
        "show_gallery": data["show_gallery"],
        "own_suggestions": data["own_suggestions"],
    }
