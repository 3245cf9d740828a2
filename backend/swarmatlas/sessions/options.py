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
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles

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


def _resnet_probe(name: str, weights: WeightFiles) -> RepresentationInfo:
    from swarmatlas.representations import resnet

    aware = name.endswith("-aware")
    if not resnet.torch_available():
        reason = f"the resnet representations need PyTorch: {resnet.INSTALL_HINT}"
        return RepresentationInfo(name, False, reason, resnet.FEATURE_DIM, aware)
    try:
        resnet.resolve_weights_path(weights.resnet)
    except RepresentationError as exc:
        return RepresentationInfo(name, False, str(exc), resnet.FEATURE_DIM, aware)
    return RepresentationInfo(name, True, None, resnet.FEATURE_DIM, aware)


#: Representations whose availability is checked without building them (expensive to build).
PROBES: dict[str, Callable[[str, WeightFiles], RepresentationInfo]] = {
    "resnet": _resnet_probe,
    "resnet-aware": _resnet_probe,
}


def representation_info(name: str, weights: WeightFiles = DEFAULT_WEIGHTS) -> RepresentationInfo:
    """Whether ``name`` can run here (built from ``weights``, the server's files), with its
    dimension; never raises for a registered name."""
    probe = PROBES.get(name)
    if probe is not None:
        return probe(name, weights)
    try:
        rep = get_representation(name, weights)
    except RepresentationError as exc:
        return RepresentationInfo(name, False, str(exc))
    except Exception as exc:  # a broken optional engine must not break the options list
        return RepresentationInfo(name, False, f"{type(exc).__name__}: {exc}")
    return RepresentationInfo(name, True, None, int(rep.dim), bool(rep.type_aware))


def representations(weights: WeightFiles = DEFAULT_WEIGHTS) -> list[RepresentationInfo]:
    """Every registered representation (built from ``weights``), the default first, then by
    name."""
    names = representation_names()
    ordered = [n for n in names if n == DEFAULT_REPRESENTATION] + [
        n for n in names if n != DEFAULT_REPRESENTATION
    ]
    return [representation_info(n, weights) for n in ordered]


def check_representation(name: str, weights: WeightFiles = DEFAULT_WEIGHTS) -> None:
    """Build ``name`` from ``weights`` (a session's first batch would); a clear error when it
    cannot run here.

    Raises:
        RepresentationError: unknown, or cannot be built on this server (the message says why).
    """
    info = representation_info(name, weights)
    if not info.available:
        raise RepresentationError(info.reason or f"representation {name!r} is not available")
    get_representation(name, weights)


def clustering_methods() -> list[str]:
    """The families (exact up to 10,000 entries, their large-archive variant above) and then
    each variant by its own name."""
    return list(ALL_METHODS)
