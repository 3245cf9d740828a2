"""The HTML a notebook shows: inline GIFs (base64, no server) and an SVG behaviour map.

numpy only (no matplotlib): the map is a 2-D PCA projection drawn as SVG circles.
"""

from __future__ import annotations

import base64
import html
from collections.abc import Sequence

import numpy as np

MAP_SIZE = 320
MAP_MARGIN = 24
#: At most this many points are drawn (every k-th archive member beyond it, deterministic).
MAP_MAX_POINTS = 4000
#: Categorical colours of clusters (Tableau 10), cycled beyond ten.
CLUSTER_COLOURS = (
    "#4e79a7",
    "#f28e2b",
    "#e15759",
    "#76b7b2",
    "#59a14f",
    "#edc948",
    "#b07aa1",
    "#ff9da7",
    "#9c755f",
    "#bab0ac",
)


def gif_img(data: bytes, alt: str) -> str:
    """An ``<img>`` whose source is the GIF itself, base64-encoded."""
    src = "data:image/gif;base64," + base64.b64encode(data).decode("ascii")
    return f'<img src="{src}" alt="{html.escape(alt)}" style="image-rendering:pixelated">'


def gif_figure(data: bytes, caption: str, colour: str | None = None) -> str:
    """One GIF with its caption under it (after a dot of ``colour``: its cluster's on a map)."""
    dot = f'<span style="color:{colour}">&#9679;</span> ' if colour else ""
    return (
        '<figure style="display:inline-block;margin:4px;text-align:center">'
        f"{gif_img(data, caption)}"
        f'<figcaption style="font-size:11px">{dot}{html.escape(caption)}</figcaption></figure>'
    )


def cluster_colour(cluster: int) -> str:
    """The colour of a cluster on the behaviour map."""
    return CLUSTER_COLOURS[cluster % len(CLUSTER_COLOURS)]


def gif_grid(
    items: Sequence[tuple[bytes, str]], *, note: str = "", colours: Sequence[str] = ()
) -> str:
    """GIFs side by side, wrapping: ``items`` are (GIF bytes, caption), ``colours`` one each."""
    figures = "".join(
        gif_figure(data, caption, colours[i] if i < len(colours) else None)
        for i, (data, caption) in enumerate(items)
    )
    tail = f"<p>{html.escape(note)}</p>" if note else ""
    return f'<div style="display:flex;flex-wrap:wrap">{figures}</div>{tail}'


def pca_2d(vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Project ``(n, D)`` vectors on their first two principal components, standardised first.

    Returns:
        (``(n, 2) float64`` coordinates, ``(2,) float64`` share of variance each explains).
        Columns with no variance are left out; fewer than two components are padded with 0.
    """
    x = np.asarray(vectors, dtype=np.float64)
    out = np.zeros((x.shape[0], 2))
    share = np.zeros(2)
    if x.shape[0] < 2:
        return out, share
    centred = x - x.mean(axis=0)
    scale = centred.std(axis=0)
    keep = scale > 1e-12
    if not keep.any():
        return out, share
    z = centred[:, keep] / scale[keep]
    _, sv, vt = np.linalg.svd(z, full_matrices=False)
    # the sign of a component is arbitrary: fix it so the largest loading is positive
    signs = np.sign(vt[np.arange(vt.shape[0]), np.argmax(np.abs(vt), axis=1)])
    proj = (z @ vt.T) * signs
    m = min(2, proj.shape[1])
    out[:, :m] = proj[:, :m]
    share[:m] = (sv[:m] ** 2) / (sv**2).sum()
    return out, share


def _colours(values: np.ndarray, categorical: bool) -> list[str]:
    if categorical:
        return [cluster_colour(int(v)) for v in values]
    lo, hi = float(values.min()), float(values.max())
    t = np.zeros_like(values, dtype=np.float64) if hi == lo else (values - lo) / (hi - lo)
    # from blue (early) to orange (late)
    a, b = np.array([49, 104, 142]), np.array([240, 140, 40])
    rgb = np.rint(a + t[:, None] * (b - a)).astype(int)
    return [f"#{r:02x}{g:02x}{bl:02x}" for r, g, bl in rgb]


def behaviour_map_svg(
    vectors: np.ndarray,
    colour_by: np.ndarray,
    *,
    categorical: bool,
    title: str,
    highlight: Sequence[int] = (),
) -> str:
    """An SVG scatter of the vectors' 2-D PCA projection.

    Args:
        vectors: ``(n, D)`` behaviour vectors.
        colour_by: ``(n,)`` a generation per point (a gradient) or a cluster (``categorical``).
        highlight: indices drawn larger with a dark rim (the medoids).
    """
    xy, share = pca_2d(vectors)
    n = xy.shape[0]
    step = max(1, -(-n // MAP_MAX_POINTS))
    shown = np.unique(np.concatenate([np.arange(0, n, step), np.asarray(highlight, int)]))
    inner = MAP_SIZE - 2 * MAP_MARGIN
    lo, hi = xy.min(axis=0) if n else np.zeros(2), xy.max(axis=0) if n else np.ones(2)
    span = np.where(hi - lo > 0, hi - lo, 1.0)
    px = MAP_MARGIN + (xy - lo) / span * inner
    px[:, 1] = MAP_SIZE - px[:, 1]  # PC2 up
    colours = _colours(np.asarray(colour_by), categorical) if n else []
    special = set(int(i) for i in highlight)
    dots = []
    for i in shown:
        big = int(i) in special
        rim = ' stroke="#222" stroke-width="1.5"' if big else ""
        dots.append(
            f'<circle cx="{px[i, 0]:.1f}" cy="{px[i, 1]:.1f}" r="{5 if big else 2.5}" '
            f'fill="{colours[i]}" fill-opacity="{1 if big else 0.75}"{rim}/>'
        )
    label = (
        f'<text x="{MAP_SIZE / 2}" y="{MAP_SIZE - 6}" text-anchor="middle" font-size="11">'
        f"PC1 ({share[0]:.0%})</text>"
        f'<text x="10" y="{MAP_SIZE / 2}" font-size="11" text-anchor="middle" '
        f'transform="rotate(-90 10 {MAP_SIZE / 2})">PC2 ({share[1]:.0%})</text>'
    )
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{MAP_SIZE}" height="{MAP_SIZE}" '
        f'viewBox="0 0 {MAP_SIZE} {MAP_SIZE}" role="img"><title>{html.escape(title)}</title>'
        f'<rect width="100%" height="100%" fill="#fafaf7"/>{"".join(dots)}{label}</svg>'
    )
