"""Weights files shipped inside the package, with their training cards, and which file to use."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class ShippedWeights:
    """A representation's weights: ``weights`` and ``card`` inside the package; ``env`` names
    the variable a command reads another file from (:mod:`swarmatlas.representations.weights`)."""

    env: str
    weights: str
    card: str

    def shipped_path(self) -> Path:
        """Path of the weights shipped inside the package."""
        return Path(str(resources.files("swarmatlas").joinpath(self.weights)))

    def shipped_card(self) -> dict[str, Any]:
        """The training card of the shipped weights (how they were made, with what figures)."""
        text = resources.files("swarmatlas").joinpath(self.card).read_text("utf-8")
        card: dict[str, Any] = json.loads(text)
        return card

    def resolve(self, weights: str | os.PathLike[str] | None = None) -> Path:
        """The weights file to use: the argument, else the shipped one."""
        return Path(weights) if weights is not None else self.shipped_path()
