"""Benchmark: novelty scoring of one generation (100 queries) against a 5000 x 15 archive.

Goal < 20 ms. Compares SwarmAtlas's exact brute-force kernel with scikit-learn's
NearestNeighbors (ball tree, as the reference code used) for scale.

    python benchmarks/bench_novelty.py [--archive 5000] [--dim 15] [--queries 100] [--k 14]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np


def _time(fn, repeats: int) -> list[float]:
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--archive", type=int, default=5000)
    parser.add_argument("--dim", type=int, default=15)
    parser.add_argument("--queries", type=int, default=100)
    parser.add_argument("--k", type=int, default=14)
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args()

    from swarmatlas.search.knn import novelty_scores

    rng = np.random.default_rng(0)
    vectors = rng.normal(size=(args.archive, args.dim))
    queries = np.arange(args.archive - args.queries, args.archive)
    novelty_scores(vectors, queries, args.k)  # load the numba kernel
    ours = _time(lambda: novelty_scores(vectors, queries, args.k), args.repeats)

    from sklearn.neighbors import NearestNeighbors

    def sklearn_scores():
        nn = NearestNeighbors(n_neighbors=args.k + 1, algorithm="ball_tree").fit(vectors)
        dist, _ = nn.kneighbors(vectors[queries])
        return dist.sum(axis=1) / args.k

    theirs = _time(sklearn_scores, max(5, args.repeats // 10))
    diff = np.max(np.abs(sklearn_scores() - novelty_scores(vectors, queries, args.k)))
    print(f"{args.queries} queries vs {args.archive} x {args.dim}, k={args.k}")
    print(
        f"  swarmatlas brute force: median {1e3 * statistics.median(ours):.2f} ms, "
        f"min {1e3 * min(ours):.2f} ms  (goal < 20 ms)"
    )
    print(f"  sklearn ball tree (fit + query): median {1e3 * statistics.median(theirs):.2f} ms")
    print(f"  max |difference| between the two: {diff:.2e}")


if __name__ == "__main__":
    main()
