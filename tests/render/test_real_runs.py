"""Renders of real simulator runs (``swarmatlas.sim.simulate``)."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from swarmatlas.render.capture import capture_both, capture_fullres
from swarmatlas.render.gif import render_gif, render_png
from swarmatlas.sim.simulate import Trajectory, simulate

CYCLIC = [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]
DISPERSAL_LIKE = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, -1.0, -1.0, 8 / 24]
STILL = [0.0] * 8 + [0.5]


def _run(genome: list[float], seed: int = 1, steps: int = 300) -> Trajectory:
    traj = simulate(genome, seed, steps=steps, trajectory=True).trajectory
    assert traj is not None
    return traj


@pytest.fixture(scope="module")
def runs() -> dict[str, Trajectory]:
    return {"cyclic": _run(CYCLIC), "dispersal": _run(DISPERSAL_LIKE), "still": _run(STILL)}


def test_real_captures_hold_only_the_allowed_values(runs: dict[str, Trajectory]) -> None:
    for traj in runs.values():
        grey = capture_fullres(traj, variant="grey")
        assert set(np.unique(grey).tolist()) <= {0, 200, 255}
        colour = capture_fullres(traj, variant="colour")
        allowed = {(0, 0, 0), (255, 0, 0), (0, 255, 0), (200, 200, 200)}
        assert {tuple(int(v) for v in c) for c in np.unique(colour.reshape(-1, 3), axis=0)} <= (
            allowed
        )


def test_different_genomes_give_different_captures(runs: dict[str, Trajectory]) -> None:
    caps = {name: capture_both(traj) for name, traj in runs.items()}
    names = list(caps)
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            assert not np.array_equal(caps[a][0], caps[b][0]), (a, b)
            assert not np.array_equal(caps[a][1], caps[b][1]), (a, b)


def test_same_genome_and_seed_give_the_same_bytes() -> None:
    a, b = _run(CYCLIC, seed=5, steps=200), _run(CYCLIC, seed=5, steps=200)
    assert capture_both(a)[1].tobytes() == capture_both(b)[1].tobytes()
    assert render_gif(a, size=100) == render_gif(b, size=100)


def test_real_run_gif_has_one_frame_per_10_ticks_plus_the_last(
    runs: dict[str, Trajectory],
) -> None:
    data = render_gif(runs["cyclic"])
    with Image.open(io.BytesIO(data)) as im:
        assert im.size == (300, 300) and getattr(im, "n_frames", 1) == 31
    assert render_png(runs["cyclic"])[:8] == b"\x89PNG\r\n\x1a\n"
