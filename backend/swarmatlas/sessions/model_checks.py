"""What a session's capability model allows: its run size and the representations it can use.

- N: :func:`swarmatlas.capability.resolve.run_agents` (the paper's model keeps ``n_agents`` an
  option; every other model fixes its N: a different one is a 422 on ``n_agents``);
- ``vary_types`` (Swarm Chemistry): refused, naming it, where
  :func:`swarmatlas.search.chemistry_model.types_can_vary` gives a reason;
- representations: :mod:`swarmatlas.representations.models` says which fit a model; one that
  does not is a 422 on ``representation`` naming the ones it can use (one that fits but cannot
  be built on this server stays the 409 of :func:`swarmatlas.sessions.manager.check_options`).
"""

from __future__ import annotations

from typing import Any

from swarmatlas.capability import CapabilityModel
from swarmatlas.capability.resolve import run_agents
from swarmatlas.errors import InvalidInputError
from swarmatlas.representations import models as rep_models
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles
from swarmatlas.search.chemistry_model import types_can_vary


def usable_representations(
    model: CapabilityModel, weights: WeightFiles = DEFAULT_WEIGHTS
) -> list[dict[str, Any]]:
    """``[{"name", "available", "reason"}]``: every registered representation under ``model``
    (``available``: it fits the model and can be built here; ``reason`` says why, either way)."""
    return [
        {"name": fit.name, "available": bool(fit.available), "reason": fit.reason}
        for fit in rep_models.usable_representations(model, weights)
    ]


def check_model_options(options: Any, weights: WeightFiles = DEFAULT_WEIGHTS) -> None:
    """A session's options under its model: N (``n_agents``) and the representation (the
    paper's model: nothing new is checked, as before models existed)."""
    model: CapabilityModel = options.capability
    explicit = options.n_agents if "n_agents" in options.model_fields_set else None
    run_agents(model, explicit)
    if getattr(options, "vary_types", False):
        why = types_can_vary(model)
        if why is not None:
            raise InvalidInputError(
                f"vary_types cannot be true under model {model.name!r}: {why}", field="vary_types"
            )
        if model.is_paper and options.n_agents != model.n_agents:  # siblings fix N = 24
            raise InvalidInputError(
                f"vary_types needs the paper's n_agents {model.n_agents} (a type added or "
                f"removed gives a model of {model.n_agents} agents), got {options.n_agents}",
                field="n_agents",
            )
    if not model.is_paper:
        rep_models.check_usable(options.space, model, weights)
        if getattr(options, "learn_from_labels", False):  # the labels' vectors: paper runs
            raise InvalidInputError(
                f"learn_from_labels learns from the taxonomy's discoveries, runs of the "
                f"paper's model; it is false under model {model.name!r}",
                field="learn_from_labels",
            )
