"""Worker tasks and the in-process SerialPool."""

from __future__ import annotations

import os

import numpy as np
import pytest

from swarmatlas.genome import GenomeError, random_genomes
from swarmatlas.representations import RepresentationError
from swarmatlas.sim.simulate import simulate_batch
from swarmatlas.workers import SerialPool, tasks

STEPS = 120
GENOMES = random_genomes(np.random.default_rng(0), 6)
SEEDS = np.arange(6, dtype=np.int64) + 40


def test_evaluate_is_simulate_then_represent() -> None:
    batch = simulate_batch(GENOMES, SEEDS, steps=STEPS)
    aware = tasks.evaluate(GENOMES, SEEDS, "handcrafted-aware", 24, STEPS)
    agn = tasks.evaluate(GENOMES, SEEDS, "handcrafted", 24, STEPS, threads=1)
    assert np.array_equal(aware, batch.aware) and np.array_equal(agn, batch.agnostic)
    assert tasks.evaluate(GENOMES[:0], SEEDS[:0], "handcrafted", 24, STEPS).shape == (0, 5)


def test_serial_pool_matches_tasks_and_resolves_futures() -> None:
    pool = SerialPool(steps=STEPS)
    assert pool.warm() == [os.getpid()]
    ref = tasks.evaluate(GENOMES, SEEDS, "handcrafted-aware", 24, STEPS)
    assert np.array_equal(pool.evaluate(GENOMES, SEEDS, "handcrafted-aware"), ref)
    fut = pool.submit_evaluate(GENOMES, SEEDS, "handcrafted-aware")
    assert fut.done() and np.array_equal(fut.result(), ref)
    short = tasks.evaluate(GENOMES, SEEDS, "handcrafted", 8, 40)
    assert np.array_equal(pool.evaluate(GENOMES, SEEDS, "handcrafted", n_agents=8, steps=40), short)
    with pytest.raises(RepresentationError, match="unknown representation 'nope'"):
        pool.submit_evaluate(GENOMES, SEEDS, "nope")


def test_bad_batches_fail_fast_with_the_field_named() -> None:
    pool = SerialPool(steps=STEPS)
    genomes = GENOMES.copy()
    genomes[2, 8] = 1.5
    with pytest.raises(GenomeError, match=r"genome 2: gene 8 \(eta\)"):
        pool.evaluate(genomes, SEEDS, "handcrafted")
    with pytest.raises(GenomeError, match="6 integer seeds"):
        pool.evaluate(GENOMES, SEEDS[:4], "handcrafted")
    with pytest.raises(GenomeError, match="steps must be an integer"):
        SerialPool(steps=0)
    with pytest.raises(GenomeError, match="agents must be an integer"):
        pool.evaluate(GENOMES, SEEDS, "handcrafted", n_agents=1)


def test_render_writes_a_deterministic_gif_and_png(tmp_path) -> None:
    pool = SerialPool(steps=60)
    out = pool.render(
        GENOMES[0],
        3,
        gif_path=str(tmp_path / "a.gif"),
        png_path=str(tmp_path / "a.png"),
        size=64,
        frame_every=20,
    )
    assert out["gif"] == str(tmp_path / "a.gif") and out["gif_bytes"] > 0
    assert (tmp_path / "a.gif").read_bytes()[:6] in (b"GIF87a", b"GIF89a")
    assert (tmp_path / "a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    again = pool.submit_render(
        GENOMES[0], 3, gif_path=str(tmp_path / "b.gif"), size=64, frame_every=20
    ).result()
    assert again["png"] is None
    assert (tmp_path / "a.gif").read_bytes() == (tmp_path / "b.gif").read_bytes()
