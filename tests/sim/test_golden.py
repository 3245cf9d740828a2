"""Today's simulator reproduces the recorded golden outputs (tests/sim/golden.npz) bit for bit.

The fixture was recorded from the kernel before the issue-11 speed-up; see ``golden.py`` for the
cases. Positions, headings, sensors and trajectories feed back into the dynamics (a one-ulp change
anywhere grows into a different run), so they must be equal to the last bit; the features are
equal to the last bit too, because the kernels accumulate them in the same order as before.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.sim import golden


@pytest.fixture(scope="module")
def recorded() -> dict[str, np.ndarray]:
    with np.load(golden.PATH) as f:
        return {k: f[k] for k in f.files}


@pytest.fixture(scope="module")
def current() -> dict[str, np.ndarray]:
    return golden.golden_outputs()


def test_the_fixture_is_small_and_covers_every_case(recorded):
    assert golden.PATH.stat().st_size < 1_000_000
    groups = {k.split("/")[0] for k in recorded}
    assert {"gallery_s0", "gallery_s7", "bench"} <= groups
    assert {f"grid_{n}_{s}" for n, s in golden.GRID} <= groups
    assert {f"traj_{n}" for n in golden.trajectory_cases()} <= groups
    assert {f"packed_{n}" for n in golden.packed_starts()} <= groups
    assert recorded["gallery_s0/genomes"].shape == (23, 9)


def test_the_cases_are_the_recorded_ones(recorded, current):
    assert set(current) == set(recorded)
    for key in recorded:
        if key.endswith(("/genomes", "/genome", "/seeds")):
            assert np.array_equal(current[key], recorded[key]), key


@pytest.mark.parametrize(
    "suffix", ["positions", "headings", "sensors", "aware", "traj_digest", "final_digest"]
)
def test_outputs_are_bit_identical_to_the_recorded_ones(recorded, current, suffix):
    keys = [k for k in recorded if k.split("/")[1].startswith(suffix)]
    assert keys
    for key in keys:
        got, want = current[key], recorded[key]
        assert got.dtype == want.dtype and got.shape == want.shape, key
        if not np.array_equal(got, want):
            diff = np.abs(got.astype(float) - want.astype(float)).max() if got.size else 0.0
            pytest.fail(f"{key} differs from the recording (max abs difference {diff:.3g})")


def test_a_batch_on_two_threads_gives_the_recorded_bench_outputs(recorded):
    from swarmatlas.genome import random_genomes
    from swarmatlas.sim.simulate import simulate_batch

    g = random_genomes(np.random.default_rng(0), golden.BENCH_GENOMES)
    b = simulate_batch(g, np.arange(golden.BENCH_GENOMES), threads=2)
    assert np.array_equal(b.aware, recorded["bench/aware"])
    assert golden.digest(b.final_positions, b.final_headings, b.final_sensors) == str(
        recorded["bench/final_digest"]
    )
