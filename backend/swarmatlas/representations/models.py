"""Which representations a capability model can use, and each one built for a model.

A representation *fits* a model when its input can be made from that model's runs and means
what it was made to mean:

- ``handcrafted`` (the 5 whole-swarm features) and ``handcrafted-aware`` (5 per type and 5 of
  the whole swarm, ``5 (M + 1)`` numbers) fit every model;
- ``learned`` and ``resnet`` read the grey capture, a picture of the 500 x 500 world where every
  agent is drawn alike: any number of types and sensors, in a 500 x 500 world;
- ``learned-aware`` and ``resnet-aware`` read the colour capture, type A red and type B green:
  models of exactly 2 types (in a 500 x 500 world);
- ``ssl`` reads the time-sliced density of every agent (25 x 25 cells of the 500 x 500 world):
  any number of types;
- ``ssl-aware`` reads one channel set per type: it fits the models whose type count is the one
  its network was trained for (the shipped network: 2; one retrained for a model with
  ``swarmatlas train ssl --model NAME``: that model's M).

A fit says nothing of this server: :func:`usable_representations` also says whether the
representation can be built here (PyTorch and a ResNet18 file for ``resnet``), and a
representation that fits but cannot run is not ``available``, with the reason. A representation
registered by someone else fits only the paper's model unless it has a rule here
(:func:`register_rule`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from swarmatlas.capability import PAPER_MODEL, PAPER_WORLD, CapabilityModel
from swarmatlas.errors import InvalidInputError
from swarmatlas.representations.base import Representation, RepresentationError
from swarmatlas.representations.handcrafted import aware_for
from swarmatlas.representations.registry import (
    DEFAULT_REPRESENTATION,
    get_representation,
    representation_names,
)
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles

#: A rule: ``(model, weights) -> (fits, reason)``; the reason says why, either way.
Rule = Callable[[CapabilityModel, WeightFiles], tuple[bool, str]]
#: The agents of the captures the shipped learned embedding was trained on.
TRAINED_AGENTS = 24


@dataclass(frozen=True)
class ModelFit:
    """Whether one representation can be used under one model (``RepresentationInfo``-like).

    Attributes:
        name: the representation.
        available: it fits the model and can be built on this server.
        reason: one sentence: why it fits (and any caveat), or why not.
        fits: its input fits the model (False: choosing it is a 422 on ``representation``).
        dim: the vector length under this model (``handcrafted-aware``: ``5 (M + 1)``), when
            known without building the representation.
        type_aware: the vector tells the types apart.
    """

    name: str
    available: bool
    reason: str
    fits: bool
    dim: int | None = None
    type_aware: bool | None = None

    def to_json(self) -> dict[str, Any]:
        """``{"name", "available", "reason", "fits", "dim", "type_aware"}`` (the REST shape's
        first three, and more)."""
        return {
            "name": self.name,
            "available": self.available,
            "reason": self.reason,
            "fits": self.fits,
            "dim": self.dim,
            "type_aware": self.type_aware,
        }


def _world(model: CapabilityModel, what: str) -> tuple[bool, str] | None:
    if model.world == PAPER_WORLD:
        return None
    return False, (
        f"its {what} is a picture of the paper's {PAPER_WORLD:g} x {PAPER_WORLD:g} world; this "
        f"model's world is {model.world:g} x {model.world:g}"
    )


def _types(m: int) -> str:
    return f"{m} type{'s' if m != 1 else ''}"


def _handcrafted(model: CapabilityModel, weights: WeightFiles) -> tuple[bool, str]:
    return True, "the 5 whole-swarm features: every model"


def _handcrafted_aware(model: CapabilityModel, weights: WeightFiles) -> tuple[bool, str]:
    m = model.n_types
    return True, f"5 features per type and 5 of the whole swarm: {5 * (m + 1)} for {_types(m)}"


def _grey(trained_agents: int | None) -> Rule:
    def rule(model: CapabilityModel, weights: WeightFiles) -> tuple[bool, str]:
        bad = _world(model, "grey capture")
        if bad is not None:
            return bad
        reason = "the grey capture draws every agent alike: any number of types"
        if model.n_sensors > 1:
            reason += "; it draws sensor 0's ray only"
        return True, reason + _agents(trained_agents, model)

    return rule


def _agents(trained_agents: int | None, model: CapabilityModel) -> str:
    if trained_agents is None or model.n_agents == trained_agents:
        return ""
    return (
        f"; its network was trained on {trained_agents}-agent captures and this model has "
        f"{model.n_agents} agents"
    )


def _colour(trained_agents: int | None) -> Rule:
    def rule(model: CapabilityModel, weights: WeightFiles) -> tuple[bool, str]:
        bad = _world(model, "colour capture")
        if bad is not None:
            return bad
        if model.n_types != 2:
            return False, (
                "its colour capture draws type A red and type B green, for models of 2 types; "
                f"this model has {_types(model.n_types)}"
            )
        reason = "the colour capture draws type A red and type B green"
        return True, reason + _agents(trained_agents, model)

    return rule


def _ssl(model: CapabilityModel, weights: WeightFiles) -> tuple[bool, str]:
    bad = _world(model, "density capture")
    if bad is not None:
        return bad
    return True, "the time-sliced density of every agent: any number of types"


def _ssl_aware(model: CapabilityModel, weights: WeightFiles) -> tuple[bool, str]:
    from swarmatlas.representations.ssl import get_net, net_types

    bad = _world(model, "density capture")
    if bad is not None:
        return bad
    try:
        m = net_types(get_net(True, weights.ssl))
    except RepresentationError as exc:  # the server's problem, not the model's: a 409 later
        return True, f"its weights cannot be read here: {exc}"
    if m != model.n_types:
        return False, (
            f"the ssl-aware network of these weights reads {_types(m)} (one channel set per "
            f"type) and this model has {_types(model.n_types)}: retrain it for the model "
            "(swarmatlas train ssl --model NAME) and use the new weights file"
        )
    return True, f"one channel set per type: its network reads {_types(m)}"


RULES: dict[str, Rule] = {
    "handcrafted": _handcrafted,
    "handcrafted-aware": _handcrafted_aware,
    "learned": _grey(TRAINED_AGENTS),
    "learned-aware": _colour(TRAINED_AGENTS),
    "resnet": _grey(None),
    "resnet-aware": _colour(None),
    "ssl": _ssl,
    "ssl-aware": _ssl_aware,
}


#: Representations whose fit depends on the weights file (a network trained for a model).
WEIGHTS_DECIDE: set[str] = {"ssl-aware"}


def register_rule(name: str, rule: Rule) -> None:
    """Say which models a (newly registered) representation fits."""
    RULES[name] = rule


def fits(
    name: str, model: CapabilityModel, weights: WeightFiles | None = DEFAULT_WEIGHTS
) -> tuple[bool, str]:
    """``(fits, reason)`` of one registered representation under ``model``.

    ``weights=None``: the files are not known here (a search's settings, checked before any
    worker builds the representation with its files): a representation whose fit depends on
    its weights file (:data:`WEIGHTS_DECIDE`) passes, and is checked when it is built.
    """
    rule = RULES.get(name)
    if weights is None and name in WEIGHTS_DECIDE:
        return True, "fits when its weights were trained for this model's type count"
    if rule is not None:
        return rule(model, DEFAULT_WEIGHTS if weights is None else weights)
    if model.is_paper:
        return True, "made for the paper's model"
    return False, "no rule says how it reads a model other than the paper's"


def _built(name: str, weights: WeightFiles) -> tuple[bool, str | None, Representation | None]:
    """Whether ``name`` can be built on this server, without importing torch for resnet."""
    if name.startswith("resnet"):
        from swarmatlas.representations import resnet

        if not resnet.torch_available():
            return False, f"the resnet representations need PyTorch: {resnet.INSTALL_HINT}", None
        try:
            resnet.resolve_weights_path(weights.resnet)
        except RepresentationError as exc:
            return False, str(exc), None
        return True, None, None
    try:
        return True, None, get_representation(name, weights)
    except RepresentationError as exc:
        return False, str(exc), None
    except Exception as exc:  # a broken optional engine must not break the list
        return False, f"{type(exc).__name__}: {exc}", None


def model_fit(
    name: str, model: CapabilityModel, weights: WeightFiles = DEFAULT_WEIGHTS
) -> ModelFit:
    """One :class:`ModelFit` (never raises for a registered name)."""
    ok, reason = fits(name, model, weights)
    aware = name.endswith("-aware")
    if not ok:
        return ModelFit(name, False, reason, False, None, aware)
    can, why, rep = _built(name, weights)
    if name == "handcrafted-aware":
        dim: int | None = 5 * (model.n_types + 1)
    else:
        dim = int(rep.dim) if rep is not None else (512 if name.startswith("resnet") else None)
    if not can:
        return ModelFit(name, False, f"fits this model ({reason}) but {why}", True, dim, aware)
    return ModelFit(name, True, reason, True, dim, aware)


def usable_representations(
    model: CapabilityModel = PAPER_MODEL, weights: WeightFiles = DEFAULT_WEIGHTS
) -> list[ModelFit]:
    """Every registered representation under ``model`` (the default first, then by name)."""
    names = representation_names()
    ordered = [n for n in names if n == DEFAULT_REPRESENTATION]
    ordered += [n for n in names if n != DEFAULT_REPRESENTATION]
    return [model_fit(n, model, weights) for n in ordered]


def check_usable(
    name: str, model: CapabilityModel = PAPER_MODEL, weights: WeightFiles | None = None
) -> None:
    """Raise :class:`InvalidInputError` (``field="representation"``) when ``name`` is unknown
    or does not fit ``model``; the message names what the model can use. A representation that
    fits but cannot be built on this server passes (building it raises RepresentationError).

    ``weights``: the files it will be built from; None (not known where a search is set up)
    lets ``ssl-aware`` pass, to be checked again when it is built
    (:func:`representation_for`, which every worker's build goes through)."""
    names = representation_names()
    if name not in names:
        raise InvalidInputError(
            f"unknown representation {name!r}; registered: {', '.join(names)}",
            field="representation",
        )
    ok, reason = fits(name, model, weights)
    if ok:
        return
    usable = [n for n in names if fits(n, model, weights)[0]]
    raise InvalidInputError(
        f"representation {name!r} cannot be used with the capability model {model.name!r}: "
        f"{reason}. This model can use: {', '.join(usable)}",
        field="representation",
    )


def representation_for(
    name: str, model: CapabilityModel = PAPER_MODEL, weights: WeightFiles = DEFAULT_WEIGHTS
) -> Representation:
    """The representation ``name`` for runs of ``model``: checked with :func:`check_usable`,
    ``handcrafted-aware`` of the model's width ``5 (M + 1)``; the paper's model gets exactly
    :func:`get_representation`'s object.

    Raises:
        InvalidInputError: it does not fit (``field="representation"``).
        RepresentationError: it fits but cannot be built here.
    """
    if model.is_paper:
        return get_representation(name, weights)
    check_usable(name, model, weights)
    if name == "handcrafted-aware":
        return aware_for(model.n_types)
    return get_representation(name, weights)
