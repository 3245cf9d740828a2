"""The task that writes one animation file (GIF with its own options, MP4 or WebM) of a run."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np

from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS


def render_animation(
    genome: np.ndarray,
    seed: int,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    path: str | None = None,
    *,
    format: str = "gif",
    fps: float = 25,
    size: int = 300,
    frame_every: int = 10,
    theme: Literal["light", "dark"] = "light",
) -> bytes:
    """Simulate one (genome, seed) with its trajectory and encode it as ``format``.

    Returns:
        The file's bytes; with ``path`` they are also written there.
    """
    from swarmatlas.render.gif import render_gif
    from swarmatlas.render.video import render_video
    from swarmatlas.sim.simulate import simulate

    traj = simulate(genome, int(seed), n_agents=n_agents, steps=steps, trajectory=True).trajectory
    if format == "gif":
        data = render_gif(traj, size=size, frame_every=frame_every, fps=fps, theme=theme)
    else:
        data = render_video(
            traj,
            format=format,  # type: ignore[arg-type]
            size=size,
            frame_every=frame_every,
            fps=fps,
            theme=theme,
        )
    if path is not None:
        Path(path).write_bytes(data)
    return data
