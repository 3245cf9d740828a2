"""Benchmark: clustering at scale, each method on 5,000 / 20,000 / 100,000 entries, k = 20.

    python benchmarks/bench_cluster_scale.py --run RUN [--sizes 5000,20000,100000] [--repeat 3]
        [--exact-at 20000] [--quality-at 5000,20000] [--k 20]

RUN is a run folder with a real archive (``swarmatlas search random --samples 100000
--representation handcrafted-aware --seed 0 --out RUN``, about 10 minutes on 2 cores); its
vectors are cached as RUN/vectors.npy. Keep RUN outside the repository.

Part 1 (time, memory): every family name (``kmedoids``, ``hierarchical``, ``spectral``: exact
up to 10,000 entries, the large-archive variant above) on the first N entries, each run in a
fresh process (``swarmatlas.clustering.probe``): median wall seconds over ``--repeat`` runs,
peak memory added (VmHWM), the budget estimate, and the 1-minute load average before each run.
``--exact-at`` adds the exact variants at those sizes (20,000 needs about 3.3 GB each).

Part 2 (quality): on the first N entries (``--quality-at``), the exact methods against the
large-archive variants: k-medoids loss and representatives (CLARA with its default sample of
4,000 and with smaller samples, seeds 0-2), Ward's within-cluster sum of squares, and the
adjusted Rand index of spectral-lanczos against spectral-exact. Timing is never asserted.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

FAMILIES = ("kmedoids", "hierarchical", "spectral")


def load_vectors(run: str) -> str:
    """Path of RUN/vectors.npy, written from RUN/archive.jsonl the first time."""
    npy = Path(run) / "vectors.npy"
    if not npy.exists():
        from swarmatlas.search.runs import read_archive

        np.save(npy, read_archive(run).vectors)
    return str(npy)


def load_average() -> float:
    with open("/proc/loadavg", encoding="ascii") as f:
        return float(f.read().split()[0])


def machine() -> str:
    cpu = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo", encoding="ascii") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if "model name" in line)
    except (OSError, StopIteration):
        pass
    mem = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    return f"{os.cpu_count()} cores ({cpu}), {mem:.0f} GiB RAM"


def part_time(npy: str, sizes: list[int], methods: list[str], k: int, repeat: int) -> None:
    from swarmatlas.clustering.probe import probe

    print(f"\n## Time and memory, k = {k}, median of {repeat} (fresh process each)")
    print(
        f"{'method':12s} {'variant':8s} {'entries':>8s} {'seconds':>8s} {'runs (s)':>24s} "
        f"{'peak MiB':>9s} {'estimate':>9s} {'load':>10s}"
    )
    for n in sizes:
        for method in methods:
            runs, loads, peaks = [], [], []
            variant = "?"
            for _ in range(repeat):
                loads.append(load_average())
                p = probe(method, n, k=k, npy=npy)
                runs.append(p.seconds)
                peaks.append(p.peak_bytes)
                variant, estimate = p.variant, p.estimate_bytes
            shown = " ".join(f"{s:.1f}" for s in runs)
            print(
                f"{method.split('-')[0]:12s} {variant:8s} {n:8d} {statistics.median(runs):8.1f} "
                f"{shown:>24s} {max(peaks) / 2**20:9.0f} {estimate / 2**20:9.0f} "
                f"{min(loads):4.1f}-{max(loads):4.1f}",
                flush=True,
            )


def part_quality(npy: str, n: int, k: int) -> None:
    from sklearn.metrics import adjusted_rand_score

    from swarmatlas.clustering import cluster, representatives
    from swarmatlas.clustering.scalable import clara_cluster, kmedoids_loss

    x = np.ascontiguousarray(np.load(npy)[:n])
    print(f"\n## Quality on the first {n} entries, k = {k} (load {load_average():.1f})")
    t = time.perf_counter()
    exact = cluster(x, "kmedoids-exact", k=k, seed=0, memory_budget=None)
    assert exact.medoids is not None
    exact_loss = kmedoids_loss(x, exact.medoids)
    exact_reps = {r.index for r in representatives(x, exact)}
    print(f"kmedoids-exact  seed 0: loss {exact_loss:.2f}  ({time.perf_counter() - t:.1f} s)")
    for size in (None, 2000, 1000):
        for seed in (0, 1, 2):
            t = time.perf_counter()
            result = clara_cluster(x, k, seed=seed, sample_size=size)
            assert result.medoids is not None
            loss = kmedoids_loss(x, result.medoids)
            reps = {r.index for r in representatives(x, result)}
            label = "default 4000" if size is None else str(size)
            print(
                f"kmedoids-clara  sample {label:>12s} seed {seed}: loss {loss:.2f} "
                f"= {100 * (loss / exact_loss - 1):+.2f} % vs exact; {len(reps)} distinct "
                f"representatives, {len(reps & exact_reps)} shared with exact "
                f"({time.perf_counter() - t:.1f} s)",
                flush=True,
            )

    def sse(labels: np.ndarray) -> float:
        return float(sum(((x[labels == c] - x[labels == c].mean(0)) ** 2).sum() for c in range(k)))

    ward = {v: cluster(x, f"hierarchical-{v}", k=k, memory_budget=None) for v in ("exact", "knn")}
    ratio = sse(ward["knn"].labels) / sse(ward["exact"].labels)
    print(
        f"hierarchical-knn: within-cluster sum of squares {100 * (ratio - 1):+.2f} % vs exact; "
        f"ARI {adjusted_rand_score(ward['exact'].labels, ward['knn'].labels):.3f}"
    )
    spec = {v: cluster(x, f"spectral-{v}", k=k, memory_budget=None) for v in ("exact", "lanczos")}
    ari = adjusted_rand_score(spec["exact"].labels, spec["lanczos"].labels)
    print(f"spectral-lanczos: ARI {ari:.3f} vs spectral-exact (seed 0)", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--run", required=True, help="run folder with archive.jsonl")
    parser.add_argument("--sizes", default="5000,20000,100000")
    parser.add_argument("--methods", default=",".join(FAMILIES))
    parser.add_argument("--exact-at", default="", help="sizes for the exact variants too")
    parser.add_argument("--quality-at", default="5000", help="sizes for part 2 ('' = skip)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--k", type=int, default=20)
    args = parser.parse_args()

    def ints(text: str) -> list[int]:
        return [int(s) for s in text.split(",") if s.strip()]

    npy = load_vectors(args.run)
    available = np.load(npy, mmap_mode="r").shape
    print(f"# Clustering at scale: {machine()}")
    print(f"archive {args.run}: {available[0]} x {available[1]} vectors")
    part_time(npy, ints(args.sizes), args.methods.split(","), args.k, args.repeat)
    exact_sizes = ints(args.exact_at)
    if exact_sizes:
        exact = [f"{m}-exact" for m in args.methods.split(",")]
        part_time(npy, exact_sizes, exact, args.k, 1)
    for n in ints(args.quality_at):
        part_quality(npy, n, args.k)


if __name__ == "__main__":
    main()
