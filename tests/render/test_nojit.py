"""The kernels give the same results as plain Python (``NUMBA_DISABLE_JIT=1``) as jitted."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from swarmatlas.render.capture import capture_both
from swarmatlas.render.gif import render_frames, render_gif
from tests.render.synthetic import circling

_SCRIPT = """
import sys
import numpy as np
import numba
assert numba.config.DISABLE_JIT, "NUMBA_DISABLE_JIT not in effect"
from swarmatlas.render.capture import capture_both
from swarmatlas.render.gif import render_frames, render_gif
from tests.render.synthetic import circling

traj = circling(steps=20, n_agents=3)
grey, colour = capture_both(traj)
frames = render_frames(traj, size=64, frame_every=10, trail_ticks=8)
gif = np.frombuffer(render_gif(traj, size=64, frame_every=10, trail_ticks=8), dtype=np.uint8)
np.savez(sys.argv[1], grey=grey, colour=colour, frames=frames, gif=gif)
"""


def test_unjitted_kernels_match_the_jitted_ones(tmp_path: Path) -> None:
    out = tmp_path / "nojit.npz"
    root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    subprocess.run(
        [sys.executable, "-c", _SCRIPT, str(out)], cwd=root, env=env, check=True, timeout=300
    )
    got = np.load(out)
    traj = circling(steps=20, n_agents=3)
    grey, colour = capture_both(traj)
    np.testing.assert_array_equal(got["grey"], grey)
    np.testing.assert_array_equal(got["colour"], colour)
    np.testing.assert_array_equal(
        got["frames"], render_frames(traj, size=64, frame_every=10, trail_ticks=8)
    )
    gif = render_gif(traj, size=64, frame_every=10, trail_ticks=8)
    assert got["gif"].tobytes() == gif
