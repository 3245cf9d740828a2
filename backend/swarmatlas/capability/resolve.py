"""One model value from what a caller gives (a preset name, a JSON object, a model), the run size
it implies, how it is stored and shown (a reference, a summary, a colour per type).

These are the functions every layer shares, so that the API, the CLI, the sessions and the
store read a model the same way:

- :func:`resolve_model` turns ``None`` / a preset name / a ``to_json`` dict / a model into a
  :class:`CapabilityModel` (``None`` is the paper's);
- :func:`model_ref` is what a store or an export writes: the preset's name when the model *is*
  that preset, else the model's JSON;
- :func:`run_agents` is the N a run uses: the paper's model keeps the paper's ``n_agents`` option
  (any N, as before this module existed); every other model fixes its own N;
- :func:`type_colours` is a colour per type: the paper's red and green for the paper's model (its
  pictures keep every byte), the Okabe-Ito colour-blind-safe colours for every other model.
"""

from __future__ import annotations

from typing import Any

from swarmatlas.capability.model import PAPER_MODEL, TYPE_LETTERS, CapabilityModel
from swarmatlas.capability.presets import PRESETS, get_model
from swarmatlas.errors import InvalidInputError

#: The paper's body colours of types A and B (render/gif.py's light theme).
PAPER_COLOURS: tuple[str, ...] = ("#e22828", "#1eaa46")
#: Okabe & Ito's colour-blind-safe colours, one per type for any model but the paper's:
#: vermillion, blue, bluish green, reddish purple.
OKABE_ITO: tuple[str, ...] = ("#d55e00", "#0072b2", "#009e73", "#cc79a7")


def resolve_model(value: Any, *, field: str = "model") -> CapabilityModel:
    """A model from ``None`` (the paper's), a preset name, a ``to_json`` dict or a model.

    Raises:
        InvalidInputError: an unknown name (the message lists the presets) or a dict that is
            not a model (``field`` the JSON path under ``field``).
    """
    if value is None:
        return PAPER_MODEL
    if isinstance(value, CapabilityModel):
        return value
    if isinstance(value, str):
        try:
            return get_model(value)
        except InvalidInputError as exc:
            raise InvalidInputError(str(exc), field=field) from None
    if isinstance(value, dict):
        try:
            return CapabilityModel.from_json(value)
        except InvalidInputError as exc:
            where = field if exc.field in (None, "") else f"{field}.{exc.field}"
            raise InvalidInputError(f"{field}: {exc}", field=where) from None
    raise InvalidInputError(
        f"{field} is a preset name ({', '.join(PRESETS)}) or a model as JSON, "
        f"got {type(value).__name__}",
        field=field,
    )


def preset_name(model: CapabilityModel) -> str | None:
    """The preset ``model`` equals (every value, the label too), or None."""
    preset = PRESETS.get(model.name)
    return model.name if preset is not None and preset == model else None


def model_ref(model: CapabilityModel) -> str | dict[str, Any]:
    """What is stored for ``model``: its preset's name, or its full JSON (a user's model)."""
    name = preset_name(model)
    return name if name is not None else model.to_json()


def run_agents(model: CapabilityModel, n_agents: int | None) -> int:
    """The agents a run under ``model`` uses: ``n_agents`` (default the paper's 24) for the
    paper's model, whose N stays an option; the model's own N for every other model, where an
    ``n_agents`` that differs is an error naming both."""
    if model.is_paper:
        return model.n_agents if n_agents is None else int(n_agents)
    if n_agents is not None and int(n_agents) != model.n_agents:
        raise InvalidInputError(
            f"n_agents is set by the capability model {model.name!r} (N = {model.n_agents}); "
            f"got {n_agents}: leave it out or give {model.n_agents}",
            field="n_agents",
        )
    return model.n_agents


def type_colours(model: CapabilityModel) -> tuple[str, ...]:
    """``(M,)`` ``#rrggbb`` colours, type 0 first (paper: red, green; else Okabe-Ito)."""
    if model.is_paper:
        return PAPER_COLOURS
    return OKABE_ITO[: model.n_types]


def model_summary(model: CapabilityModel) -> dict[str, Any]:
    """What a session, a tile or a discovery shows of its model (the legend's data).

    ``{"name", "preset" (bool), "digest", "n_types", "n_agents", "genome_length",
    "type_letters" [M], "type_colours" [M], "n_sensors"}``.
    """
    return {
        "name": model.name,
        "preset": preset_name(model) is not None,
        "digest": model.digest(),
        "n_types": model.n_types,
        "n_agents": model.n_agents,
        "genome_length": model.genome_length,
        "n_sensors": model.n_sensors,
        "type_letters": list(TYPE_LETTERS[: model.n_types]),
        "type_colours": list(type_colours(model)),
    }
