"""How a row records its capability model: a nullable text column holding the model's stored
form (:func:`swarmatlas.capability.resolve.model_ref` as JSON: ``"three-types"`` or a model's
JSON object); NULL is the paper's model, so every row written before models existed reads as
``paper``.

The column stores the reference, never a guess from the genome (a genome is only meaningful
with its model: two-sensor and the paper both have 9 genes).
"""

from __future__ import annotations

import json
from typing import Any

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model
from swarmatlas.errors import ConflictError, InvalidInputError


def encode_model(model: CapabilityModel | None) -> str | None:
    """The column's value for ``model``: None for the paper's preset (and None), else the JSON
    text of its reference (sorted keys, so equal models store equal text)."""
    if model is None:
        return None
    ref = model_ref(model)
    if ref == PAPER_MODEL.name:
        return None
    return json.dumps(ref, sort_keys=True, separators=(",", ":"))


def decode_model(text: str | None) -> CapabilityModel:
    """The model a column's value names (None: the paper's).

    Raises:
        ConflictError: the stored value is not a model this server knows (a row written by a
            newer SwarmAtlas, or edited by hand): the row is kept as it is, never read as paper.
    """
    if text is None or text == "":
        return PAPER_MODEL
    try:
        ref: Any = json.loads(text)
        return resolve_model(ref)
    except (ValueError, InvalidInputError) as exc:
        raise ConflictError(
            f"a stored capability model cannot be read ({exc}): {text[:200]}"
        ) from None


def ref_of(text: str | None) -> str | dict[str, Any]:
    """The stored reference as JSON data (``"paper"`` for NULL): what an export writes."""
    return model_ref(decode_model(text))
