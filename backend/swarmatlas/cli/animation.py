"""``--format gif|mp4|webm``, ``--fps`` and ``--size`` of the commands that write animations."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from swarmatlas.render.gif import DEFAULT_FPS


def add_animation_options(p: argparse.ArgumentParser, *, size: bool = True) -> None:
    """The animation options; the GIF, 25 fps, 300 px stay the defaults (the same bytes)."""
    p.add_argument(
        "--format",
        choices=("gif", "mp4", "webm"),
        default="gif",
        help="animation format (default gif; mp4 and webm need the video extra)",
    )
    p.add_argument(
        "--fps",
        type=float,
        default=DEFAULT_FPS,
        help="frames per second of the animation (default %(default)s)",
    )
    if size:
        p.add_argument(
            "--size",
            type=int,
            default=None,
            help="side of the animation in pixels (default 300; even for mp4/webm)",
        )


def animation_check(args: argparse.Namespace) -> str | None:
    """What is wrong with the options (a message naming the option), or None; the video extra
    is looked for before anything is simulated."""
    from swarmatlas.errors import InvalidInputError
    from swarmatlas.render.video import check_animation_options, ffmpeg_module

    size = 300 if args.size is None else args.size
    try:
        check_animation_options(args.format, args.fps, size)
        if args.format != "gif":
            ffmpeg_module()
    except InvalidInputError as exc:
        return f"--{exc.field}: {exc}" if exc.field else str(exc)
    return None


def write_animation(
    traj: object, path: Path, args: argparse.Namespace, *, model: Any = None
) -> None:
    """Write ``traj``'s animation to ``path`` as the options say (checked before); ``model``:
    the run's capability model (its colours and legend; None = the paper's look)."""
    from swarmatlas.render.gif import render_gif
    from swarmatlas.render.video import render_video

    size = 300 if args.size is None else args.size
    if args.format == "gif":
        render_gif(traj, path, size=size, fps=args.fps, model=model)
    else:
        render_video(traj, path, format=args.format, size=size, fps=args.fps, model=model)
