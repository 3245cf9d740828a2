"""Benchmark: a whole paper-size novelty search, end to end (simulate + represent + novelty).

50 generations x 100 genomes, handcrafted-aware, k = 14, 24 agents, 1200 ticks (goal < 30 s
on the 2-core machine; the authors' code needs about 6.7 h for the same run there).

    python benchmarks/bench_search.py [--workers 0] [--generations 50] [--population 100]

``--workers 0`` evaluates in-process with numba threads over the batch; ``--workers N`` uses a
spawn-mode WorkerPool of N single-threaded processes (warm-up time is reported separately).
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--workers", type=int, default=0)
    parser.add_argument("--generations", type=int, default=50)
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--representation", default="handcrafted-aware")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
    from swarmatlas.workers.pool import SerialPool, WorkerPool

    config = NoveltyConfig(
        population=args.population, generations=args.generations, representation=args.representation
    )
    t0 = time.perf_counter()
    pool = SerialPool() if args.workers == 0 else WorkerPool(args.workers)
    pool.warm()
    warm = time.perf_counter() - t0
    search = NoveltySearch(config, args.seed)
    t_eval = t_tell = 0.0
    start = time.perf_counter()
    while not search.done:
        genomes, seeds = search.ask()
        a = time.perf_counter()
        vectors = pool.evaluate(genomes, seeds, config.representation)
        b = time.perf_counter()
        search.tell(vectors)
        t_tell += time.perf_counter() - b
        t_eval += b - a
    total = time.perf_counter() - start
    pool.close()
    n = len(search.archive)
    print(
        f"machine: {os.cpu_count()} cpus; workers={args.workers} "
        f"({'in-process numba threads' if args.workers == 0 else 'spawn processes'})"
    )
    print(
        f"novelty search {args.generations} x {args.population} = {n} evaluations, "
        f"{config.representation}, k={config.k}, {config.n_agents} agents, {config.steps} ticks"
    )
    print(f"  warm-up (numba load/compile, worker start): {warm:.2f} s (not in the total)")
    print(f"  total end to end: {total:.2f} s  (goal < 30 s)")
    print(f"  simulate + represent: {t_eval:.2f} s ({1e3 * t_eval / n:.2f} ms per evaluation)")
    print(
        f"  novelty scoring + breeding: {t_tell:.3f} s "
        f"({1e3 * t_tell / args.generations:.2f} ms per generation)"
    )
    print(
        f"  final archive: {n} x {search.archive.dim}; "
        f"mean novelty of last generation {np.mean(search.reports[-1].novelty):.4f}"
    )


if __name__ == "__main__":
    main()
