"""The task that writes one animation file (GIF with its own options, MP4 or WebM) of a run."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np

from swarmatlas.genome import DEFAULT_STEPS

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel


def render_animation(
    genome: np.ndarray,
    seed: int,
    n_agents: int | None = None,
    steps: int = DEFAULT_STEPS,
    path: str | None = None,
    *,
    format: str = "gif",
    fps: float = 25,
    size: int = 300,
    frame_every: int = 10,
    theme: Literal["light", "dark"] = "light",
    model: CapabilityModel | None = None,
) -> bytes:
    """Simulate one (genome, seed) with its trajectory and encode it as ``format``
    (``model``: as :func:`swarmatlas.workers.tasks.render_bytes`; None = the paper's).

    Returns:
        The file's bytes; with ``path`` they are also written there.
    """
    from swarmatlas.render.gif import render_gif
    from swarmatlas.render.video import render_video
    from swarmatlas.workers.tasks import model_trajectory

    traj = model_trajectory(genome, seed, n_agents, steps, model=model)
    look = None if model is None or model.is_paper else model
    if format == "gif":
        data = render_gif(
            traj, size=size, frame_every=frame_every, fps=fps, theme=theme, model=look
        )
    else:
        data = render_video(
            traj,
            format=format,  # type: ignore[arg-type]
            size=size,
            frame_every=frame_every,
            fps=fps,
            theme=theme,
            model=look,
        )
    if path is not None:
        Path(path).write_bytes(data)
    return data
