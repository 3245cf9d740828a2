"""Golden outputs of the simulator, recorded from the kernel as it was before issue 11 (2025).

The cases below are fixed by code; ``golden_outputs()`` runs them and returns a flat dict of
arrays. ``python -m tests.sim.golden`` (with ``PYTHONPATH=backend``) writes them to
``tests/sim/golden.npz``; ``test_golden.py`` checks that today's simulator still gives them.
Only re-record on purpose, when the semantics change on purpose: the file is the memory of what
the simulator did.

Cases:
    gallery: the 23 gallery genomes at seeds 0 and 7, 24 agents, 1200 ticks.
    grid_<N>_<steps>: random genomes (search domain and continuous, incl. v_l == v_r
        controllers that never turn) at several swarm sizes and step counts.
    bench: the 1000 genomes of ``benchmarks/bench_sim.py`` (seeds 0..999), 24 agents, 1200 ticks.
    traj_<name>: full trajectories (float32 positions / headings, uint8 sensors).
    packed_<name>: ``kernels.run`` from hand-made crowded starts (many collision passes).
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import numpy as np

from swarmatlas.gallery import gallery
from swarmatlas.genome import random_genomes
from swarmatlas.sim import kernels
from swarmatlas.sim.simulate import simulate_batch

PATH = Path(__file__).with_name("golden.npz")

#: (n_agents, steps) of the random-genome grid; 99/100/101 straddle the feature window.
GRID = [(2, 1200), (7, 500), (24, 1), (24, 99), (24, 100), (24, 101), (24, 1200), (31, 1200)]
GRID_GENOMES = 10
BENCH_GENOMES = 1000


def grid_genomes(n_agents: int, steps: int) -> np.ndarray:
    """``(GRID_GENOMES, 9)``: half from the search domain, half continuous, some non-turning."""
    rng = np.random.default_rng([2025, n_agents, steps])
    half = GRID_GENOMES // 2
    domain = random_genomes(rng, half)
    cont = np.empty((GRID_GENOMES - half, 9))
    cont[:, :8] = rng.uniform(-1.0, 1.0, (cont.shape[0], 8))
    cont[:, 8] = rng.uniform(0.01, 0.5, cont.shape[0])
    cont[0, 1] = cont[0, 0]  # type A never turns when it sees nothing
    cont[1, 7] = cont[1, 6]  # type B never turns when it sees something
    return np.concatenate([domain, cont])


def _batch_outputs(prefix: str, genomes, seeds, n_agents: int, steps: int) -> dict:
    b = simulate_batch(genomes, seeds, n_agents=n_agents, steps=steps, threads=1)
    return {
        f"{prefix}/genomes": b.genomes,
        f"{prefix}/seeds": b.seeds,
        f"{prefix}/aware": b.aware,
        f"{prefix}/positions": b.final_positions,
        f"{prefix}/headings": b.final_headings,
        f"{prefix}/sensors": b.final_sensors,
    }


def digest(*arrays: np.ndarray) -> str:
    """sha256 of the arrays' bytes (C order), to pin large outputs in a few bytes."""
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def packed_starts() -> dict[str, tuple[np.ndarray, ...]]:
    """Crowded starts ``name -> (genome (9,), x, y, theta (N,), n_a, steps)``."""
    rng = np.random.default_rng(7)
    out = {}
    n = 24
    out["centre24"] = (
        np.array([-0.7, -1.0, 1.0, -1.0, 0.4, -0.7, 0.9, -0.5, 8 / 24]),
        rng.uniform(230, 270, n),
        rng.uniform(230, 270, n),
        rng.uniform(0, 2 * np.pi, n),
        8,
        1200,
    )
    n = 31
    # in a corner, partly outside the clamp box: clamp then collisions on the first tick
    out["corner31"] = (
        np.array([-0.6, 1.0, 1.0, 0.4, 0.7, -0.6, 0.7, 1.0, 0.1]),  # Flail-like
        rng.uniform(5, 45, n),
        rng.uniform(5, 45, n),
        rng.uniform(0, 2 * np.pi, n),
        3,
        600,
    )
    n = 7
    out["exact7"] = (  # two agents on the same spot, one exactly 10 apart
        np.array([0.3, 0.3, -0.2, 0.5, 0.0, 0.0, 0.1, 0.1, 2 / 7]),
        np.array([100.0, 100.0, 110.0, 200.0, 205.0, 300.0, 300.0]),
        np.array([100.0, 100.0, 100.0, 200.0, 200.0, 300.0, 305.0]),
        np.array([0.0, 0.0, np.pi, 0.5, 3.0, -1.0, 1.5]),
        2,
        300,
    )
    return out


