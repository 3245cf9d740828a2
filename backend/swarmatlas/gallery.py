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
