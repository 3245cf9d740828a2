"""Simulations per second: 24 agents x 1200 ticks with both feature vectors, 1 core and all cores.

Usage: python benchmarks/bench_sim.py [--genomes 1000] [--repeats 3]
Prints ms per simulation per core and the speed-up over the authors' simulator (3.3 s per run on
this kind of machine, reference spec §13).
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numba
import numpy as np

from swarmatlas.genome import random_genomes
from swarmatlas.sim.simulate import simulate_batch

REFERENCE_SECONDS = 3.34


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--genomes", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    genomes = random_genomes(np.random.default_rng(0), args.genomes)
    seeds = np.arange(args.genomes)
    simulate_batch(genomes[:4], seeds[:4], steps=50)  # compile (or load the cache)
    cores = os.cpu_count() or 1
    print(
        f"machine: {platform.processor() or platform.machine()}, {cores} cores, "
        f"numba {numba.__version__}, {args.genomes} random genomes from the search domain"
    )
    per_thread = {}
    for threads in sorted({1, cores}):
        best = float("inf")
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            simulate_batch(genomes, seeds, threads=threads)
            best = min(best, time.perf_counter() - t0)
        per_sim = best / args.genomes
        per_thread[threads] = per_sim
        print(
            f"{threads} thread(s): {args.genomes / best:8.0f} simulations/s, "
            f"{per_sim * 1e3:.3f} ms per simulation, {per_sim * threads * 1e3:.3f} ms per "
            f"simulation per core, {REFERENCE_SECONDS / per_sim:,.0f}x the reference"
        )
    if cores > 1:
        print(f"scaling 1 -> {cores} threads: {per_thread[1] / per_thread[cores]:.2f}x")


if __name__ == "__main__":
    main()