def _packed_outputs(name, genome, x, y, theta, n_a, steps) -> dict:
    n = x.shape[0]
    types = np.ones(n, dtype=np.int8)
    types[:n_a] = 0
    xs, ys, ts = x.copy(), y.copy(), theta.copy()
    aware = np.zeros(kernels.N_AWARE_FEATURES)
    pos = np.zeros((steps + 1, n, 2), dtype=np.float32)
    head = np.zeros((steps + 1, n), dtype=np.float32)
    sens = np.zeros((steps + 1, n), dtype=np.uint8)
    controllers = np.ascontiguousarray(genome[:8].reshape(2, 4))
    final_sensor = kernels.run(
        controllers, types, n_a, xs, ys, ts, steps, kernels.FEATURE_WINDOW, aware, pos, head, sens
    )
    p = f"packed_{name}"
    return {
        f"{p}/aware": aware,
        f"{p}/positions": np.stack([xs, ys], axis=1),
        f"{p}/headings": ts,
        f"{p}/sensors": final_sensor.astype(np.uint8),
        f"{p}/traj_digest": np.array(digest(pos, head, sens)),
        f"{p}/traj_positions_last": pos[-50:],
    }


def _trajectory_outputs(name, genome, seed, n_agents, steps) -> dict:
    b = simulate_batch([genome], [seed], n_agents=n_agents, steps=steps, trajectory=True)
    t = b.trajectories[0]
    p = f"traj_{name}"
    return {
        f"{p}/genome": b.genomes[0],
        f"{p}/positions": t.positions,
        f"{p}/headings": t.headings,
        f"{p}/sensors": t.sensors,
    }


def trajectory_cases() -> dict[str, tuple]:
    """``name -> (genome, seed, n_agents, steps)`` of the recorded trajectories."""
    g = {b.slug: b.genome for b in gallery()}
    rnd = grid_genomes(31, 1200)
    return {
        "flail": (g["flail"], 3, 24, 300),
        "continuous31": (rnd[7], 11, 31, 200),
        "pair": (rnd[0], 5, 2, 150),
    }


def golden_outputs() -> dict[str, np.ndarray]:
    """All golden cases, recomputed by the simulator in this checkout."""
    out: dict[str, np.ndarray] = {}
    genomes = np.array([b.genome for b in gallery()])
    for seed in (0, 7):
        out.update(_batch_outputs(f"gallery_s{seed}", genomes, [seed] * len(genomes), 24, 1200))
    for n_agents, steps in GRID:
        g = grid_genomes(n_agents, steps)
        seeds = np.arange(g.shape[0]) * 13 + n_agents
        out.update(_batch_outputs(f"grid_{n_agents}_{steps}", g, seeds, n_agents, steps))
    bench = random_genomes(np.random.default_rng(0), BENCH_GENOMES)
    b = _batch_outputs("bench", bench, np.arange(BENCH_GENOMES), 24, 1200)
    out["bench/aware"] = b["bench/aware"]
    out["bench/final_digest"] = np.array(
        digest(b["bench/positions"], b["bench/headings"], b["bench/sensors"])
    )
    out["bench/positions_head"] = b["bench/positions"][:20]
    for name, case in trajectory_cases().items():
        out.update(_trajectory_outputs(name, *case))
    for name, case in packed_starts().items():
        out.update(_packed_outputs(name, *case))
    return out


def main() -> None:
    out = golden_outputs()
    np.savez_compressed(PATH, **out)
    print(f"wrote {PATH} ({PATH.stat().st_size / 1e3:.0f} kB, {len(out)} arrays)", file=sys.stderr)


if __name__ == "__main__":
    main()
