"""The paper's 23 appendix behaviours (name, one-line description, a genome that produces it)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np


@dataclass(frozen=True)
class GalleryBehaviour:
    """One behaviour of the paper's appendix."""

    slug: str
    name: str
    description: str
    genome: tuple[float, ...]

    def genome_array(self) -> np.ndarray:
        return np.asarray(self.genome, dtype=np.float64)


@cache
def gallery() -> tuple[GalleryBehaviour, ...]:
    """The 23 behaviours in the appendix's order (package data ``data/gallery.json``)."""
    text = resources.files("swarmatlas").joinpath("data/gallery.json").read_text("utf-8")
    rows = json.loads(text)["behaviours"]
    return tuple(
        GalleryBehaviour(r["slug"], r["name"], r["description"], tuple(r["genome"])) for r in rows
    )


def behaviour_names() -> list[str]:
    """The 23 behaviour names, in the appendix's order."""
    return [b.name for b in gallery()]


def find_behaviour(key: str) -> GalleryBehaviour:
    """Look a behaviour up by slug or name (case-insensitive); KeyError lists the choices."""
    k = key.strip().lower()
    for b in gallery():
        if k in (b.slug, b.name.lower()):
            return b
    raise KeyError(
        f"unknown behaviour {key!r}; choose one of: {', '.join(b.slug for b in gallery())}"
    )


# --- the galleries of other capability models (docs/beyond-two-types.md) ----------------------

PAPER_GALLERY = "paper"


@dataclass(frozen=True)
class ModelBehaviour:
    """One behaviour found under a capability model other than the paper's.

    Attributes:
        model: the preset name of the model it runs under (its genome means nothing elsewhere).
        seed: the seed it was looked at on; ``other_seeds``: the seeds it was checked on too,
            ``robustness``: what was seen on them.
        features: the ``5 (M + 1)`` features of the run on ``seed`` (what re-simulating gives).
    """

    model: str
    slug: str
    name: str
    description: str
    genome: tuple[float, ...]
    seed: int
    other_seeds: tuple[int, ...]
    robustness: str
    features: tuple[float, ...]

    def genome_array(self) -> np.ndarray:
        return np.asarray(self.genome, dtype=np.float64)


def _data_name(model: str) -> str:
    return f"data/gallery-{model}.json"


@cache
def gallery_models() -> tuple[str, ...]:
    """The models that have a gallery: the paper's first, then each ``data/gallery-*.json``."""
    data = resources.files("swarmatlas").joinpath("data")
    found = sorted(
        p.name[len("gallery-") : -len(".json")]
        for p in data.iterdir()
        if p.name.startswith("gallery-") and p.name.endswith(".json")
    )
    return (PAPER_GALLERY, *found)


@cache
def model_gallery(model: str) -> tuple[ModelBehaviour, ...]:
    """The behaviours found under the preset ``model`` (not the paper's: see :func:`gallery`).

    Raises:
        KeyError: the model has no gallery (the message lists the models that have one).
    """
    if model == PAPER_GALLERY or model not in gallery_models():
        raise KeyError(
            f"model {model!r} has no gallery of its own; these do: "
            f"{', '.join(m for m in gallery_models() if m != PAPER_GALLERY)}"
        )
    text = resources.files("swarmatlas").joinpath(_data_name(model)).read_text("utf-8")
    data = json.loads(text)
    return tuple(
        ModelBehaviour(
            model=data["model"],
            slug=r["slug"],
            name=r["name"],
            description=r["description"],
            genome=tuple(r["genome"]),
            seed=int(r["seed"]),
            other_seeds=tuple(int(s) for s in r["other_seeds"]),
            robustness=r["robustness"],
            features=tuple(r["features"]),
        )
        for r in data["behaviours"]
    )
