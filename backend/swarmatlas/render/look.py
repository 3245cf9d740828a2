"""How a picture colours its types: the paper's fixed palette, or a capability model's.

The paper's model (and any trajectory of types 0/1 drawn without a model) keeps the paper's
22-colour palettes of ``gif._THEMES``, so its pictures keep every byte. Any other model gets a
colour per type from :func:`swarmatlas.capability.resolve.type_colours` (Okabe-Ito), its trail
shades and rims derived from that colour as the paper's are from its red and green (trail =
body colour, shades blended from the background; the rim darker on the light theme, lighter on
the dark one), one "ink" entry for the legend, and a legend (:mod:`swarmatlas.render.legend`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swarmatlas.capability import CapabilityModel
from swarmatlas.capability.model import TYPE_LETTERS
from swarmatlas.capability.resolve import OKABE_ITO, type_colours
from swarmatlas.render._frames import N_SHADES, colours_used
from swarmatlas.render._input import RenderError

# Per theme: how a model's body, rim and ink are made from a type colour c (RGB 0..255).
#: dark theme: bodies lifted 15 % towards white (the paper's dark bodies are brighter too).
DARK_LIFT = 0.15
#: rims: 60 % of the colour on light (the paper's 140/226), 60 % towards white on dark.
RIM_SHADE = 0.6
INK = {"light": (40, 40, 40), "dark": (235, 235, 235)}


@dataclass(frozen=True)
class Look:
    """The colours of one picture.

    Attributes:
        n_types: M, types in the palette (2 for the paper's look).
        colours: ``(M,)`` ``#rrggbb`` body colours, or None for the paper's fixed palettes.
        letters: the legend's type letters (``""``: no legend, the paper's look).
    """

    n_types: int
    colours: tuple[str, ...] | None
    letters: str

    @property
    def is_paper(self) -> bool:
        return self.colours is None

    @property
    def ink(self) -> int:
        """Palette index of the legend's letters (after the bodies and rims)."""
        return colours_used(self.n_types)


PAPER_LOOK = Look(n_types=2, colours=None, letters="")


def look_for(types: np.ndarray, model: CapabilityModel | None) -> Look:
    """The look of a run with agent ``types (N,)`` under ``model``.

    ``model=None``: the paper's look when every type is 0 or 1 (today's pictures), else the
    Okabe-Ito colours of ``max(types) + 1`` types with a legend.

    Raises:
        RenderError: a type index the model does not have.
    """
    top = int(types.max()) + 1 if types.size else 1
    if model is None:
        if top <= 2:
            return PAPER_LOOK
        return Look(top, OKABE_ITO[:top], TYPE_LETTERS[:top])
    if top > model.n_types:
        raise RenderError(
            f"trajectory.types must be in [0, {model.n_types - 1}] for the capability model "
            f"{model.name!r} ({model.n_types} types), got type {top - 1}"
        )
    if model.is_paper:
        return PAPER_LOOK
    m = model.n_types
    return Look(m, type_colours(model), TYPE_LETTERS[:m])


def _rgb(hex_colour: str) -> np.ndarray:
    h = hex_colour.lstrip("#")
    return np.array([int(h[i : i + 2], 16) for i in (0, 2, 4)], dtype=np.float64)


def model_palette(theme: str, look: Look, bg: np.ndarray, wall: np.ndarray) -> np.ndarray:
    """A model's palette: ``(2 + 10 M + 1, 3) uint8`` (layout in ``_frames``, then the ink).

    Args:
        theme: ``"light"`` or ``"dark"``; bg, wall: ``(3,)`` the theme's background and wall.
    """
    assert look.colours is not None
    cols = np.stack([_rgb(c) for c in look.colours])
    if theme == "dark":
        bodies = cols + DARK_LIFT * (255 - cols)
        rims = cols + RIM_SHADE * (255 - cols)
    else:
        bodies = cols
        rims = RIM_SHADE * cols
    w = 0.2 + 0.8 * np.arange(N_SHADES, dtype=np.float64)[:, None] / (N_SHADES - 1)
    shades = [bg + w * (b - bg) for b in bodies]
    ink = np.array(INK[theme], dtype=np.float64)
    rows = [bg[None], wall[None], *shades, bodies, rims, ink[None]]
    pal = np.rint(np.concatenate(rows)).astype(np.uint8)
    assert pal.shape == (look.ink + 1, 3)
    return pal
