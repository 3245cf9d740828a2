"""Pictures for people: animated GIFs and still PNGs of a run, drawn in numba, encoded by Pillow.

Type A agents are filled red discs and type B filled green ones (radius 5 world units, scaled),
each trailed by a fading curve of its recent path, on a plain background with the arena's wall
rectangle drawn faintly. Frames are palette-index buffers with a fixed 22-colour palette, handed
to Pillow in ``"P"`` mode, so no quantisation runs and the same trajectory always gives the same
bytes.

Under a capability model other than the paper's (``model=``), or for a trajectory with more than
two types, each type has its own Okabe-Ito colour and the picture carries a legend (type letter,
swatch, agent count): :mod:`swarmatlas.render.look`. Sensors are not drawn (as for the paper).
"""

from __future__ import annotations

import io
import os
from typing import TYPE_CHECKING, Literal

import numpy as np
from PIL import Image

from swarmatlas.render._frames import BG, N_COLOURS, N_SHADES, body_index, draw_frames
from swarmatlas.render._input import AGENT_RADIUS, WORLD_SIZE, RenderError, check_trajectory
from swarmatlas.render.legend import legend_bitmap, legend_scale, stamp_legend
from swarmatlas.render.look import PAPER_LOOK, Look, look_for, model_palette

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel

Theme = Literal["light", "dark"]

MIN_SIZE = 32
MAX_SIZE = 2000
MAX_FPS = 50  # browsers slow GIF frames shorter than 20 ms down to 100 ms
DEFAULT_TRAIL_TICKS = 100
DEFAULT_FPS = 25

# (background, wall, trail A, trail B, body A, body B, rim A, rim B), RGB.
_THEMES: dict[str, tuple[tuple[int, int, int], ...]] = {
    "light": (
        (250, 250, 247),
        (200, 200, 196),
        (214, 48, 49),
        (32, 150, 72),
        (226, 40, 40),
        (30, 170, 70),
        (140, 20, 20),
        (15, 95, 40),
    ),
    "dark": (
        (18, 18, 22),
        (70, 70, 78),
        (235, 80, 80),
        (70, 200, 110),
        (245, 70, 70),
        (60, 215, 105),
        (255, 170, 170),
        (170, 255, 195),
    ),
}


def palette(theme: Theme = "light", look: Look = PAPER_LOOK) -> np.ndarray:
    """The palette of a theme as ``(n_colours, 3)`` uint8 (layout in ``_frames``): the paper's
    fixed ``(N_COLOURS, 3)`` one, or a model's (``look``, :func:`look.model_palette`).

    Trail shades blend linearly from the background to the trail colour: shade ``s`` of
    ``N_SHADES`` has weight ``0.2 + 0.8 s / (N_SHADES - 1)`` on the trail colour (0.2 .. 1).
    """
    if theme not in _THEMES:
        raise RenderError(f"theme must be one of {sorted(_THEMES)}, got {theme!r}")
    bg, wall, trail_a, trail_b, body_a, body_b, rim_a, rim_b = (
        np.array(c, dtype=np.float64) for c in _THEMES[theme]
    )
    if not look.is_paper:
        return model_palette(theme, look, bg, wall)
    w = 0.2 + 0.8 * np.arange(N_SHADES, dtype=np.float64)[:, None] / (N_SHADES - 1)
    shades_a = bg + w * (trail_a - bg)
    shades_b = bg + w * (trail_b - bg)
    rows = [bg[None], wall[None], shades_a, shades_b, np.stack([body_a, body_b, rim_a, rim_b])]
    pal = np.rint(np.concatenate(rows)).astype(np.uint8)
    assert pal.shape == (N_COLOURS, 3)
    return pal


