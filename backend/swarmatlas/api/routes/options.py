"""``GET /api/options``: the names the start forms offer, from the registries, and the limits."""

from __future__ import annotations

from dataclasses import asdict

from fastapi import APIRouter

from swarmatlas.api.schemas import LimitsPublic, OptionsPublic, RepresentationOption
from swarmatlas.config import LIMITS
from swarmatlas.representations import DEFAULT_REPRESENTATION
from swarmatlas.sessions import options
from swarmatlas.sessions.manager import MODES

router = APIRouter(tags=["options"])


@router.get("/options", response_model=OptionsPublic)
def read_options() -> OptionsPublic:
    """Modes, representations (with ``available`` and the reason when one cannot run here),
    clustering methods, archive sources and every limit the API enforces."""
    return OptionsPublic(
        modes=list(MODES),
        representations=[
            RepresentationOption.model_validate(info.to_json())
            for info in options.representations()
        ],
        default_representation=DEFAULT_REPRESENTATION,
        clustering_methods=options.clustering_methods(),
        sources=list(options.SOURCES),
        limits=LimitsPublic(**asdict(LIMITS)),
    )
