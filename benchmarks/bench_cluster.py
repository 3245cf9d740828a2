"""Benchmark: clustering a 5000-entry archive with each method at k = 20.

    python benchmarks/bench_cluster.py [--run RUN] [--samples 5000] [--k 20]

(In-process, one archive size; for 5,000 / 20,000 / 100,000 with peak memory and the
large-archive variants see bench_cluster_scale.py.)

Without ``--run`` it first builds a real random archive (simulated, handcrafted-aware) of
``--samples`` entries; with ``--run`` it clusters that run folder's archive.
"""

from __future__ import annotations

import argparse
import time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--run", default=None, help="a run folder with archive.jsonl")
    parser.add_argument("--samples", type=int, default=5000)
    parser.add_argument("--k", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from swarmatlas.clustering import METHODS, cluster, representatives
    from swarmatlas.search.random_archive import build_random_archive
    from swarmatlas.search.runs import read_archive
    from swarmatlas.workers.pool import SerialPool

    if args.run:
        archive = read_archive(args.run)
        source = args.run
    else:
        pool = SerialPool()
        t = time.perf_counter()
        archive = build_random_archive(
            args.seed, args.samples, lambda g, s: pool.evaluate(g, s, "handcrafted-aware")
        )
        source = f"random archive, simulated in {time.perf_counter() - t:.1f} s"
    print(f"clustering {len(archive)} x {archive.dim} vectors ({source}), k = {args.k}")
    for method in METHODS:
        t = time.perf_counter()
        result = cluster(archive.vectors, method, k=args.k, seed=args.seed)
        reps = representatives(archive.vectors, result)
        dt = time.perf_counter() - t
        sizes = sorted(result.sizes().tolist(), reverse=True)
        print(
            f"  {method:12s} {result.variant:8s} {dt:7.2f} s   {len(reps)} representatives, "
            f"largest clusters {sizes[:3]}, smallest {sizes[-1]}"
        )


if __name__ == "__main__":
    main()
