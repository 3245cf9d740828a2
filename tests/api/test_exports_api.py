"""The export routes: animations (GIF / MP4 / WebM) of a render, controllers on a robot, and
the starting poses of a run."""

from __future__ import annotations

import csv
import io
import sys
from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient

from swarmatlas.sim.simulate import initial_poses
from tests.api.support import GOOD_GENOME

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")

ROBOT = {"wheel_radius": 0.1, "wheel_base": 0.5, "max_wheel_speed": 10.0}
GENOME = "1,1,0.5,-0.5,0,0.2,-1,0,0.5"


def _key(client: TestClient, seed: int = 3) -> dict:
    r = client.post("/api/simulations", json={"genome": GOOD_GENOME, "seed": seed, "steps": 50})
    assert r.status_code == 200, r.text
    return r.json()


def _frames(data: bytes, suffix: str, tmp_path: Path) -> tuple[dict, int]:
    path = tmp_path / f"got.{suffix}"
    path.write_bytes(data)
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    return meta, sum(1 for _ in reader)


@pytest.mark.parametrize(("fmt", "media"), [("mp4", "video/mp4"), ("webm", "video/webm")])
def test_animation_as_video_decodes_and_is_kept(
    client: TestClient, fmt: str, media: str, tmp_path: Path
) -> None:
    key = _key(client)["key"]
    url = f"/api/renders/{key}/animation?format={fmt}&fps=10&size=80"
    r = client.get(url)
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == media
    meta, count = _frames(r.content, fmt, tmp_path)
    assert meta["size"] == (80, 80)
    assert count == 4 + 10  # ticks 0, 20, 40, 50 (frame_every 20), then 1 s at 10 fps
    files = list((tmp_path / "data" / "renders" / "animations").glob(f"*.{fmt}"))
    assert len(files) == 1 and files[0].read_bytes() == r.content
    files[0].unlink()  # a missing file is made again, the same bytes
    assert client.get(url).content == r.content


def test_the_default_animation_is_the_renders_own_gif(client: TestClient) -> None:
    body = _key(client)
    gif = client.get(body["gif_url"]).content
    r = client.get(f"/api/renders/{body['key']}/animation")
    assert r.status_code == 200 and r.headers["content-type"] == "image/gif"
    assert r.content == gif
    other = client.get(f"/api/renders/{body['key']}/animation?fps=5")
    assert other.content[:6] == b"GIF89a" and other.content != gif


@pytest.mark.parametrize(
    ("query", "field"),
    [
        ("format=avi", "format"),
        ("format=mp4&fps=0", "fps"),
        ("format=mp4&fps=61", "fps"),
        ("format=gif&fps=55", "fps"),
        ("format=mp4&size=81", "size"),
        ("format=webm&size=2000", "size"),
    ],
)
def test_bad_animation_options_are_422_naming_the_field(
    client: TestClient, query: str, field: str
) -> None:
    key = _key(client)["key"]
    r = client.get(f"/api/renders/{key}/animation?{query}")
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field and field in r.json()["detail"]


def test_animation_of_an_unknown_key_is_404(client: TestClient) -> None:
    assert client.get(f"/api/renders/{'0' * 32}/animation?format=mp4").status_code == 404


def test_video_without_the_extra_is_422_naming_it(
    client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    key = _key(client)["key"]
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)
    r = client.get(f"/api/renders/{key}/animation?format=mp4")
    assert r.status_code == 422
    assert r.json()["field"] == "format" and "'video' extra" in r.json()["detail"]
    assert client.get(f"/api/renders/{key}/animation").status_code == 200  # the GIF still works


def test_controllers_of_a_raw_genome(client: TestClient) -> None:
    r = client.get("/api/controllers", params={"genome": GENOME, **ROBOT, "dead_zone": 3})
    assert r.status_code == 200, r.text
    body = r.json()
    assert [(e["type"], e["sensor"]) for e in body["entries"]] == [
        ("A", 0),
        ("A", 1),
        ("B", 0),
        ("B", 1),
    ]
    assert [e["v"] for e in body["entries"]] == pytest.approx([1.0, 0.0, 0.0, -0.5])
    assert [e["omega"] for e in body["entries"]] == pytest.approx([0.0, -2.0, 0.0, 2.0])
    assert body["warning_count"] == 1 and "dead zone" in body["entries"][2]["warnings"][0]
    assert body["robot"]["speed_scale"] == 10.0


def test_controllers_csv_and_presets(client: TestClient) -> None:
    r = client.get(
        "/api/controllers", params={"genome": GENOME, "robot": "e-puck", "format": "csv"}
    )
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 4 and "omega" in rows[0]
    names = [x["name"] for x in client.get("/api/robots").json()]
    assert "e-puck" in names


@pytest.mark.parametrize(
    ("params", "field"),
    [
        ({**ROBOT, "wheel_base": 0}, "wheel_base"),
        ({**ROBOT, "wheel_radius": -1}, "wheel_radius"),
        ({**ROBOT, "dead_zone": 10}, "dead_zone"),
        ({"wheel_radius": 0.1, "wheel_base": 0.5}, "max_wheel_speed"),
        ({"robot": "r2d2"}, "robot"),
        ({**ROBOT, "genome": "1,2,3"}, "genome"),
    ],
)
def test_robot_limits_that_cannot_realise_the_controller_are_422(
    client: TestClient, params: dict, field: str
) -> None:
    r = client.get("/api/controllers", params={"genome": GENOME, **params})
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field


def test_a_discoverys_controllers_and_start_poses(client: TestClient) -> None:
    tax = client.get("/api/taxonomies").json()[0]["id"]
    saved = client.post(
        f"/api/taxonomies/{tax}/discoveries",
        json={"genome": GOOD_GENOME, "seed": 9, "n_agents": 12, "steps": 100, "label": "x"},
    ).json()
    r = client.get(f"/api/discoveries/{saved['id']}/controllers", params=ROBOT)
    assert r.status_code == 200 and r.json()["genome"] == GOOD_GENOME
    poses = client.get(f"/api/discoveries/{saved['id']}/start-poses")
    rows = list(csv.DictReader(io.StringIO(poses.text)))
    x, y, theta = initial_poses(9, 12)
    np.testing.assert_array_equal([float(r["x"]) for r in rows], x)
    np.testing.assert_array_equal([float(r["heading"]) for r in rows], theta)
    assert [r["type"] for r in rows] == ["A"] * 6 + ["B"] * 6
    assert client.get("/api/discoveries/999/controllers", params=ROBOT).status_code == 404
    raw = client.get("/api/start-poses", params={"genome": GENOME, "seed": 9, "n_agents": 12})
    assert raw.text == poses.text
