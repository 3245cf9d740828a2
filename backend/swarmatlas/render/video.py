"""Videos for people: MP4 (H.264) and WebM (VP9) of a run, from the GIF's own frames.

The frames are :func:`swarmatlas.render.gif.render_frames`' palette-index frames mapped through
the same fixed palette, so a video shows exactly what the GIF shows. They are piped to the
ffmpeg binary that the optional ``video`` extra (``imageio-ffmpeg``) ships; the default install
has no ffmpeg, and asking it for a video raises :class:`VideoUnavailableError` naming the extra.

Determinism: the encoders run single-threaded with ffmpeg's ``bitexact`` flags and no metadata
(no date, no random WebM segment id), so the same trajectory and options give the same bytes
with the same ffmpeg build (checked by ``tests/render/test_video.py``). Another ffmpeg build may
encode differently; the decoded frames come from the same pictures either way.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.render._input import RenderError
from swarmatlas.render.gif import (
    DEFAULT_FPS,
    DEFAULT_TRAIL_TICKS,
    MAX_SIZE,
    MIN_SIZE,
    Theme,
    draw_pictures,
    palette,
)

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel

VideoFormat = Literal["mp4", "webm"]
#: Every animation format, the GIF first: it is the default everywhere.
ANIMATION_FORMATS: tuple[str, ...] = ("gif", "mp4", "webm")
VIDEO_FORMATS: tuple[str, ...] = ("mp4", "webm")
MEDIA_TYPES = {"gif": "image/gif", "mp4": "video/mp4", "webm": "video/webm"}
MAX_VIDEO_FPS = 60
VIDEO_EXTRA = "video"

# Quality settings: constant quality, single thread and bitexact muxing (see the module doc).
_COMMON = ["-threads", "1", "-fflags", "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1"]
_CODECS: dict[str, tuple[str, list[str]]] = {
    "mp4": ("libx264", ["-preset", "medium", "-crf", "23", "-movflags", "+faststart"]),
    "webm": ("libvpx-vp9", ["-row-mt", "0", "-b:v", "0", "-crf", "32", "-deadline", "good"]),
}


class VideoUnavailableError(InvalidInputError):
    """MP4/WebM asked of an install without the ``video`` extra (HTTP 422 on ``format``)."""


def ffmpeg_module() -> Any:
    """``imageio_ffmpeg``, which ships the ffmpeg binary (imported lazily: an optional extra).

    Raises:
        VideoUnavailableError: the ``video`` extra is not installed.
    """
    try:
        import imageio_ffmpeg
    except ImportError:
        raise VideoUnavailableError(
            f"MP4 and WebM need the optional '{VIDEO_EXTRA}' extra "
            f"(pip install 'swarmatlas[{VIDEO_EXTRA}]'), which this install does not have; "
            "format 'gif' works without it",
            field="format",
        ) from None
    return imageio_ffmpeg


def check_animation_options(fmt: str, fps: float, size: int) -> tuple[str, float, int]:
    """Validate an animation request's ``format``, ``fps`` and ``size``.

    GIF: fps in [1, 50] (browsers slow faster GIFs), any size in [32, 2000]. MP4/WebM: fps in
    [1, 60], an even size in [32, 2000] (the encoders' 4:2:0 colour needs even sides).

    Raises:
        InvalidInputError: the message names the field and what is allowed.
    """
    if fmt not in ANIMATION_FORMATS:
        raise InvalidInputError(
            f"format must be one of {', '.join(ANIMATION_FORMATS)}, got {fmt!r}", field="format"
        )
    top = 50 if fmt == "gif" else MAX_VIDEO_FPS
    if isinstance(fps, bool) or not isinstance(fps, int | float) or not 1 <= float(fps) <= top:
        raise InvalidInputError(f"fps must be in [1, {top}] for {fmt}, got {fps!r}", field="fps")
    if isinstance(size, bool) or not isinstance(size, int | np.integer):
        raise InvalidInputError(f"size must be an integer, got {size!r}", field="size")
    if not MIN_SIZE <= size <= MAX_SIZE:
        raise InvalidInputError(
            f"size must be in [{MIN_SIZE}, {MAX_SIZE}] pixels, got {size}", field="size"
        )
    if fmt != "gif" and size % 2:
        raise InvalidInputError(
            f"size must be an even number of pixels for {fmt} (4:2:0 colour), got {size}",
            field="size",
        )
    return fmt, float(fps), int(size)


def video_frames(
    traj: object,
    *,
    size: int = 300,
    frame_every: int = 10,
    trail_ticks: int = DEFAULT_TRAIL_TICKS,
    fps: float = DEFAULT_FPS,
    hold_last: float = 1.0,
    theme: Theme = "light",
    model: CapabilityModel | None = None,
) -> np.ndarray:
    """The RGB frames a video shows: the GIF's frames, the last repeated for ``hold_last`` s
    (``model``: the run's capability model, its colours and legend as in the GIF).

    Returns:
        ``(F + round(hold_last * fps), size, size, 3)`` uint8 RGB.
    """
    if not 0 <= float(hold_last) <= 60:
        raise RenderError(f"hold_last must be in [0, 60] seconds, got {hold_last!r}")
    palette(theme)  # a bad theme fails before anything is drawn
    frames, look = draw_pictures(
        traj, size=size, frame_every=frame_every, trail_ticks=trail_ticks, model=model
    )
    held = round(float(hold_last) * float(fps))
    if held:
        frames = np.concatenate([frames, np.repeat(frames[-1:], held, axis=0)])
    return palette(theme, look)[frames]


def render_video(
    traj: object,
    path: str | os.PathLike[str] | None = None,
    *,
    format: VideoFormat = "mp4",
    size: int = 300,
    frame_every: int = 10,
    trail_ticks: int = DEFAULT_TRAIL_TICKS,
    fps: float = DEFAULT_FPS,
    hold_last: float = 1.0,
    theme: Theme = "light",
    model: CapabilityModel | None = None,
) -> bytes:
    """An MP4 (H.264, yuv420p) or WebM (VP9) of a whole run; the same frames as the GIF.

    Args:
        traj: a ``TrajectoryLike``; only ``positions`` and ``types`` are drawn.
        path: if given, the video is also written there.
        format: ``"mp4"`` or ``"webm"``.
        size: side of the square picture in pixels, even, in [32, 2000].
        frame_every: ticks between frames; ticks 0, k, 2k, ... and the last tick are drawn.
        trail_ticks: length of each agent's fading trail in ticks, >= 0.
        fps: frames per second, in [1, 60].
        hold_last: seconds the last frame stays (repeated frames), in [0, 60].
        theme: ``"light"`` or ``"dark"`` background.
        model: the run's capability model (colours and legend as in the GIF).

    Returns:
        The file's bytes (same trajectory, options and ffmpeg build: same bytes).

    Raises:
        InvalidInputError: a bad option (``RenderError`` for the drawing's own), or
            :class:`VideoUnavailableError` without the ``video`` extra.
    """
    if format not in VIDEO_FORMATS:
        raise InvalidInputError(
            f"format must be one of {', '.join(VIDEO_FORMATS)}, got {format!r}", field="format"
        )
    check_animation_options(format, fps, size)
    ffmpeg = ffmpeg_module()
    rgb = video_frames(
        traj,
        size=size,
        frame_every=frame_every,
        trail_ticks=trail_ticks,
        fps=fps,
        hold_last=hold_last,
        theme=theme,
        model=model,
    )
    data = _encode(ffmpeg, rgb, format, float(fps))
    if path is not None:
        Path(path).write_bytes(data)
    return data


def _encode(ffmpeg: Any, rgb: np.ndarray, fmt: str, fps: float) -> bytes:
    """Pipe ``(F, H, W, 3)`` uint8 frames through ffmpeg into a temporary file; its bytes."""
    codec, params = _CODECS[fmt]
    height, width = rgb.shape[1], rgb.shape[2]
    with tempfile.TemporaryDirectory(prefix="swarmatlas-video-") as tmp:
        out = os.path.join(tmp, f"video.{fmt}")
        kwargs: dict[str, Any] = {
            "fps": fps,
            "codec": codec,
            "pix_fmt_in": "rgb24",
            "pix_fmt_out": "yuv420p",
            "macro_block_size": 1,  # sides are even already; never rescale the picture
            "quality": None,
            "ffmpeg_log_level": "error",
            "output_params": _COMMON + params,
        }
        writer = ffmpeg.write_frames(out, (width, height), **kwargs)
        writer.send(None)  # start ffmpeg
        try:
            for frame in rgb:
                writer.send(np.ascontiguousarray(frame))
        finally:
            writer.close()
        return Path(out).read_bytes()
