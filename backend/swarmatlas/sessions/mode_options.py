"""The options of each session mode, typed once: every constraint and default in one model.

One model per mode (:data:`MODE_OPTIONS`) is what a session reads (``BaseSession.options``,
parsed once from the stored ``params`` when the row is loaded), what the API's create requests
are made of (``api/schemas.py``: a mode's ``XCreate`` is its options plus ``mode``, ``seed``
and ``taxonomy_id``), what a study condition's ``options`` are (``api/study_schemas.py``) and
what the studies read a budget from (``studies/progress.py``). Defaults come from
:data:`~swarmatlas.defaults.PAPER`, bounds from :data:`~swarmatlas.config.LIMITS`.

A new mode's options: a subclass of :class:`SessionOptions` here, one entry in
:data:`MODE_OPTIONS`, and its ``XCreate`` in ``api/schemas.py`` (``class XCreate(XOptions,
SessionBase)`` with its ``mode`` literal).
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from pydantic import Field, ValidationError, model_validator

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import resolve_model
from swarmatlas.defaults import PAPER
from swarmatlas.errors import ConflictError
from swarmatlas.sessions.fields import (
    Agents,
    Clustering,
    Flag,
    JsonNumber,
    ModelOption,
    Representation,
    Source,
    Steps,
    Strict,
    limited,
)
from swarmatlas.sessions.guided_options import (
    BLOCKS_PER_ROUND,
    DEFAULT_GUIDED_REPRESENTATION,
    LEGACY_BLOCKS_PER_ROUND,
    Block,
    BlocksPerRound,
    Chooser,
    PoolSize,
    Rounds,
    Tiles,
)
from swarmatlas.sessions.knowledge import SuggestionMode
from swarmatlas.sessions.vocabulary import Mode

SuggestionOption = SuggestionMode  # one vocabulary with the knowledge service
ShowOption = Literal["most-novel", "new-to-you"]
Population = Annotated[int, limited("population"), JsonNumber]
Samples = Annotated[int, limited("samples"), JsonNumber]
NoveltyK = Annotated[int, limited("novelty_k"), JsonNumber]


class SessionOptions(Strict):
    """What every mode takes: the capability model, the run size and the label suggestions on
    its tiles.

    ``model`` is kept in its stored form (a preset's name or a model's JSON); a model other
    than the paper's fixes N, so ``n_agents`` left out becomes the model's N (an explicit one
    that differs is refused when the session is made, naming ``n_agents``).
    """

    model: ModelOption = PAPER_MODEL.name
    n_agents: Agents = PAPER.n_agents
    steps: Steps = PAPER.steps
    suggestions: SuggestionOption = Field(
        default="prior",
        description='label suggestions on tiles: "prior" (the taxonomy\'s discoveries, the '
        'paper\'s gallery for labels that have none yet), "own" (the taxonomy only), "off"',
    )

    @model_validator(mode="after")
    def _model_agents(self) -> SessionOptions:
        capability = self.capability
        if not capability.is_paper and "n_agents" not in self.model_fields_set:
            self.n_agents = capability.n_agents
        return self

    @property
    def capability(self) -> CapabilityModel:
        """The capability model (already checked: a stored form reads back)."""
        return resolve_model(self.model)

    def stored(self) -> dict[str, Any]:
        """The ``params`` a session row stores: every option; ``model`` only when it is not the
        paper's, so a paper session's params keep the bytes they had before models existed."""
        exclude = {"model"} if self.model == PAPER_MODEL.name else None
        return self.model_dump(exclude=exclude)

    @property
    def space(self) -> str:
        """The representation its behaviour vectors (and its tiles' suggestions) are in."""
        return PAPER.representation


class HilNsOptions(SessionOptions):
    representation: Representation = PAPER.representation
    population: Population = PAPER.population
    generations: Annotated[int, limited("generations"), JsonNumber] = PAPER.generations
    novelty_k: NoveltyK | None = None
    top: Annotated[int, limited("top"), JsonNumber] = PAPER.top
    show: ShowOption = Field(
        default="most-novel",
        description='"most-novel": the paper\'s; "new-to-you": novel and far from everything '
        "shown so far",
    )
    learn_from_labels: Flag = Field(
        default=False,
        description="measure novelty in a metric learned from the taxonomy's labels (once it "
        'has 2 labels with 2 discoveries each) and hide what looks like "Random" discoveries',
    )

    @property
    def space(self) -> str:
        return self.representation


class ChemistryOptions(SessionOptions):
    vary_types: Flag = Field(
        default=False,
        description="let an Advance add or remove a type (Swarm Chemistry's species "
        "duplication and deletion): a child generation may live under the sibling model with "
        "one type more or fewer; refused for a model whose sensor sees one type only",
    )

    def stored(self) -> dict[str, Any]:
        """As every mode's, and ``vary_types`` only when set: a session without it keeps the
        params it had before the option existed."""
        out = super().stored()
        if not self.vary_types:
            out.pop("vary_types")
        return out


class HilRandOptions(SessionOptions):
    samples: Samples = PAPER.hil_rand_samples
    page_size: Annotated[int, limited("page_size"), JsonNumber] = PAPER.page_size

    @property
    def pages(self) -> int:
        """How many pages the samples fill (the last may be shorter)."""
        return -(-self.samples // self.page_size)


class AutomatedOptions(SessionOptions):
    source: Source = "novelty"
    representation: Representation = PAPER.representation
    clustering: Clustering = PAPER.clustering
    k: Annotated[int, limited("k"), JsonNumber] = Field(
        default=PAPER.clusters, description="clusters; at most samples"
    )
    samples: Samples = PAPER.random_samples
    population: Population = PAPER.population
    novelty_k: NoveltyK | None = None
    learn_from_labels: Flag = Field(
        default=False,
        description="allow re-clustering the archive in a metric learned from the labels",
    )

    @property
    def space(self) -> str:
        return self.representation


class GuidedOptions(SessionOptions):
    """Guided (:mod:`swarmatlas.sessions.guided`); ``block <= pool_size`` is checked when the
    session is made."""

    representation: Representation = DEFAULT_GUIDED_REPRESENTATION
    tiles: Tiles = PAPER.chemistry_tiles
    pool_size: PoolSize = 30_000
    block: Block = 500
    rounds: Rounds = 100
    chooser: Chooser = Field(
        default="typical",
        description='how a round is chosen: "typical" (the default: dense members far from '
        'what was seen) or "coverage" (one exemplar per region of the explored pool that '
        "nothing seen covers)",
    )
    blocks_per_round: BlocksPerRound = BLOCKS_PER_ROUND

    #: What a row stored before an option existed was made with, where that is not the
    #: option's default (it replays so): the schedule was two blocks a round.
    LEGACY: ClassVar[dict[str, Any]] = {"blocks_per_round": LEGACY_BLOCKS_PER_ROUND}

    @property
    def space(self) -> str:
        return self.representation


MODE_OPTIONS: dict[Mode, type[SessionOptions]] = {
    Mode.HIL_NS: HilNsOptions,
    Mode.SWARM_CHEMISTRY: ChemistryOptions,
    Mode.HIL_RAND: HilRandOptions,
    Mode.AUTOMATED: AutomatedOptions,
    Mode.GUIDED: GuidedOptions,
}


def stored_options(mode: Mode | str, params: dict[str, Any]) -> SessionOptions:
    """The typed options of a stored session row's ``params``.

    Keys that are not options of the mode are left in the row and not read here (the sweep's
    ``sweep`` identity); a missing option takes its default (rows written before it existed),
    or the value such rows were made with when that is not the default (a model's ``LEGACY``:
    Guided's ``blocks_per_round``); a value the model rejects is an error naming the field,
    never replaced by a default.

    Raises:
        ConflictError: ``mode`` is not a mode, or a stored value is not allowed (the row is as
            it is: a 409 names the option, its value and what is allowed).
    """
    try:
        model = MODE_OPTIONS[Mode(mode)]
    except ValueError:
        modes = ", ".join(m.value for m in Mode)
        raise ConflictError(
            f"a stored session's mode must be one of {modes}, got {mode!r}"
        ) from None
    known = {k: v for k, v in params.items() if k in model.model_fields}
    known = {**getattr(model, "LEGACY", {}), **known}
    try:
        return model.model_validate(known)
    except ValidationError as exc:
        err = exc.errors()[0]
        field = ".".join(str(p) for p in err["loc"]) or "params"
        raise ConflictError(
            f"stored option {field} of a {Mode(mode).value} session is {err['input']!r}: "
            f"{err['msg']}"
        ) from None
