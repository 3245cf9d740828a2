"""Two servers in one process keep their own settings: nothing travels through os.environ or a
cache keyed by the process."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.api.app import create_app
from tests.api.support import GOOD_GENOME, make_settings, running_client

STEPS = 120


def _resnet_vector(client, genome: list[float]) -> np.ndarray:
    pool = client.app.state.swarmatlas.services.compute.pool
    return pool.evaluate(np.asarray([genome]), np.asarray([3]), "resnet", steps=STEPS)[0]


def _resnet_option(client) -> dict:
    reps = {r["name"]: r for r in client.get("/api/options").json()["representations"]}
    return reps["resnet"]


def test_creating_an_app_leaves_the_environment_alone(tmp_path: Path) -> None:
    before = dict(os.environ)
    create_app(
        make_settings(
            tmp_path,
            resnet_weights=tmp_path / "r.pth",
            learned_weights=tmp_path / "l.npz",
            ssl_weights=tmp_path / "s.npz",
        )
    )
    assert dict(os.environ) == before


def test_two_apps_build_representations_from_their_own_weights(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pytest.importorskip("torch")
    from swarmatlas.representations.resnet import resnet, write_random_state_dict
    from swarmatlas.representations.weights import RESNET_ENV
    from swarmatlas.sim.simulate import simulate_batch

    monkeypatch.delenv(RESNET_ENV, raising=False)  # the settings alone say which file
    first = write_random_state_dict(tmp_path / "first.pth", seed=0)
    second = write_random_state_dict(tmp_path / "second.pth", seed=1)
    batch = simulate_batch([GOOD_GENOME], [3], steps=STEPS, trajectory=True)
    expected = {path: resnet(path).embed(batch)[0] for path in (first, second)}
    assert not np.allclose(expected[first], expected[second])
    with (
        running_client(tmp_path / "a", resnet_weights=first) as a,
        running_client(tmp_path / "b", resnet_weights=second) as b,
        running_client(tmp_path / "none") as none,
    ):
        # each app's pool embeds with its own file, whichever app asked first
        assert np.array_equal(_resnet_vector(b, GOOD_GENOME), expected[second])
        assert np.array_equal(_resnet_vector(a, GOOD_GENOME), expected[first])
        assert _resnet_option(a)["available"] and _resnet_option(b)["available"]
        # an app without a file says so, although the others built theirs
        option = _resnet_option(none)
        assert not option["available"] and "weights" in option["reason"]
        started = none.post("/api/sessions", json={"mode": "hil-ns", "representation": "resnet"})
        assert started.status_code == 409, started.text
