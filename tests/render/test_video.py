"""MP4 and WebM of a run: they decode to the GIF's frames, options are checked, same bytes."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.errors import InvalidInputError
from swarmatlas.render.gif import palette, render_frames
from swarmatlas.render.video import VideoUnavailableError, render_video, video_frames
from tests.render.synthetic import circling

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")


def decoded(data: bytes, suffix: str, tmp_path: Path) -> tuple[dict, list[np.ndarray]]:
    """``(meta, frames)`` of a video file, read back by imageio-ffmpeg's own reader."""
    path = tmp_path / f"back.{suffix}"
    path.write_bytes(data)
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    w, h = meta["size"]
    frames = [np.frombuffer(f, dtype=np.uint8).reshape(h, w, 3) for f in reader]
    return meta, frames


@pytest.mark.parametrize(("fmt", "codec"), [("mp4", "h264"), ("webm", "vp9")])
def test_video_decodes_to_the_gif_frames_with_the_last_one_held(
    fmt: str, codec: str, tmp_path: Path
) -> None:
    traj = circling(steps=95, n_agents=8)
    data = render_video(traj, format=fmt, size=96, frame_every=10, fps=20, hold_last=0.5)  # type: ignore[arg-type]
    meta, frames = decoded(data, fmt, tmp_path)
    assert codec in meta["codec"]
    assert meta["size"] == (96, 96)
    assert meta["fps"] == pytest.approx(20)
    assert len(frames) == 11 + 10  # ticks 0, 10, ..., 90, 95, then 0.5 s at 20 fps
    want = palette("light")[render_frames(traj, size=96, frame_every=10)]
    # lossy, but the same pictures: small mean error against the GIF's own RGB frames
    for k, got in enumerate(frames):
        ref = want[min(k, len(want) - 1)]
        assert np.abs(got.astype(int) - ref.astype(int)).mean() < 6, k
    np.testing.assert_array_equal(video_frames(traj, size=96, fps=20, hold_last=0.5)[-1], want[-1])


@pytest.mark.parametrize("fmt", ["mp4", "webm"])
def test_same_run_and_options_give_the_same_bytes(fmt: str) -> None:
    traj = circling(steps=60, n_agents=6)
    a = render_video(traj, format=fmt, size=64)  # type: ignore[arg-type]
    b = render_video(traj, format=fmt, size=64)  # type: ignore[arg-type]
    assert a == b
    other = render_video(traj, format=fmt, size=64, fps=10)  # type: ignore[arg-type]
    assert other != a


def test_video_is_written_to_the_path(tmp_path: Path) -> None:
    out = tmp_path / "run.mp4"
    data = render_video(circling(steps=20, n_agents=4), out, size=64)
    assert out.read_bytes() == data and data[4:8] == b"ftyp"


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"format": "avi"}, "format"),
        ({"format": "mp4", "fps": 61}, "fps"),
        ({"format": "webm", "fps": 0.5}, "fps"),
        ({"format": "mp4", "size": 65}, "size"),
        ({"format": "mp4", "size": 16}, "size"),
    ],
)
def test_bad_options_name_the_field(kwargs: dict, field: str) -> None:
    with pytest.raises(InvalidInputError) as err:
        render_video(circling(steps=10, n_agents=4), **kwargs)
    assert err.value.field == field
    assert field in str(err.value)


def test_without_the_video_extra_the_error_names_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import now raises ImportError
    with pytest.raises(VideoUnavailableError) as err:
        render_video(circling(steps=10, n_agents=4), format="webm", size=64)
    assert "'video' extra" in str(err.value) and err.value.field == "format"
