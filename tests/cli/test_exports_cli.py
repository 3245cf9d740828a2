"""``--format/--fps/--size`` of simulate and gallery, and ``swarmatlas export-controllers``."""

from __future__ import annotations

import csv
import io
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.cli import main
from swarmatlas.render.gif import render_gif
from swarmatlas.sim.simulate import initial_poses, simulate

CYCLIC = "-0.7,0.3,1.0,1.0,-0.7,0.3,1.0,1.0,0.5"
SMALL = ["--steps", "40", "--agents", "6"]


def test_simulate_gif_default_is_byte_identical_to_render_gif(tmp_path: Path) -> None:
    out = tmp_path / "run.gif"
    assert main(["simulate", f"--genome={CYCLIC}", *SMALL, "--gif", str(out)]) == 0
    traj = simulate(
        np.array([float(x) for x in CYCLIC.split(",")]), 0, n_agents=6, steps=40, trajectory=True
    ).trajectory
    assert out.read_bytes() == render_gif(traj)


def test_simulate_writes_an_mp4_with_the_options(tmp_path: Path) -> None:
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "run.mp4"
    args = ["simulate", f"--genome={CYCLIC}", *SMALL, "--animation", str(out)]
    assert main([*args, "--format", "mp4", "--fps", "10", "--size", "64"]) == 0
    reader = ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert meta["size"] == (64, 64) and "h264" in meta["codec"]
    assert sum(1 for _ in reader) == 5 + 10  # ticks 0, 10, 20, 30, 40, then 1 s at 10 fps


@pytest.mark.parametrize(
    ("extra", "word"),
    [
        (["--format", "mp4", "--size", "63"], "--size"),
        (["--format", "webm", "--fps", "0"], "--fps"),
        (["--format", "gif", "--fps", "51"], "--fps"),
    ],
)
def test_bad_animation_options_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], word: str
) -> None:
    out = tmp_path / "x"
    assert main(["simulate", f"--genome={CYCLIC}", *SMALL, "--gif", str(out), *extra]) == 2
    assert word in capsys.readouterr().err and not out.exists()


def test_video_without_the_extra_exits_2_naming_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)
    out = tmp_path / "g"
    assert main(["gallery", "--out", str(out), "--steps", "5", "--format", "webm"]) == 2
    assert "'video' extra" in capsys.readouterr().err and not out.exists()


def test_export_controllers_csv_and_start_poses(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    poses = tmp_path / "poses.csv"
    args = ["export-controllers", "--genome", "1,1,0.5,-0.5,0,0.2,-1,0,0.5", "--format", "csv"]
    robot = ["--wheel-radius", "0.1", "--wheel-base", "0.5", "--max-wheel-speed", "10"]
    assert (
        main(
            [
                *args,
                *robot,
                "--dead-zone",
                "3",
                "--start-poses",
                str(poses),
                "--seed",
                "4",
                "--agents",
                "8",
            ]
        )
        == 0
    )
    captured = capsys.readouterr()
    rows = list(csv.DictReader(io.StringIO(captured.out)))
    assert [float(r["v"]) for r in rows] == pytest.approx([1.0, 0.0, 0.0, -0.5])
    assert "warning: type B, sensor 0" in captured.err
    x, _, _ = initial_poses(4, 8)
    got = [float(r["x"]) for r in csv.DictReader(io.StringIO(poses.read_text()))]
    np.testing.assert_array_equal(got, x)


def test_export_controllers_json_from_a_gallery_behaviour(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["export-controllers", "--behaviour", "milling", "--robot", "e-puck"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["robot"]["name"] == "e-puck" and len(doc["entries"]) == 4


@pytest.mark.parametrize(
    ("extra", "word"),
    [
        (["--robot", "e-puck", "--wheel-base", "0"], "--wheel-base"),
        (["--robot", "e-puck", "--dead-zone", "7"], "--dead-zone"),
        (["--wheel-radius", "0.1"], "--wheel-base"),
        (["--robot", "e-puck", "--behaviour", "nope"], "--behaviour"),
    ],
)
def test_export_controllers_bad_input_exits_2(
    capsys: pytest.CaptureFixture[str], extra: list[str], word: str
) -> None:
    genome = [] if "--behaviour" in extra else ["--genome", CYCLIC]
    assert main(["export-controllers", *genome, *extra]) == 2
    assert word in capsys.readouterr().err