def _positive_int(name: str, value: object, lo: int, hi: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise RenderError(f"{name} must be an integer, got {value!r}")
    if value < lo or (hi is not None and value > hi):
        allowed = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise RenderError(f"{name} must be {allowed}, got {value}")
    return int(value)


def _style(size: int) -> tuple[int, float, float]:
    """Trail width (px), body radius (px) and rim width (px) for an output side of ``size``."""
    scale = size / WORLD_SIZE
    trail_width = max(1, round(1.2 * scale))
    body_radius = max(AGENT_RADIUS * scale, 1.5)
    rim_width = 0.0 if body_radius < 2.5 else max(0.6, 0.8 * scale)
    return trail_width, body_radius, rim_width


def frame_ticks(n_ticks: int, frame_every: int) -> np.ndarray:
    """Ticks drawn for a run of ``n_ticks`` ticks: ``0, k, 2k, ...`` plus the last tick.

    Returns:
        ``(F,)`` int64, strictly increasing, first 0 and last ``n_ticks``.
    """
    ticks = np.arange(0, n_ticks + 1, frame_every, dtype=np.int64)
    if ticks[-1] != n_ticks:
        ticks = np.append(ticks, np.int64(n_ticks))
    return ticks


def render_frames(
    traj: object,
    *,
    size: int = 300,
    frame_every: int = 10,
    trail_ticks: int = DEFAULT_TRAIL_TICKS,
    ticks: np.ndarray | None = None,
    model: CapabilityModel | None = None,
) -> np.ndarray:
    """Palette-index frames of a run (see ``palette`` for the colours).

    Args:
        traj: a ``TrajectoryLike`` (positions ``(T+1, N, 2)``, types ``(N,)``; sensors unused).
        size: side of the square picture in pixels, in [32, 2000].
        frame_every: ticks between frames (the last tick is always included), >= 1.
        trail_ticks: length of each agent's fading trail in ticks, >= 0.
        ticks: explicit ``(F,)`` ticks to draw instead of ``frame_every`` (each in [0, T]).
        model: the capability model the run is of (None: the paper's look for types 0/1);
            a non-paper model's frames carry the legend and use :func:`picture_look`'s palette.

    Returns:
        ``(F, size, size)`` uint8 palette indices, ``[frame, row = y, col = x]``.
    """
    return draw_pictures(
        traj, size=size, frame_every=frame_every, trail_ticks=trail_ticks, ticks=ticks, model=model
    )[0]


def picture_look(traj: object, model: CapabilityModel | None = None) -> Look:
    """The :class:`~swarmatlas.render.look.Look` (palette) the pictures of ``traj`` use."""
    return look_for(check_trajectory(traj, need_sensors=False).types, model)


def draw_pictures(
    traj: object,
    *,
    size: int = 300,
    frame_every: int = 10,
    trail_ticks: int = DEFAULT_TRAIL_TICKS,
    ticks: np.ndarray | None = None,
    model: CapabilityModel | None = None,
) -> tuple[np.ndarray, Look]:
    """:func:`render_frames` and the look (palette) its indices refer to: ``palette(theme,
    look)[frames]`` is the RGB pictures."""
    arrays = check_trajectory(traj, need_sensors=False)
    look = look_for(arrays.types, model)
    size = _positive_int("size", size, MIN_SIZE, MAX_SIZE)
    frame_every = _positive_int("frame_every", frame_every, 1)
    trail_ticks = _positive_int("trail_ticks", trail_ticks, 0)
    n_ticks = arrays.positions.shape[0] - 1
    if ticks is None:
        ticks = frame_ticks(n_ticks, frame_every)
    else:
        ticks = np.ascontiguousarray(ticks, dtype=np.int64).reshape(-1)
        if ticks.size == 0 or ticks.min() < 0 or ticks.max() > n_ticks:
            raise RenderError(f"ticks must be a non-empty list of ticks in [0, {n_ticks}]")
    trail_width, body_radius, rim_width = _style(size)
    frames = draw_frames(
        arrays.positions,
        arrays.types,
        ticks,
        size,
        trail_ticks,
        trail_width,
        body_radius,
        rim_width,
        look.n_types,
    )
    if look.letters:
        m = look.n_types
        counts = np.bincount(arrays.types, minlength=m)
        bodies = [body_index(m, t) for t in range(m)]
        scale = legend_scale(size)
        legend = legend_bitmap(
            look.letters, counts, bodies, ink=look.ink, background=BG, scale=scale
        )
        stamp_legend(frames, legend, scale)
    return frames, look


def _to_image(frame: np.ndarray, pal_bytes: bytes) -> Image.Image:
    im = Image.frombuffer("P", (frame.shape[1], frame.shape[0]), frame.tobytes(), "raw", "P", 0, 1)
    im.putpalette(pal_bytes)
    return im


def _finish(data: bytes, path: str | os.PathLike[str] | None) -> bytes:
    if path is not None:
        with open(path, "wb") as fh:
            fh.write(data)
    return data


def render_gif(
    traj: object,
    path: str | os.PathLike[str] | None = None,
    *,
    size: int = 300,
    frame_every: int = 10,
    trail_ticks: int = DEFAULT_TRAIL_TICKS,
    fps: float = DEFAULT_FPS,
    hold_last: float = 1.0,
    theme: Theme = "light",
    model: CapabilityModel | None = None,
) -> bytes:
    """An endlessly looping animated GIF of a whole run.

    Args:
        traj: a ``TrajectoryLike``; only ``positions`` and ``types`` are drawn.
        path: if given, the GIF is also written there.
        size: side of the square picture in pixels, in [32, 2000].
        frame_every: ticks between frames; ticks 0, k, 2k, ... and the last tick are drawn.
        trail_ticks: length of each agent's fading trail in ticks, >= 0.
        fps: frames per second when played, in (0, 50].
        hold_last: extra seconds the last frame stays up before the loop restarts, >= 0.
        theme: ``"light"`` or ``"dark"`` background.
        model: the run's capability model (colours and legend; see :func:`render_frames`).

    Returns:
        The GIF file's bytes (same trajectory and arguments, same bytes).
    """
    fps_f = float(fps)
    if not 0 < fps_f <= MAX_FPS:
        raise RenderError(f"fps must be in (0, {MAX_FPS}], got {fps!r}")
    hold = float(hold_last)
    if not 0 <= hold <= 60:
        raise RenderError(f"hold_last must be in [0, 60] seconds, got {hold_last!r}")
    palette(theme)  # a bad theme fails before anything is drawn
    frames, look = draw_pictures(
        traj, size=size, frame_every=frame_every, trail_ticks=trail_ticks, model=model
    )
    pal_bytes = palette(theme, look).tobytes()
    images = [_to_image(f, pal_bytes) for f in frames]
    frame_ms = round(1000.0 / fps_f)
    durations = [frame_ms] * len(images)
    durations[-1] += round(1000.0 * hold)
    buf = io.BytesIO()
    images[0].save(
        buf,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        duration=durations,
        loop=0,
        optimize=False,
        disposal=1,
    )
    return _finish(buf.getvalue(), path)


def render_png(
    traj: object,
    path: str | os.PathLike[str] | None = None,
    *,
    size: int = 300,
    trail_ticks: int = DEFAULT_TRAIL_TICKS,
    tick: int | None = None,
    theme: Theme = "light",
    model: CapabilityModel | None = None,
) -> bytes:
    """A still PNG of one tick (by default the last) with its trail.

    Args:
        traj: a ``TrajectoryLike``; only ``positions`` and ``types`` are drawn.
        path: if given, the PNG is also written there.
        size: side of the square picture in pixels, in [32, 2000].
        trail_ticks: length of each agent's fading trail in ticks, >= 0.
        tick: the tick to draw, in [0, T]; ``None`` = the last tick T.
        theme: ``"light"`` or ``"dark"`` background.
        model: the run's capability model (colours and legend; see :func:`render_frames`).

    Returns:
        The PNG file's bytes (palette PNG; same input, same bytes).
    """
    arrays = check_trajectory(traj, need_sensors=False)
    n_ticks = arrays.positions.shape[0] - 1
    t = n_ticks if tick is None else _positive_int("tick", tick, 0, n_ticks)
    palette(theme)  # a bad theme fails before anything is drawn
    one = np.array([t], dtype=np.int64)
    frames, look = draw_pictures(arrays, size=size, trail_ticks=trail_ticks, ticks=one, model=model)
    pal_bytes = palette(theme, look).tobytes()
    buf = io.BytesIO()
    _to_image(frames[0], pal_bytes).save(buf, format="PNG", optimize=False, compress_level=6)
    return _finish(buf.getvalue(), path)
