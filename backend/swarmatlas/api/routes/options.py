"""``GET /api/options``: the names the start forms offer, the limits and each mode's defaults."""

from __future__ import annotations

from dataclasses import asdict
from typing import get_args

from fastapi import APIRouter
from pydantic import BaseModel

from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.schemas import (
    CREATE_MODELS,
    LimitsPublic,
    OptionsPublic,
    RepresentationOption,
    ShowOption,
    SimulationCreate,
    SuggestionOption,
)
from swarmatlas.capability import DEFAULT_MODEL, model_names
from swarmatlas.config import LIMITS
from swarmatlas.defaults import PAPER
from swarmatlas.sessions import options
from swarmatlas.sessions.vocabulary import Mode

router = APIRouter(tags=["options"])


def _defaults(model: type[BaseModel]) -> dict[str, object]:
    return {
        name: field.default
        for name, field in model.model_fields.items()
        if name not in {"mode", "taxonomy_id"} and not field.is_required()
    }


def mode_defaults() -> dict[str, dict[str, object]]:
    """Mode -> {option: default} from the request schemas (which take them from PAPER), and
    ``"simulation"`` -> the playground's (``POST /api/simulations``)."""
    out = {mode.value: _defaults(model) for mode, model in CREATE_MODELS.items()}
    out["simulation"] = _defaults(SimulationCreate)
    return out


@router.get("/options", response_model=OptionsPublic)
def read_options(services: ServicesDep) -> OptionsPublic:
    """Modes, representations (with ``available`` and the reason when one cannot run here),
    clustering methods, archive sources, every limit the API enforces and each mode's
    defaults."""
    return OptionsPublic(
        modes=list(Mode),
        representations=[
            RepresentationOption.model_validate(info.to_json())
            for info in options.representations(services.weights)
        ],
        default_representation=PAPER.representation,
        clustering_methods=options.clustering_methods(),
        sources=list(options.SOURCES),
        shows=list(get_args(ShowOption)),
        suggestion_modes=list(get_args(SuggestionOption)),
        limits=LimitsPublic(**asdict(LIMITS)),
        defaults=mode_defaults(),
        models=list(model_names()),
        default_model=DEFAULT_MODEL,
    )
