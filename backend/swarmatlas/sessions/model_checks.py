"""What a session's capability model allows: its run size and the representations it can use.

- N: :func:`swarmatlas.capability.resolve.run_agents` (the paper's model keeps ``n_agents`` an
  option; every other model fixes its N: a different one is a 422 on ``n_agents``);
- representations: the representations layer's own list for a model
  (``representations.models.usable_representations``) where that module exists; otherwise the
  rule it states: every representation for the paper's model, the hand-crafted ones (which
  measure any M) for every other model. A representation a model cannot use is a 422 on
  ``representation`` that names the ones it can.
"""

from __future__ import annotations

import importlib
from typing import Any

from swarmatlas.capability import CapabilityModel
from swarmatlas.capability.resolve import run_agents
from swarmatlas.errors import InvalidInputError
from swarmatlas.representations import representation_names
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles

#: The representations that measure a run of any capability model (5 features per type + 5).
ANY_MODEL: tuple[str, ...] = ("handcrafted", "handcrafted-aware")


def _layer() -> Any:
    """The representations layer's per-model module, when this server has it."""
    try:
        return importlib.import_module("swarmatlas.representations.models")
    except ImportError:
        return None


def usable_representations(
    model: CapabilityModel, weights: WeightFiles = DEFAULT_WEIGHTS
) -> list[dict[str, Any]]:
    """``[{"name", "available", "reason"}]`` for every registered representation under
    ``model`` (``reason`` says why one cannot be used; None when it can)."""
    layer = _layer()
    if layer is not None and hasattr(layer, "usable_representations"):
        out = []
        for info in layer.usable_representations(model, weights):
            get = info.get if isinstance(info, dict) else lambda k, i=info: getattr(i, k, None)
            out.append(
                {"name": get("name"), "available": bool(get("available")), "reason": get("reason")}
            )
        return out
    rows = []
    for name in representation_names():
        ok = model.is_paper or name in ANY_MODEL
        reason = (
            None
            if ok
            else (
                f"{name} was trained on the paper's two-type runs; model {model.name!r} can use "
                f"{', '.join(ANY_MODEL)}"
            )
        )
        rows.append({"name": name, "available": ok, "reason": reason})
    return rows


def check_representation_for(
    model: CapabilityModel, representation: str, weights: WeightFiles = DEFAULT_WEIGHTS
) -> None:
    """Raise a 422 on ``representation`` when ``model`` cannot use it."""
    if model.is_paper:
        return
    rows = {r["name"]: r for r in usable_representations(model, weights)}
    row = rows.get(representation)
    if row is None or not row["available"]:
        can = [n for n, r in rows.items() if r["available"]]
        why = row["reason"] if row is not None and row["reason"] else "it is not registered"
        raise InvalidInputError(
            f"representation {representation!r} cannot be used with capability model "
            f"{model.name!r} ({why}); it can use {', '.join(can) or 'none'}",
            field="representation",
        )


def check_model_options(options: Any, weights: WeightFiles = DEFAULT_WEIGHTS) -> None:
    """A session's options under its model: N (``n_agents``) and the representation."""
    model: CapabilityModel = options.capability
    explicit = options.n_agents if "n_agents" in options.model_fields_set else None
    run_agents(model, explicit)
    check_representation_for(model, options.space, weights)
