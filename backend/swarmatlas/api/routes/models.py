"""``GET /api/models``: the capability models a session, a run or a discovery can use.

Each preset with what a start form, the controller editor and a legend need: its summary
(``capability.resolve.model_summary``), a one-line title, its JSON definition, the gene names,
the wheel-speed range, the splits, the angle-gene values and which representations it can use
(``sessions.model_checks``). A user's own model is given as JSON wherever a model is taken.
"""

from __future__ import annotations

import math
from typing import Any

from fastapi import APIRouter
from pydantic import BaseModel, Field

from swarmatlas.api.deps import ServicesDep
from swarmatlas.capability import DEFAULT_MODEL, PRESETS, CapabilityModel
from swarmatlas.capability.resolve import model_summary
from swarmatlas.sessions.model_checks import usable_representations
from swarmatlas.sessions.vocabulary import ModelSummary

router = APIRouter(tags=["models"])


class ModelRepresentation(BaseModel):
    name: str
    available: bool = Field(description="sessions under this model can use it")
    reason: str | None = Field(description="why it cannot (null when it can)")


class ModelPublic(ModelSummary):
    """One capability model (``GET /api/models``)."""

    title: str = Field(description="one line: types, agents, sensors")
    definition: dict[str, Any] = Field(description="the model's JSON (CapabilityModel.to_json)")
    gene_names: list[str] = Field(description="[L] one name per gene")
    wheel_range: list[float] = Field(description="[min, max] of a wheel-speed gene")
    splits: list[list[int]] = Field(description="the whole counts per type the search draws")
    angle_values: list[float] = Field(description="the domain of an angle gene (radians)")
    representations: list[ModelRepresentation]


class ModelsPublic(BaseModel):
    default: str = Field(description="the model a request without one uses")
    models: list[ModelPublic]


def _sensor_text(model: CapabilityModel) -> str:
    parts = []
    for spec in model.sensors:
        text = "line of sight" if spec.kind == "line-of-sight" else "field of view"
        if spec.half_angle is not None:
            text += f" ±{math.degrees(spec.half_angle):.0f}°"
        if math.isfinite(spec.range):
            text += f" to {spec.range:g}"
        if spec.false_positive or spec.false_negative:
            text += f", noise {spec.false_positive:g}/{spec.false_negative:g}"
        if spec.sees is not None:
            text += f", sees type {'ABCD'[spec.sees]} only"
        parts.append(text)
    angle = " (angle is a gene)" if model.angle_genes else ""
    return " + ".join(parts) + angle


def model_title(model: CapabilityModel) -> str:
    """One line, e.g. ``three-types: 3 types, 24 agents, 1 sensor (line of sight)``."""
    types = "1 type" if model.n_types == 1 else f"{model.n_types} types"
    sensors = "1 sensor" if model.n_sensors == 1 else f"{model.n_sensors} sensors"
    return f"{model.name}: {types}, {model.n_agents} agents, {sensors} ({_sensor_text(model)})"


def model_public(model: CapabilityModel, reps: list[dict[str, Any]]) -> ModelPublic:
    """The public form of one model with its usable representations ``reps``."""
    return ModelPublic(
        **model_summary(model),
        title=model_title(model),
        definition=model.to_json(),
        gene_names=list(model.gene_names),
        wheel_range=[float(model.wheel_values[0]), float(model.wheel_values[-1])],
        splits=[list(s) for s in model.splits],
        angle_values=[float(a) for a in model.angle_values],
        representations=[ModelRepresentation(**r) for r in reps],
    )


@router.get("/models", response_model=ModelsPublic)
def read_models(services: ServicesDep) -> ModelsPublic:
    """Every preset capability model, the default (the paper's) first."""
    out = [
        model_public(model, usable_representations(model, services.weights))
        for model in PRESETS.values()
    ]
    return ModelsPublic(default=DEFAULT_MODEL, models=out)
