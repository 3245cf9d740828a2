"""The ssl dataset: genomes from the heterogeneous domain, never the gallery; same bytes; resume."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from swarmatlas.gallery import gallery
from swarmatlas.render.motion import (
    GRID,
    SLICES,
    WINDOW_FRAMES,
    density_slices_batch,
    motion_capture,
)
from swarmatlas.sim.simulate import simulate
from swarmatlas.training import ssl_dataset as sd
from swarmatlas.training.ssl_dataset import (
    TAIL_FRAMES,
    SslDatasetError,
    build_ssl_dataset,
    load_ssl_dataset,
    ssl_genomes,
)

STEPS = 200


def test_genomes_come_from_the_search_domain_with_a_homogeneous_share() -> None:
    genomes, seeds = ssl_genomes(3, 400, n_seeds=3, homogeneous=0.25)
    assert genomes.shape == (400, 9) and seeds.shape == (400, 3)
    assert np.all(np.isin(np.round(genomes[:, :8] * 10), np.arange(-10, 11)))
    assert np.all(np.isin(np.round(genomes[:, 8] * 24), [12, 8, 6, 3, 1]))
    same = np.all(genomes[:, :4] == genomes[:, 4:8], axis=1)
    assert 0.15 < same.mean() < 0.35
    assert all(len(set(row)) == 3 for row in seeds.tolist())
    again = ssl_genomes(3, 400, n_seeds=3, homogeneous=0.25)
    assert np.array_equal(again[0], genomes) and np.array_equal(again[1], seeds)
    with pytest.raises(SslDatasetError, match="homogeneous must be a share"):
        ssl_genomes(0, 5, homogeneous=1.5)


def test_a_gallery_genome_is_never_drawn(monkeypatch) -> None:
    test = np.array([b.genome for b in gallery()])
    calls = []

    def rigged(rng, n):  # the first draw returns gallery genomes only
        calls.append(n)
        return test[:n].copy() if len(calls) == 1 else np.tile(test[0] * 0 + 0.5, (n, 1))

    monkeypatch.setattr(sd, "random_genomes", rigged)
    genomes, _ = ssl_genomes(0, 5, homogeneous=0.0)
    assert not np.any(np.all(np.isclose(genomes[:, None, :], test[None]), axis=2))


def test_build_is_deterministic_and_holds_the_run_tails(tmp_path: Path) -> None:
    a = load_ssl_dataset(build_ssl_dataset(tmp_path / "a", size=3, seed=1, steps=STEPS))
    b = load_ssl_dataset(build_ssl_dataset(tmp_path / "b", size=3, seed=1, steps=STEPS))
    assert np.array_equal(a.positions, b.positions)
    assert a.positions.shape == (3, 2, TAIL_FRAMES, 24, 2) and a.positions.dtype == np.uint16
    for name in ("positions.npy", "genomes.npy", "seeds.npy", "types.npy", "meta.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    res = simulate(a.genomes[2], int(a.seeds[2, 1]), steps=STEPS, trajectory=True)
    assert np.array_equal(a.types[2], res.types)
    # the last stored window is what the representation sees at inference
    stored = density_slices_batch(
        a.world_positions(np.array([2]), np.array([1])),
        a.types[2:3],
        np.array([TAIL_FRAMES]),
        WINDOW_FRAMES,
        True,
        SLICES,
        GRID,
        np.zeros(1, dtype=np.int64),
    )[0]
    assert np.allclose(stored, motion_capture(res.trajectory, aware=True), atol=1e-3)


def test_an_interrupted_build_resumes_to_the_same_bytes(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(sd, "BLOCK", 2)
    full = build_ssl_dataset(tmp_path / "full", size=5, seed=2, steps=40)
    calls = []

    def stop_after_first(done: int, size: int) -> None:
        calls.append(done)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        build_ssl_dataset(tmp_path / "part", size=5, seed=2, steps=40, on_block=stop_after_first)
    with pytest.raises(SslDatasetError, match="incomplete"):
        load_ssl_dataset(tmp_path / "part")
    build_ssl_dataset(tmp_path / "part", size=5, seed=2, steps=40)
    for name in ("positions.npy", "meta.json"):
        assert (full / name).read_bytes() == (tmp_path / "part" / name).read_bytes()
    with pytest.raises(SslDatasetError, match="other settings"):
        build_ssl_dataset(tmp_path / "part", size=5, seed=3, steps=40)
    with pytest.raises(SslDatasetError, match="not an ssl dataset"):
        load_ssl_dataset(tmp_path / "nothing")
