"""The 50 x 50 "timeless" capture used by the image embeddings (spec §5.2, decisions table).

The last 159 frames of a run (``positions[-159:]``; for a shorter run every frame after the
initial placement) are drawn on top of each other on one black 500 x 500 canvas: per frame the
wall rectangle (200, 200, 200), then per agent in list order its sensor ray (15 px, red
(255, 0, 0) when the sensor reads 0, green (0, 255, 0) when 1), its 1-px body outline (radius 5)
and its 10-px heading line in the body colour. Body colour: white for both types in the grey
variant; A red (255, 0, 0), B green (0, 255, 0) in the colour variant. Capability models: types
C blue (0, 0, 255) and D yellow (255, 255, 0); with two sensors the ray is green while any
sensor reads 1.

- The grey image is the *blue byte* of the grey-variant drawing, as in the reference: bodies 255,
  walls 200, sensor rays 0 (they vanish, and erase what they cross).
- The colour image is the RGB drawing of the colour variant.
- Both are 10 x 10 box means of the 500 x 500 drawing, rounded half up (``floor(mean + 1/2)``,
  exact integer arithmetic), which is what an area resize does for an exact 10x reduction.
- Arrays are row-major ``[row = y, col = x]``. The reference's pygame arrays are transposed
  (``[x, y]``); we do not copy that, so anything trained here must also be fed from here.
- Agent centres and line ends are rounded half up to whole pixels (1 world unit = 1 pixel).
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from swarmatlas.render._input import RenderError, check_trajectory
from swarmatlas.render._timeless import CANVAS, N_CODES, box_mean_lut, draw_overlay

#: Frames overlaid in a capture (loop indices 1041..1199 of a 1,200-tick reference run).
CAPTURE_FRAMES = 159
CAPTURE_SIZE = 50
BLOCK = CANVAS // CAPTURE_SIZE

Variant = Literal["grey", "colour"]

# Per drawing code (EMPTY, WALL, RAY_OFF, RAY_ON, BODY_A, BODY_B, BODY_C, BODY_D) -> pixel values.
# Types C and D (capability models of 3 or 4 types; never drawn for the paper's, whose captures
# keep their bytes) are white in the grey variant like every body, and blue and yellow in the
# colour one: the two primaries' mixes left after A's red and B's green.
_GREY_RGB = np.array(
    [[0, 0, 0], [200, 200, 200], [255, 0, 0], [0, 255, 0]] + [[255, 255, 255]] * 4,
    dtype=np.uint8,
)
_COLOUR_RGB = np.array(
    [[0, 0, 0], [200, 200, 200], [255, 0, 0], [0, 255, 0], [255, 0, 0], [0, 255, 0]]
    + [[0, 0, 255], [255, 255, 0]],
    dtype=np.uint8,
)
_GREY_LUT = np.ascontiguousarray(_GREY_RGB[:, 2:3])  # the blue byte
_BOTH_LUT = np.ascontiguousarray(np.concatenate([_GREY_LUT, _COLOUR_RGB], axis=1))
assert _GREY_RGB.shape[0] == N_CODES and _COLOUR_RGB.shape[0] == N_CODES


def _codes(traj: object) -> np.ndarray:
    arrays = check_trajectory(traj)
    n_frames = arrays.positions.shape[0]
    if n_frames < 2:
        raise RenderError(
            "trajectory.positions must hold at least one tick after the initial placement "
            f"(T+1 >= 2 frames) to be captured, got {n_frames} frame"
        )
    first = max(1, n_frames - CAPTURE_FRAMES)
    return draw_overlay(arrays.positions, arrays.headings, arrays.sensors, arrays.types, first)


def capture_fullres(traj: object, *, variant: Variant = "grey") -> np.ndarray:
    """The 500 x 500 drawing before downsampling.

    Args:
        traj: a ``TrajectoryLike`` with at least one tick.
        variant: ``"grey"`` -> ``(500, 500) uint8`` blue byte; ``"colour"`` -> ``(500, 500, 3)``.

    Returns:
        The drawing, ``[row = y, col = x]``.
    """
    if variant not in ("grey", "colour"):
        raise RenderError(f"variant must be 'grey' or 'colour', got {variant!r}")
    codes = _codes(traj)
    return _GREY_LUT[codes, 0] if variant == "grey" else _COLOUR_RGB[codes]


def capture_grey(traj: object) -> np.ndarray:
    """The type-agnostic capture: ``(50, 50) uint8``, ``[row = y, col = x]``, values 0..255."""
    return box_mean_lut(_codes(traj), _GREY_LUT, BLOCK)[:, :, 0]


def capture_colour(traj: object) -> np.ndarray:
    """The type-aware capture: ``(50, 50, 3) uint8`` RGB, ``[row = y, col = x]``."""
    return box_mean_lut(_codes(traj), _COLOUR_RGB, BLOCK)


def capture_both(traj: object) -> tuple[np.ndarray, np.ndarray]:
    """``(capture_grey(traj), capture_colour(traj))`` from a single drawing pass."""
    both = box_mean_lut(_codes(traj), _BOTH_LUT, BLOCK)
    return np.ascontiguousarray(both[:, :, 0]), np.ascontiguousarray(both[:, :, 1:])
