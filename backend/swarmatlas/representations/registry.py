"""The registry of behaviour representations, by name.

Built-ins (``handcrafted``, ``handcrafted-aware``) are registered on import. Heavy
representations (learned CNN, ResNet18 with torch) should use :func:`register_factory`, so their
names are listed without importing torch until one is actually requested.

The learned, ssl and ResNet18 representations are built from the weights files a caller names
(:class:`~swarmatlas.representations.weights.WeightFiles`, a value), and kept per
(name, files): two servers in one process with other files each get their own.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import TYPE_CHECKING

from swarmatlas.defaults import PAPER
from swarmatlas.representations.base import REQUIREMENTS, Representation, RepresentationError
from swarmatlas.representations.handcrafted import HANDCRAFTED, HANDCRAFTED_AWARE
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel

DEFAULT_REPRESENTATION = PAPER.representation

_instances: dict[str, Representation] = {}
_factories: dict[str, Callable[[], Representation]] = {}
#: Built-ins made from weights files, and what they built, by (name, files).
_weighted: dict[str, Callable[[WeightFiles], Representation]] = {}
_built: dict[tuple[str, WeightFiles], Representation] = {}
# A factory runs once even when several threads ask for its representation first at once (the
# sweep's runs, a multi-threaded Dask worker); re-entrant, as a factory may ask for another.
_building = threading.RLock()


def _check(rep: Representation) -> None:
    if not isinstance(rep.name, str) or not rep.name:
        raise RepresentationError(f"a representation needs a non-empty name, got {rep.name!r}")
    if not isinstance(rep.dim, int) or rep.dim < 1:
        raise RepresentationError(f"representation {rep.name!r}: dim must be an int >= 1")
    unknown = set(rep.requires) - REQUIREMENTS
    if unknown:
        raise RepresentationError(
            f"representation {rep.name!r}: requires {sorted(unknown)} unknown; "
            f"allowed: {sorted(REQUIREMENTS)}"
        )


def register(rep: Representation, *, replace: bool = False) -> Representation:
    """Register a ready representation under ``rep.name``; returns it.

    Raises:
        RepresentationError: the name is taken (unless ``replace``) or the object is malformed.
    """
    _check(rep)
    if not replace and _taken(rep.name):
        raise RepresentationError(f"representation {rep.name!r} is already registered")
    _forget(rep.name)
    _instances[rep.name] = rep
    return rep


def _taken(name: str) -> bool:
    return name in _instances or name in _factories or name in _weighted


def _forget(name: str) -> None:
    _instances.pop(name, None)
    _factories.pop(name, None)
    _weighted.pop(name, None)
    for key in [key for key in _built if key[0] == name]:
        del _built[key]


def register_factory(
    name: str, factory: Callable[[], Representation], *, replace: bool = False
) -> None:
    """Register a representation built lazily on first :func:`get_representation`."""
    if not replace and _taken(name):
        raise RepresentationError(f"representation {name!r} is already registered")
    _forget(name)
    _factories[name] = factory


def register_weighted(name: str, factory: Callable[[WeightFiles], Representation]) -> None:
    """Register a representation built, lazily and once per files, from the weights files."""
    if _taken(name):
        raise RepresentationError(f"representation {name!r} is already registered")
    _weighted[name] = factory


def unregister(name: str) -> None:
    """Remove a representation (tests use this to clean up what they registered)."""
    _forget(name)


def representation_names() -> list[str]:
    """All registered names, sorted."""
    return sorted(set(_instances) | set(_factories) | set(_weighted))


def check_name(name: str) -> None:
    """Raise :class:`RepresentationError` unless ``name`` is registered (nothing is built)."""
    if not _taken(name):
        raise RepresentationError(
            f"unknown representation {name!r}; registered: {', '.join(representation_names())}"
        )


def _ready(name: str, weights: WeightFiles) -> Representation | None:
    rep = _instances.get(name)
    return rep if rep is not None else _built.get((name, weights))


def get_representation(
    name: str, weights: WeightFiles = DEFAULT_WEIGHTS, *, model: CapabilityModel | None = None
) -> Representation:
    """The representation called ``name``, built from ``weights`` if it uses weights files.

    ``model`` (None: the paper's) is the capability model of the runs it will embed: another
    model gets :func:`swarmatlas.representations.models.representation_for` (checked to fit;
    ``handcrafted-aware`` of width ``5 (M + 1)``).

    Raises:
        RepresentationError: unknown name (the message lists the registered names), or it
            cannot be built (e.g. no ResNet18 file in ``weights``).
        InvalidInputError: it does not fit ``model`` (``field="representation"``).
    """
    if model is not None and not model.is_paper:
        from swarmatlas.representations.models import representation_for

        return representation_for(name, model, weights)
    rep = _ready(name, weights)
    if rep is not None:
        return rep
    with _building:
        rep = _ready(name, weights)
        if rep is not None:
            return rep  # another thread built it meanwhile
        check_name(name)
        weighted, factory = _weighted.get(name), _factories.get(name)
        rep = weighted(weights) if weighted is not None else factory()  # type: ignore[misc]
        if rep.name != name:
            raise RepresentationError(
                f"factory for {name!r} built a representation named {rep.name!r}"
            )
        _check(rep)
        if weighted is not None:
            _built[(name, weights)] = rep
        else:
            _instances[name] = rep
            del _factories[name]
        return rep


register(HANDCRAFTED)
register(HANDCRAFTED_AWARE)


# --- learned embedding, ResNet18 and ssl (issues #6, #13) -----------------------------------
# Built on request, so importing the registry never imports torch or reads weights; ``resnet`` and
# ``resnet-aware`` raise a RepresentationError saying how to install torch and where to put the
# weights file when they cannot be built.
def _learned(weights: WeightFiles) -> Representation:
    from swarmatlas.representations.learned import learned

    return learned(weights.learned)


def _learned_aware(weights: WeightFiles) -> Representation:
    from swarmatlas.representations.learned import learned_aware

    return learned_aware(weights.learned)


def _resnet(weights: WeightFiles) -> Representation:
    from swarmatlas.representations.resnet import resnet

    return resnet(weights.resnet)


def _resnet_aware(weights: WeightFiles) -> Representation:
    from swarmatlas.representations.resnet import resnet_aware

    return resnet_aware(weights.resnet)


def _ssl(weights: WeightFiles) -> Representation:
    from swarmatlas.representations.ssl import ssl

    return ssl(weights.ssl)


def _ssl_aware(weights: WeightFiles) -> Representation:
    from swarmatlas.representations.ssl import ssl_aware

    return ssl_aware(weights.ssl)


register_weighted("learned", _learned)
register_weighted("learned-aware", _learned_aware)
register_weighted("resnet", _resnet)
register_weighted("resnet-aware", _resnet_aware)
register_weighted("ssl", _ssl)
register_weighted("ssl-aware", _ssl_aware)
