"""The paper's pictures keep every byte through the capability-model renderers.

The digests were computed with the renderers *before* they took a model (main at a7f6f4b, the
same script as below): GIF + PNG through ``tasks.render_bytes`` for three gallery behaviours in
both themes and two sizes (one at N = 10, the paper's ``n_agents`` option), the video frames,
explicit-tick frames, the captures and both palettes.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from swarmatlas.capability import PAPER_MODEL
from swarmatlas.gallery import gallery
from swarmatlas.render.capture import capture_both, capture_fullres
from swarmatlas.render.gif import palette, render_frames, render_png
from swarmatlas.render.video import video_frames
from swarmatlas.sim.simulate import simulate
from swarmatlas.workers import tasks

RUNS = [(0, 2, 24, 300), (5, 7, 24, 240), (12, 3, 10, 200)]  # (behaviour, seed, N, steps)
RECORDED = {
    "bytes-0-2-24-300-light-300": "0e0b722cb803862772e4",
    "bytes-0-2-24-300-light-64": "d64377fe2a21143b8cb4",
    "bytes-0-2-24-300-dark-300": "4dcfbdd36ea185e9290c",
    "bytes-0-2-24-300-dark-64": "fefd76ccdf488e614eb3",
    "video-0": "a9d565156048c9319348",
    "frames-0": "37e26212120eb5f70169",
    "capture-0": "588b64c39defad13ef4f",
    "png-tick-0": "18501b569aa626ae9280",
    "bytes-5-7-24-240-light-300": "96e7d17d701f1f2c2c81",
    "bytes-5-7-24-240-light-64": "a9e38d16a42db01f6275",
    "bytes-5-7-24-240-dark-300": "437b75d017970fa6540b",
    "bytes-5-7-24-240-dark-64": "5c16a9213af45670930e",
    "video-5": "43be4c54d62976768f04",
    "frames-5": "6ef7857a084bc8cc861a",
    "capture-5": "ed8aacb2b7df13144a2b",
    "png-tick-5": "3e391dca679d8fc9baa5",
    "bytes-12-3-10-200-light-300": "443e17b597de6dd1d220",
    "bytes-12-3-10-200-light-64": "672ff0818f105d5c3c87",
    "bytes-12-3-10-200-dark-300": "3468df5805dfe1fd8f50",
    "bytes-12-3-10-200-dark-64": "8f5d3b75cd81ece21c35",
    "video-12": "3077b60a243396c62f46",
    "frames-12": "2711a9d65580c90264db",
    "capture-12": "c0819e0c23cfc218fd66",
    "png-tick-12": "8326b69e5e72edfdecff",
    "palette-light": "b02af1020d05e7a7acfc",
    "palette-dark": "efa0079e3e0cba43f858",
}


def digest(*parts: bytes | np.ndarray) -> str:
    d = hashlib.sha256()
    for p in parts:
        d.update(p if isinstance(p, bytes) else np.ascontiguousarray(p).tobytes())
    return d.hexdigest()[:20]


@pytest.mark.parametrize(("idx", "seed", "n", "steps"), RUNS)
def test_paper_render_bytes_are_unchanged(idx: int, seed: int, n: int, steps: int) -> None:
    g = gallery()[idx].genome_array()
    for theme in ("light", "dark"):
        for size in (300, 64):
            p = tasks.render_bytes(g, seed, n, steps, size=size, theme=theme)
            assert p["gif"] is not None and p["png"] is not None
            key = f"bytes-{idx}-{seed}-{n}-{steps}-{theme}-{size}"
            assert digest(p["gif"], p["png"]) == RECORDED[key], key
    # the paper's model given explicitly is the same call
    explicit = tasks.render_bytes(g, seed, n, steps, size=64, theme="dark", model=PAPER_MODEL)
    assert explicit == tasks.render_bytes(g, seed, n, steps, size=64, theme="dark")


@pytest.mark.parametrize(("idx", "seed", "n", "steps"), RUNS)
def test_paper_frames_video_and_captures_are_unchanged(
    idx: int, seed: int, n: int, steps: int
) -> None:
    traj = simulate(gallery()[idx].genome_array(), seed, n_agents=n, steps=steps, trajectory=True)
    t = traj.trajectory
    assert digest(video_frames(t, size=120, theme="dark")) == RECORDED[f"video-{idx}"]
    frames = render_frames(t, size=200, frame_every=7, trail_ticks=30)
    assert digest(frames) == RECORDED[f"frames-{idx}"]
    assert (
        digest(render_frames(t, size=200, frame_every=7, trail_ticks=30, model=PAPER_MODEL))
        == (RECORDED[f"frames-{idx}"])
    )
    grey, col = capture_both(t)
    full = capture_fullres(t, variant="colour")
    assert digest(grey, col, full) == RECORDED[f"capture-{idx}"]
    png = render_png(t, size=500, tick=50, trail_ticks=0)
    assert digest(png) == RECORDED[f"png-tick-{idx}"]


def test_paper_palettes_are_unchanged() -> None:
    for theme in ("light", "dark"):
        assert digest(palette(theme)) == RECORDED[f"palette-{theme}"]
