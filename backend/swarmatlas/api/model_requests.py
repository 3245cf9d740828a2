"""A request's run under its capability model: the model read, the genome checked under it, N.

Every route that takes a genome and a ``model`` (the playground's simulations, saving a run as
a discovery) reads them here, so a bad value is a 422 naming the field the same way everywhere:
``model`` (or ``model.<path>``), ``genome`` (the message names the gene and what is allowed),
``n_agents`` (a model other than the paper's fixes its N).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from swarmatlas.capability import CapabilityModel
from swarmatlas.capability.model import TYPE_LETTERS
from swarmatlas.capability.resolve import model_summary, resolve_model, run_agents
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError, validate_genome
from swarmatlas.sessions.vocabulary import ModelSummary

#: Brown et al.'s five features, in the simulator's order (spec §6).
SWARM_FEATURES: tuple[str, ...] = (
    "speed",
    "angular_momentum",
    "radial_variance",
    "scatter",
    "group_rotation",
)


@dataclass(frozen=True)
class ModelRun:
    """A request's run, checked: its model, ``(L,)`` genome and agents."""

    model: CapabilityModel
    genome: list[float]
    n_agents: int


def checked_run(body: Any) -> ModelRun:
    """The model, genome and N of a request body with ``model``, ``genome`` and ``n_agents``
    (an ``n_agents`` the body did not set is the model's own N).

    Raises:
        InvalidInputError: ``field`` is ``model``, ``genome`` or ``n_agents``.
    """
    model = resolve_model(getattr(body, "model", None))
    try:
        if model.is_paper:
            genome = validate_genome(list(body.genome))
        else:
            genome = model.validate_genome(list(body.genome))
    except GenomeError as exc:
        under = "" if model.is_paper else f" under model {model.name!r}"
        raise InvalidInputError(f"genome{under}: {exc}", field="genome") from None
    explicit = body.n_agents if "n_agents" in body.model_fields_set else None
    n_agents = run_agents(model, explicit)
    return ModelRun(model, [float(x) for x in genome], n_agents)


def summary(model: CapabilityModel) -> ModelSummary:
    """The response form of :func:`~swarmatlas.capability.resolve.model_summary`."""
    return ModelSummary(**model_summary(model))


def feature_names(model: CapabilityModel) -> list[str]:
    """``[5 (M + 1)]`` names of a run's type-aware features: ``A.speed`` ... ``all.group_rotation``
    (type 0 first, the whole swarm's five last)."""
    groups = [*TYPE_LETTERS[: model.n_types], "all"]
    return [f"{group}.{name}" for group in groups for name in SWARM_FEATURES]
