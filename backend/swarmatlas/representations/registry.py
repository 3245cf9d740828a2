"""The registry of behaviour representations, by name.

Built-ins (``handcrafted``, ``handcrafted-aware``) are registered on import. Heavy
representations (learned CNN, ResNet18 with torch) should use :func:`register_factory`, so their
names are listed without importing torch until one is actually requested.
"""

from __future__ import annotations

import threading
from collections.abc import Callable

from swarmatlas.defaults import PAPER
from swarmatlas.representations.base import REQUIREMENTS, Representation, RepresentationError
from swarmatlas.representations.handcrafted import HANDCRAFTED, HANDCRAFTED_AWARE

DEFAULT_REPRESENTATION = PAPER.representation

_instances: dict[str, Representation] = {}
_factories: dict[str, Callable[[], Representation]] = {}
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
    if not replace and (rep.name in _instances or rep.name in _factories):
        raise RepresentationError(f"representation {rep.name!r} is already registered")
    _factories.pop(rep.name, None)
    _instances[rep.name] = rep
    return rep


def register_factory(
    name: str, factory: Callable[[], Representation], *, replace: bool = False
) -> None:
    """Register a representation built lazily on first :func:`get_representation`."""
    if not replace and (name in _instances or name in _factories):
        raise RepresentationError(f"representation {name!r} is already registered")
    _instances.pop(name, None)
    _factories[name] = factory


def unregister(name: str) -> None:
    """Remove a representation (tests use this to clean up what they registered)."""
    _instances.pop(name, None)
    _factories.pop(name, None)


def representation_names() -> list[str]:
    """All registered names, sorted."""
    return sorted(set(_instances) | set(_factories))


def get_representation(name: str) -> Representation:
    """The representation called ``name``.

    Raises:
        RepresentationError: unknown name; the message lists the registered names.
    """
    rep = _instances.get(name)
    if rep is not None:
        return rep
    with _building:
        rep = _instances.get(name)
        if rep is not None:
            return rep  # another thread built it meanwhile
        factory = _factories.get(name)
        if factory is None:
            raise RepresentationError(
                f"unknown representation {name!r}; registered: {', '.join(representation_names())}"
            )
        rep = factory()
        if rep.name != name:
            raise RepresentationError(
                f"factory for {name!r} built a representation named {rep.name!r}"
            )
        _check(rep)
        _instances[name] = rep
        del _factories[name]
        return rep


register(HANDCRAFTED)
register(HANDCRAFTED_AWARE)


# --- learned embedding and ResNet18 (issue #6) ------------------------------------------------
# Factories, so importing the registry never imports torch or reads weights; ``resnet`` and
# ``resnet-aware`` raise a RepresentationError saying how to install torch and where to put the
# weights file when they cannot be built.
def _learned() -> Representation:
    from swarmatlas.representations.learned import learned

    return learned()


def _learned_aware() -> Representation:
    from swarmatlas.representations.learned import learned_aware

    return learned_aware()


def _resnet() -> Representation:
    from swarmatlas.representations.resnet import resnet

    return resnet()


def _resnet_aware() -> Representation:
    from swarmatlas.representations.resnet import resnet_aware

    return resnet_aware()


def _ssl() -> Representation:
    from swarmatlas.representations.ssl import ssl

    return ssl()


def _ssl_aware() -> Representation:
    from swarmatlas.representations.ssl import ssl_aware

    return ssl_aware()


register_factory("learned", _learned)
register_factory("learned-aware", _learned_aware)
register_factory("resnet", _resnet)
register_factory("resnet-aware", _resnet_aware)
# the self-supervised embeddings of issue #13 (NumPy inference, shipped weights)
register_factory("ssl", _ssl)
register_factory("ssl-aware", _ssl_aware)
