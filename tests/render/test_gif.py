"""Pictures for people: GIF/PNG structure, colours, trails, determinism, argument errors."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageSequence

from swarmatlas.render import RenderError
from swarmatlas.render._frames import BODY_A, BODY_B, N_SHADES, RIM_A, RIM_B, TRAIL0, WALL
from swarmatlas.render.gif import frame_ticks, palette, render_frames, render_gif, render_png
from tests.render.synthetic import circling, single, stationary


def _decoded_frames(data: bytes) -> list[np.ndarray]:
    with Image.open(io.BytesIO(data)) as im:
        return [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(im)]


def test_frame_ticks_start_at_zero_step_evenly_and_always_include_the_last_tick() -> None:
    np.testing.assert_array_equal(frame_ticks(1200, 10), np.arange(0, 1201, 10))
    np.testing.assert_array_equal(frame_ticks(25, 10), [0, 10, 20, 25])
    np.testing.assert_array_equal(frame_ticks(3, 10), [0, 3])


def test_gif_decodes_losslessly_to_the_drawn_frames_and_loops_forever() -> None:
    traj = circling(steps=95, n_agents=8)
    data = render_gif(traj, size=120, frame_every=10, trail_ticks=30, fps=20, hold_last=0.5)
    expected = palette("light")[render_frames(traj, size=120, frame_every=10, trail_ticks=30)]
    decoded = _decoded_frames(data)
    assert len(decoded) == 11  # ticks 0, 10, ..., 90 and 95
    for got, want in zip(decoded, expected, strict=True):
        np.testing.assert_array_equal(got, want)
    with Image.open(io.BytesIO(data)) as im:
        assert im.format == "GIF" and im.size == (120, 120)
        assert im.info["loop"] == 0
        durations = []
        for f in ImageSequence.Iterator(im):
            durations.append(f.info["duration"])
        assert durations[:-1] == [50] * 10 and durations[-1] == 550


def test_gif_and_png_are_deterministic_and_written_to_path(tmp_path: Path) -> None:
    traj = circling(steps=60)
    a = render_gif(traj, tmp_path / "a.gif", size=100)
    b = render_gif(circling(steps=60), size=100)
    assert a == b and (tmp_path / "a.gif").read_bytes() == a
    p = render_png(traj, tmp_path / "a.png", size=100)
    assert p == render_png(traj, size=100) and (tmp_path / "a.png").read_bytes() == p


def test_png_is_the_last_gif_frame() -> None:
    traj = circling(steps=47)
    gif_last = _decoded_frames(render_gif(traj, size=150, trail_ticks=20))[-1]
    with Image.open(io.BytesIO(render_png(traj, size=150, trail_ticks=20))) as im:
        assert im.format == "PNG" and im.mode == "P"
        png = np.asarray(im.convert("RGB"))
    np.testing.assert_array_equal(png, gif_last)


def test_type_a_is_a_filled_red_disc_and_type_b_a_filled_green_one() -> None:
    pal = palette("light").astype(int)
    for kind, body, rim in [(0, BODY_A, RIM_A), (1, BODY_B, RIM_B)]:
        frame = render_frames(single(250, 100, 0.0, kind=kind), size=500, trail_ticks=0)[-1]
        ys, xs = np.nonzero((frame == body) | (frame == rim))
        # radius 5 world units at 1 px per unit: a full disc of about pi 25 pixels
        assert 70 <= len(xs) <= 90
        assert abs(xs.mean() - 249.5) < 0.5 and abs(ys.mean() - 99.5) < 0.5
        assert frame[100, 250] == body  # filled, not an outline
        red, green = pal[body][0], pal[body][1]
        assert (red > 2 * green) if kind == 0 else (green > 2 * red)


def test_trails_follow_the_recent_path_and_fade_with_age() -> None:
    # One agent moving right along y = 250 at 2 units per tick.
    steps = 100
    x = 50 + 2.0 * np.arange(steps + 1)
    traj = single(0, 0, 0.0, steps=steps)
    traj.positions[:, 0, 0] = x
    traj.positions[:, 0, 1] = 250
    frame = render_frames(traj, size=500, trail_ticks=50)[-1]
    row = frame[250]
    trail = (row >= TRAIL0) & (row < TRAIL0 + N_SHADES)
    cols = np.nonzero(trail)[0]
    # The trail covers the last 50 ticks (x from 150 to 250) behind the body.
    assert cols.min() == 150 and cols.max() >= 240
    assert not trail[:150].any()
    shades = row[cols] - TRAIL0
    assert np.all(np.diff(shades.astype(int)) >= 0)  # stronger towards the agent
    assert shades[0] == 0 and shades[-1] == N_SHADES - 1
    # Trail colours go from faint (near background) to strong.
    pal = palette("light").astype(int)
    bg = pal[0]
    dist = [np.abs(pal[TRAIL0 + s] - bg).sum() for s in range(N_SHADES)]
    assert all(a < b for a, b in zip(dist, dist[1:], strict=False))


def test_wall_rectangle_is_drawn_faintly_at_the_arena_walls() -> None:
    frame = render_frames(stationary(steps=2), size=500, trail_ticks=0)[0]
    assert frame[15, 200] == WALL and frame[484, 200] == WALL and frame[200, 15] == WALL
    pal = palette("light").astype(int)
    assert 0 < np.abs(pal[WALL] - pal[0]).sum() < np.abs(pal[BODY_A] - pal[0]).sum()


def test_moving_and_stationary_swarms_give_different_pictures() -> None:
    moving = render_png(circling(steps=200, n_agents=12))
    still = render_png(stationary(steps=200, n_agents=12))
    assert moving != still


def test_dark_theme_has_a_dark_background_and_light_theme_a_light_one() -> None:
    assert palette("dark")[0].sum() < 100 < 600 < palette("light")[0].sum()
    assert render_png(circling(steps=10), theme="dark") != render_png(circling(steps=10))


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"size": 10}, "size"),
        ({"size": 300.0}, "size"),
        ({"frame_every": 0}, "frame_every"),
        ({"trail_ticks": -1}, "trail_ticks"),
        ({"fps": 0}, "fps"),
        ({"fps": 120}, "fps"),
        ({"hold_last": -1}, "hold_last"),
        ({"theme": "pink"}, "theme"),
    ],
)
def test_bad_gif_arguments_raise_an_error_naming_the_argument(
    kwargs: dict[str, object], field: str
) -> None:
    with pytest.raises(RenderError, match=field):
        render_gif(circling(steps=5), **kwargs)  # type: ignore[arg-type]


def test_png_tick_selects_the_frame_and_is_checked() -> None:
    traj = circling(steps=30)
    assert render_png(traj, tick=0) != render_png(traj)
    with pytest.raises(RenderError, match="tick"):
        render_png(traj, tick=31)
