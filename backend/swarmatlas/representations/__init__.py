"""Behaviour representations behind one Protocol and a registry of names."""

from swarmatlas.representations._quality import quality
from swarmatlas.representations.base import REQUIREMENTS, Representation, RepresentationError
from swarmatlas.representations.registry import (
    DEFAULT_REPRESENTATION,
    get_representation,
    register,
    register_factory,
    representation_names,
)
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles

__all__ = [
    "DEFAULT_REPRESENTATION",
    "DEFAULT_WEIGHTS",
    "REQUIREMENTS",
    "Representation",
    "RepresentationError",
    "WeightFiles",
    "get_representation",
    "quality",
    "register",
    "register_factory",
    "representation_names",
]
