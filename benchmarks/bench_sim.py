"""Simulations per second: 24 agents x 1200 ticks with both feature vectors, 1 core and all cores.

Usage: python benchmarks/bench_sim.py [--genomes 1000] [--repeats 5]
Prints, for 1 thread and for all cores, the wall-clock time per simulation per core (minimum and
median of the repeats: wall time x threads / simulations) and the CPU time per simulation (all
threads, which other jobs on a shared machine disturb much less), the machine's load average, and
the speed-up over the authors' simulator (3.34 s per run on this kind of machine, reference spec
§13). Issue 11's goal: at most 1.25 ms per simulation per core on 1 and on 2 threads.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import numba
import numpy as np

from swarmatlas.genome import random_genomes
from swarmatlas.sim.simulate import simulate_batch

REFERENCE_SECONDS = 3.34


def _load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def measure(genomes: np.ndarray, seeds: np.ndarray, threads: int, repeats: int) -> dict:
    """Per-core wall and CPU seconds per simulation over ``repeats`` runs of the whole batch."""
    walls, cpus = [], []
    for _ in range(repeats):
        c0 = time.process_time()
        t0 = time.perf_counter()
        simulate_batch(genomes, seeds, threads=threads)
        walls.append((time.perf_counter() - t0) * threads / genomes.shape[0])
        cpus.append((time.process_time() - c0) / genomes.shape[0])
    return {
        "wall_min": min(walls),
        "wall_median": statistics.median(walls),
        "cpu_median": statistics.median(cpus),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--genomes", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    genomes = random_genomes(np.random.default_rng(0), args.genomes)
    seeds = np.arange(args.genomes)
    simulate_batch(genomes[:4], seeds[:4], steps=50)  # compile (or load the cache)
    cores = os.cpu_count() or 1
    print(
        f"machine: {platform.processor() or platform.machine()}, {cores} cores, "
        f"numba {numba.__version__} ({numba.threading_layer()} threading layer), "
        f"{args.genomes} random genomes from the search domain, {args.repeats} repeats"
    )
    print(f"load average before: {_load()}")
    results = {}
    for threads in sorted({1, cores}):
        r = measure(genomes, seeds, threads, args.repeats)
        results[threads] = r
        print(
            f"{threads} thread(s): {r['wall_min'] * 1e3:.3f} ms per simulation per core (min), "
            f"{r['wall_median'] * 1e3:.3f} ms (median); CPU {r['cpu_median'] * 1e3:.3f} ms per "
            f"simulation; {threads / r['wall_min']:,.0f} simulations/s; "
            f"{REFERENCE_SECONDS * threads / r['wall_min']:,.0f}x the reference"
        )
    if cores > 1:
        speedup = results[1]["wall_min"] / results[cores]["wall_min"] * cores
        print(f"scaling 1 -> {cores} threads: {speedup:.2f}x")
    print(f"load average after: {_load()}")


if __name__ == "__main__":
    main()
