"""The embedding dataset: homogeneous controllers, deterministic bytes, resumable builds."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from swarmatlas.render.capture import capture_grey
from swarmatlas.sim.simulate import simulate
from swarmatlas.training import dataset as ds
from swarmatlas.training.dataset import (
    DatasetError,
    build_dataset,
    homogeneous_genomes,
    load_dataset,
)

STEPS = 40


def test_controllers_are_homogeneous_and_from_the_domains() -> None:
    genomes, seeds = homogeneous_genomes(3, 50)
    assert genomes.shape == (50, 9) and seeds.shape == (50,)
    assert np.array_equal(genomes[:, :4], genomes[:, 4:8])
    assert np.all(np.isin(np.round(genomes[:, :8] * 10), np.arange(-10, 11)))
    assert len(np.unique(genomes[:, :4], axis=0)) > 40
    again, _ = homogeneous_genomes(3, 50)
    assert np.array_equal(again, genomes)
    assert not np.array_equal(homogeneous_genomes(4, 50)[0], genomes)
    with pytest.raises(DatasetError, match="size must be an integer >= 1"):
        homogeneous_genomes(0, 0)


def test_build_is_deterministic_and_holds_the_captures(tmp_path: Path) -> None:
    a = load_dataset(build_dataset(tmp_path / "a", size=5, seed=1, steps=STEPS))
    b = load_dataset(build_dataset(tmp_path / "b", size=5, seed=1, steps=STEPS))
    assert a.grey.shape == (5, 50, 50) and a.grey.dtype == np.uint8
    assert np.array_equal(a.grey, b.grey)
    for name in ("grey.npy", "genomes.npy", "seeds.npy", "meta.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    res = simulate(a.genomes[3], int(a.seeds[3]), steps=STEPS, trajectory=True)
    assert np.array_equal(a.grey[3], capture_grey(res.trajectory))


def test_an_interrupted_build_resumes_to_the_same_bytes(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(ds, "BLOCK", 2)
    full = build_dataset(tmp_path / "full", size=5, seed=2, steps=STEPS)

    def stop(done: int, size: int) -> None:
        if done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        build_dataset(tmp_path / "cut", size=5, seed=2, steps=STEPS, on_block=stop)
    with pytest.raises(DatasetError, match="incomplete \\(2 of 5"):
        load_dataset(tmp_path / "cut")
    build_dataset(tmp_path / "cut", size=5, seed=2, steps=STEPS)
    assert (tmp_path / "cut" / "grey.npy").read_bytes() == (full / "grey.npy").read_bytes()
    with pytest.raises(DatasetError, match="other settings"):
        build_dataset(tmp_path / "cut", size=5, seed=3, steps=STEPS)
    with pytest.raises(DatasetError, match="not an embedding dataset"):
        load_dataset(tmp_path / "nowhere")
