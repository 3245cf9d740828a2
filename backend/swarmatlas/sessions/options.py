"""Which engines a session can use on this server: representations (and whether each can run
here), clustering methods, archive sources and modes.

The registry lists names without building them; whether a representation can run here is found
by building it (cheap for the hand-crafted and learned ones, which then stay cached) except for
the ResNet18 family, whose checks (PyTorch importable, a weights file present) are made without
importing torch, so listing the options never loads a 45 MB network into the server.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass

from swarmatlas.clustering import ALL_METHODS
from swarmatlas.representations import (
    DEFAULT_REPRESENTATION,
    RepresentationError,
    get_representation,
    quality,
    representation_names,
)

#: The archive an automated session clusters.
SOURCES: tuple[str, ...] = ("novelty", "random")


@dataclass(frozen=True)
class RepresentationInfo:
    """One registered representation; ``reason`` says why it cannot run when not ``available``."""

    name: str
    available: bool
    reason: str | None = None
    dim: int | None = None
    type_aware: bool | None = None
    quality: dict[str, object] | None = None

    def to_json(self) -> dict[str, object]:
        out = asdict(self)
        out["quality"] = quality(self.name)
        return out


def _resnet_probe(name: str) -> RepresentationInfo:
    from swarmatlas.representations import resnet

    aware = name.endswith("-aware")
    if not resnet.torch_available():
        reason = f"the resnet representations need PyTorch: {resnet.INSTALL_HINT}"
        return RepresentationInfo(name, False, reason, resnet.FEATURE_DIM, aware)
    try:
        resnet.resolve_weights_path()
    except RepresentationError as exc:
        return RepresentationInfo(name, False, str(exc), resnet.FEATURE_DIM, aware)
    return RepresentationInfo(name, True, None, resnet.FEATURE_DIM, aware)


#: Representations whose availability is checked without building them (expensive to build).
PROBES: dict[str, Callable[[str], RepresentationInfo]] = {
    "resnet": _resnet_probe,
    "resnet-aware": _resnet_probe,
}


def representation_info(name: str) -> RepresentationInfo:
    """Whether ``name`` can run here, with its dimension; never raises for a registered name."""
    probe = PROBES.get(name)
    if probe is not None:
        return probe(name)
    try:
        rep = get_representation(name)
    except RepresentationError as exc:
        return RepresentationInfo(name, False, str(exc))
    except Exception as exc:  # a broken optional engine must not break the options list
        return RepresentationInfo(name, False, f"{type(exc).__name__}: {exc}")
    return RepresentationInfo(name, True, None, int(rep.dim), bool(rep.type_aware))


def representations() -> list[RepresentationInfo]:
    """Every registered representation, the default first, then by name."""
    names = representation_names()
    ordered = [n for n in names if n == DEFAULT_REPRESENTATION] + [
        n for n in names if n != DEFAULT_REPRESENTATION
    ]
    return [representation_info(n) for n in ordered]


def check_representation(name: str) -> None:
    """Build ``name`` (a session's first batch would); a clear error when it cannot run here.

    Raises:
        RepresentationError: unknown, or cannot be built on this server (the message says why).
    """
    info = representation_info(name)
    if not info.available:
        raise RepresentationError(info.reason or f"representation {name!r} is not available")
    get_representation(name)


def clustering_methods() -> list[str]:
    """The families (exact up to 10,000 entries, their large-archive variant above) and then
    each variant by its own name."""
    return list(ALL_METHODS)
