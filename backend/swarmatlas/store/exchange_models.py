"""The capability model in exports and imports (:mod:`swarmatlas.store.exchange`).

Every exported discovery names its model (``"model"``: the preset's name, ``"paper"`` too, or a
user's model as its JSON object) and its whole counts per type (``"counts"``); a taxonomy export
lists the models its discoveries use (``"models"``). An import reads a record without
``"model"`` as the paper's (every file written before models existed); an unknown preset or a
definition that is not a model is an error naming ``<where>.model``, and the genome must be valid
under its own model (the error names the discovery and the gene). A genome is never re-read
under another model.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError, agent_counts, validate_genome
from swarmatlas.store.errors import StoreError
from swarmatlas.store.model_column import decode_model
from swarmatlas.store.models import Discovery


def discovery_model(disc: Discovery) -> CapabilityModel:
    """The model a stored discovery was saved under (NULL: the paper's)."""
    return decode_model(disc.model)


def counts_of(model: CapabilityModel, genome: list[float], n_agents: int) -> list[int]:
    """``[M]`` whole counts of a genome at ``n_agents`` (the paper's model keeps its N an
    option, so its counts are the paper's rule at that N)."""
    if model.is_paper:
        return list(agent_counts(float(genome[8]), int(n_agents)))
    return [int(c) for c in model.counts(np.asarray(genome, dtype=np.float64))]


def record_fields(disc: Discovery) -> dict[str, Any]:
    """What an exported record says of its model: ``model`` (its reference), ``counts`` [M],
    and ``n_a`` / ``n_b`` (types A and B; null for a model without a type B)."""
    model = discovery_model(disc)
    counts = counts_of(model, list(disc.genome), disc.n_agents)
    return {
        "model": model_ref(model),
        "counts": counts,
        "n_a": counts[0],
        "n_b": counts[1] if len(counts) > 1 else None,
    }


def models_used(records: list[dict[str, Any]]) -> list[str | dict[str, Any]]:
    """The distinct ``model`` references of exported records, first use first."""
    seen: dict[str, str | dict[str, Any]] = {}
    for rec in records:
        ref = rec.get("model", PAPER_MODEL.name)
        seen.setdefault(json.dumps(ref, sort_keys=True), ref)
    return list(seen.values())


def check_model_and_genome(rec: dict[str, Any], where: str) -> tuple[CapabilityModel, list[float]]:
    """The record's model (absent or null: the paper's) and its genome checked under it.

    Raises:
        StoreError: ``<where>.model`` is not a preset name or a model's JSON, or the genome is
            not valid under that model (the message names the discovery and the gene).
    """
    try:
        model = resolve_model(rec.get("model"), field=f"{where}.model")
    except InvalidInputError as exc:
        text = str(exc) if str(exc).startswith(f"{where}.model") else f"{where}.model: {exc}"
        raise StoreError(text, field=exc.field or f"{where}.model") from None
    try:
        if model.is_paper:  # exactly the check an import made before models existed
            genome = validate_genome(rec.get("genome"))  # type: ignore[arg-type]
        else:
            genome = model.validate_genome(rec.get("genome"))
    except GenomeError as exc:
        under = "" if model.is_paper else f" (model {model.name!r})"
        raise StoreError(f"{where}.genome{under}: {exc}", field=f"{where}.genome") from None
    return model, [float(x) for x in genome]


def check_agents(model: CapabilityModel, n_agents: int, where: str) -> None:
    """A model other than the paper's fixes its N: the record's n_agents must be it."""
    if not model.is_paper and n_agents != model.n_agents:
        raise StoreError(
            f"{where}.n_agents must be {model.n_agents} (the N of model {model.name!r}), "
            f"got {n_agents}",
            field=f"{where}.n_agents",
        )
