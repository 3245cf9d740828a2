"""The legend drawn into pictures of a non-paper model: per type its letter, a swatch of its body
colour and its agent count (e.g. ``A [] 8  B [] 8  C [] 8``), on a background box in the top-left
corner of the picture.

The glyphs are a 3 x 5 pixel font (letters A-D and digits), scaled by a whole factor so the
legend fits the picture's margin outside the wall where there is room (a 300 px picture has a
9 px margin: scale 1, 7 px tall); on small pictures it covers the arena's corner instead.
Everything is palette indices, so a legend costs no colour the palette does not already hold
(the swatches are the body colours, the letters one "ink" entry).
"""

from __future__ import annotations

import numpy as np

_FONT_ROWS: dict[str, tuple[str, ...]] = {
    "0": ("111", "101", "101", "101", "111"),
    "1": ("010", "110", "010", "010", "111"),
    "2": ("111", "001", "111", "100", "111"),
    "3": ("111", "001", "111", "001", "111"),
    "4": ("101", "101", "111", "001", "001"),
    "5": ("111", "100", "111", "001", "111"),
    "6": ("111", "100", "111", "101", "111"),
    "7": ("111", "001", "001", "001", "001"),
    "8": ("111", "101", "111", "101", "111"),
    "9": ("111", "101", "111", "001", "111"),
    "A": ("010", "101", "111", "101", "101"),
    "B": ("110", "101", "110", "101", "110"),
    "C": ("011", "100", "100", "100", "011"),
    "D": ("110", "101", "101", "101", "110"),
}
#: ``{char: (5, 3) bool}`` glyph bitmaps, row 0 at the top.
FONT: dict[str, np.ndarray] = {
    c: np.array([[ch == "1" for ch in row] for row in rows]) for c, rows in _FONT_ROWS.items()
}
GLYPH_H, GLYPH_W = 5, 3
SWATCH = 5  # swatch side in font pixels, the glyphs' height
TRANSPARENT = -1


def legend_scale(size: int) -> int:
    """Font pixel size for a ``size`` px picture: the largest whole factor whose legend (7 font
    pixels tall with its box) fits the margin outside the wall (3 % of the side), at least 1."""
    margin = 15 * size / 500
    return max(1, int(margin) // (GLYPH_H + 2))


def _text(buf: np.ndarray, x: int, text: str, ink: int) -> int:
    """Stamp ``text`` at column ``x`` of the unit-scale legend ``buf``; returns the next column."""
    for k, c in enumerate(text):
        glyph = FONT[c]
        cols = slice(x, x + GLYPH_W)
        buf[1 : 1 + GLYPH_H, cols][glyph] = ink
        x += GLYPH_W + (1 if k + 1 < len(text) else 0)
    return x


def legend_bitmap(
    letters: str, counts: np.ndarray, bodies: list[int], *, ink: int, background: int, scale: int
) -> np.ndarray:
    """The legend as palette indices: ``(7 s, W s) int16`` (``s = scale``).

    Args:
        letters: one letter per type (``"ABC"``).
        counts: ``(M,)`` agents of each type.
        bodies: ``(M,)`` palette index of each type's body colour (the swatch).
        ink: palette index of the letters and digits; background: the box's index.
    """
    width = 1 + sum(GLYPH_W + 1 + SWATCH + 1 + 4 * len(str(int(n))) - 1 + 3 for n in counts) - 2
    buf = np.full((GLYPH_H + 2, width), background, dtype=np.int16)
    x = 1
    for letter, n, body in zip(letters, counts, bodies, strict=True):
        x = _text(buf, x, letter, ink) + 1
        buf[1 : 1 + SWATCH, x : x + SWATCH] = body
        x = _text(buf, x + SWATCH + 1, str(int(n)), ink) + 3
    return np.kron(buf, np.ones((scale, scale), dtype=np.int16))


def stamp_legend(frames: np.ndarray, legend: np.ndarray, offset: int) -> None:
    """Draw ``legend`` (palette indices) into every ``(F, H, W)`` frame at ``(offset, offset)``,
    clipped to the picture, in place."""
    h = min(legend.shape[0], frames.shape[1] - offset)
    w = min(legend.shape[1], frames.shape[2] - offset)
    if h <= 0 or w <= 0:
        return
    part = legend[:h, :w]
    mask = part != TRANSPARENT
    region = frames[:, offset : offset + h, offset : offset + w]
    region[:, mask] = part[mask].astype(frames.dtype)
