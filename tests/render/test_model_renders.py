"""Pictures of capability models other than the paper's: a colour per type, a legend, captures."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image, ImageSequence

from swarmatlas.capability import PAPER_MODEL, get_model
from swarmatlas.capability.resolve import OKABE_ITO, type_colours
from swarmatlas.errors import InvalidInputError
from swarmatlas.render import RenderError
from swarmatlas.render._frames import BG, body_index, rim_index
from swarmatlas.render.capture import capture_fullres
from swarmatlas.render.gif import palette, picture_look, render_frames, render_gif, render_png
from swarmatlas.render.legend import legend_bitmap, legend_scale
from swarmatlas.render.motion import motion_capture
from swarmatlas.render.video import video_frames
from swarmatlas.workers import tasks
from tests.render.synthetic import FakeTrajectory, circling, single


def _rgb(hex_colour: str) -> tuple[int, int, int]:
    h = hex_colour.lstrip("#")
    return int(h[0:2], 16), int(h[2:4], 16), int(h[4:6], 16)


def _gif_frames(data: bytes) -> list[np.ndarray]:
    with Image.open(io.BytesIO(data)) as im:
        return [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(im)]


def _png(data: bytes) -> np.ndarray:
    with Image.open(io.BytesIO(data)) as im:
        return np.asarray(im.convert("RGB"))


def _has_colour(img: np.ndarray, rgb: tuple[int, int, int]) -> int:
    return int(np.all(img == np.array(rgb, dtype=np.uint8), axis=-1).sum())


def _genome(name: str, seed: int = 3) -> np.ndarray:
    return get_model(name).random_genomes(np.random.default_rng(seed), 1)[0]


def _expected_legend(name: str, genome: np.ndarray, size: int, theme: str) -> np.ndarray:
    """The legend's RGB pixels as they must appear in the picture (built independently of the
    renderer's own stamping: bitmap through the model's palette)."""
    model = get_model(name)
    m = model.n_types
    look = picture_look(single(250, 250, 0.0, kind=m - 1), model)
    pal = palette(theme, look)  # type: ignore[arg-type]
    bodies = [body_index(m, t) for t in range(m)]
    s = legend_scale(size)
    bitmap = legend_bitmap(
        "ABCD"[:m], model.counts(genome), bodies, ink=look.ink, background=BG, scale=s
    )
    return pal[bitmap]


def test_three_types_show_three_okabe_ito_colours_and_the_legend() -> None:
    model = get_model("three-types")
    g = _genome("three-types")
    pictures = tasks.render_bytes(g, 4, None, 200, model=model)
    assert pictures["gif"] is not None and pictures["png"] is not None
    frames = _gif_frames(pictures["gif"])
    last = frames[-1]
    colours = type_colours(model)
    assert colours == OKABE_ITO[:3]
    for c in colours:  # every type's body colour is drawn (the swatch alone is 25 pixels)
        assert _has_colour(last[12:], _rgb(c)) > 20, c
    assert _has_colour(last, (226, 40, 40)) == 0 and _has_colour(last, (30, 170, 70)) == 0
    legend = _expected_legend("three-types", g, 300, "light")
    h, w = legend.shape[:2]
    s = legend_scale(300)
    for frame in (frames[0], last, _png(pictures["png"])):
        np.testing.assert_array_equal(frame[s : s + h, s : s + w], legend)
    # the same run, the same bytes
    assert tasks.render_bytes(g, 4, None, 200, model=model) == pictures


def test_the_legend_reads_each_types_count() -> None:
    model = get_model("four-types")
    g = _genome("four-types", 8)
    counts = model.counts(g)
    s = legend_scale(300)
    # the unit-scale bitmap holds each count's digits as the font draws them
    bitmap = legend_bitmap("ABCD", counts, [10, 11, 12, 13], ink=9, background=0, scale=1)
    assert bitmap.shape[0] == 7
    for t in range(4):
        assert (bitmap == 10 + t).sum() == 25  # a 5 x 5 swatch per type
    png = _png(tasks.render_bytes(g, 1, None, 50, gif=False, model=model)["png"] or b"")
    legend = _expected_legend("four-types", g, 300, "light")
    np.testing.assert_array_equal(png[s : s + legend.shape[0], s : s + legend.shape[1]], legend)


def test_the_paper_draws_no_legend() -> None:
    traj = circling(steps=20, n_agents=6)
    top_left = render_frames(traj, size=300, trail_ticks=0)[:, :8, :100]
    assert set(np.unique(top_left).tolist()) <= {0}  # only background there
    with_legend = render_frames(traj, size=300, trail_ticks=0, model=get_model("large"))
    assert set(np.unique(with_legend[:, :8, :100]).tolist()) > {0}


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_model_palettes_derive_trails_and_rims_from_the_type_colour(theme: str) -> None:
    model = get_model("four-types")
    look = picture_look(single(0, 0, 0.0, kind=3), model)
    pal = palette(theme, look).astype(int)  # type: ignore[arg-type]
    assert pal.shape == (2 + 10 * 4 + 1, 3)
    bg = pal[BG]
    for t, c in enumerate(OKABE_ITO):
        body, rim = pal[body_index(4, t)], pal[rim_index(4, t)]
        if theme == "light":
            np.testing.assert_array_equal(body, _rgb(c))
            assert rim.sum() < body.sum()  # darker rim, as the paper's light theme
        else:
            assert body.sum() > sum(_rgb(c)) and rim.sum() > body.sum()  # lighter, as dark
        shades = pal[2 + 8 * t : 2 + 8 * (t + 1)]
        dist = np.abs(shades - bg).sum(axis=1)
        assert np.all(np.diff(dist) > 0)  # faint to strong
    ink = pal[look.ink]
    assert np.abs(ink - bg).sum() > 400  # letters readable on the background


def test_homogeneous_and_two_sensor_swarms_have_one_colour() -> None:
    for name in ("homogeneous", "two-sensor"):
        model = get_model(name)
        g = _genome(name)
        png = _png(tasks.render_bytes(g, 2, None, 150, gif=False, model=model)["png"] or b"")
        assert _has_colour(png[12:], _rgb(OKABE_ITO[0])) > 50
        for other in OKABE_ITO[1:]:
            assert _has_colour(png, _rgb(other)) == 0
        legend = _expected_legend(name, g, 300, "light")
        s = legend_scale(300)
        np.testing.assert_array_equal(png[s : s + 7 * s, s : s + legend.shape[1]], legend)


def test_a_large_swarm_renders_all_96_agents() -> None:
    model = get_model("large")
    assert model.n_agents >= 96
    traj = tasks.model_trajectory(_genome("large"), 5, None, 30, model=model)
    assert traj.positions.shape == (31, model.n_agents, 2)
    frame = render_frames(traj, size=500, trail_ticks=0, model=model)[-1]
    # one-pixel-per-unit bodies: about pi 5^2 pixels each, less overlaps and the legend corner
    body_pixels = np.isin(
        frame[20:], [body_index(2, t) for t in (0, 1)] + [rim_index(2, t) for t in (0, 1)]
    ).sum()
    assert body_pixels > 0.5 * model.n_agents * 70
    gif = tasks.render_bytes(_genome("large"), 5, None, 30, png=False, model=model)["gif"]
    assert gif is not None and gif[:6] == b"GIF89a"


def test_a_model_fixes_its_n_and_its_types() -> None:
    model = get_model("three-types")
    with pytest.raises(InvalidInputError) as err:
        tasks.render_bytes(_genome("three-types"), 0, 24 + 1, 10, model=model)
    assert err.value.field == "n_agents"
    four = FakeTrajectory(**{**circling(steps=3).__dict__, "types": np.arange(12) % 4})
    with pytest.raises(RenderError, match="types"):
        render_gif(four, model=model)  # a type D under a three-type model
    with pytest.raises(RenderError, match="types"):
        render_png(four, model=PAPER_MODEL)


def test_more_than_two_types_without_a_model_get_okabe_ito_and_a_legend() -> None:
    three = FakeTrajectory(**{**circling(steps=5).__dict__, "types": np.arange(12) % 3})
    png = _png(render_png(three, size=300, trail_ticks=0))
    for c in OKABE_ITO[:3]:
        assert _has_colour(png, _rgb(c)) > 20


def test_videos_show_the_gif_frames_with_the_legend() -> None:
    model = get_model("three-types")
    traj = tasks.model_trajectory(_genome("three-types"), 1, None, 40, model=model)
    look = picture_look(traj, model)
    rgb = video_frames(traj, size=120, hold_last=0, theme="dark", model=model)
    frames = render_frames(traj, size=120, model=model)
    np.testing.assert_array_equal(rgb, palette("dark", look)[frames])
    assert (frames[:, 1:8, 1:40] == look.ink).any()  # the legend's letters


def test_captures_colour_types_c_and_d_and_mark_any_sensor_on() -> None:
    body_c = capture_fullres(single(250, 250, 0.0, steps=2, kind=2), variant="colour")
    body_d = capture_fullres(single(250, 250, 0.0, steps=2, kind=3), variant="colour")
    assert tuple(body_c[250, 245]) == (0, 0, 255) and tuple(body_d[250, 245]) == (255, 255, 0)
    grey = capture_fullres(single(250, 250, 0.0, steps=2, kind=2), variant="grey")
    assert grey[250, 245] == 255  # white like every body in the grey variant
    for state, ray in [(0, (255, 0, 0)), (1, (0, 255, 0)), (2, (0, 255, 0)), (3, (0, 255, 0))]:
        drawing = capture_fullres(single(250, 250, 0.0, steps=2, sensor=state), variant="colour")
        assert tuple(drawing[250, 263]) == ray, state  # the ray beyond the body (15 px)


def test_an_aware_motion_capture_refuses_a_third_type() -> None:
    three = FakeTrajectory(**{**circling(steps=20).__dict__, "types": np.arange(12) % 3})
    with pytest.raises(RenderError, match="types A and B"):
        motion_capture(three, aware=True)
    assert motion_capture(three, aware=False).shape[0] >= 1


def test_a_models_video_and_animation_task_carry_its_colours() -> None:
    pytest.importorskip("imageio_ffmpeg")
    from swarmatlas.render.video import render_video
    from swarmatlas.workers.animation import render_animation

    model = get_model("three-types")
    g = _genome("three-types", 6)
    traj = tasks.model_trajectory(g, 2, None, 30, model=model)
    first = render_video(traj, format="mp4", size=96, model=model)
    assert first == render_video(traj, format="mp4", size=96, model=model)  # deterministic
    # three types drawn without the model: the same Okabe-Ito look and legend
    assert first == render_video(traj, format="mp4", size=96)
    assert first != render_video(traj, format="mp4", size=96, theme="dark", model=model)
    gif = render_animation(g, 2, None, 30, format="gif", size=96, model=model)
    assert gif == render_gif(traj, size=96, model=model)
    paper = render_animation(np.array([0.5, -0.5, 1, 0.2, -0.3, 0.4, 0.9, -1, 0.5]), 2, 24, 30)
    assert paper[:6] == b"GIF89a"
