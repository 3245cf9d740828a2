"""Measure one clustering's time and peak memory in a fresh process (Linux ``/proc``).

``python -m swarmatlas.clustering.probe --method M --samples N [--npy FILE | --dim D] --k K``
prints one JSON object. The child imports everything and clusters a tiny set first (numba
caches, lazy imports), then resets the kernel's peak-RSS counter (``/proc/self/clear_refs``),
notes its resident memory, clusters, and reports ``peak_bytes = VmHWM - resident before``:
what the clustering itself added, the number :func:`~swarmatlas.clustering.budget.estimate_memory`
must bound. The vectors are either the first N rows of a ``.npy`` file or a seeded Gaussian
mixture of dimension D. Used by the tests and ``benchmarks/bench_cluster_scale.py``.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from swarmatlas.rng import Purpose, derive_rng


@dataclass(frozen=True)
class Probe:
    """One measured clustering: ``peak_bytes`` above the process's resident memory before it."""

    method: str
    variant: str
    n_samples: int
    dim: int
    k: int
    seconds: float
    peak_bytes: int
    baseline_bytes: int
    estimate_bytes: int
    labels_sha256: str


def _status_bytes(field: str) -> int:
    with open("/proc/self/status", encoding="ascii") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) * 1024
    raise RuntimeError(f"{field} not in /proc/self/status")


def mixture(n_samples: int, dim: int, seed: int = 0) -> np.ndarray:
    """``(n, dim)`` float64: 30 Gaussian blobs of different spreads (a stand-in archive)."""
    rng = derive_rng(seed, Purpose.CLUSTER_PROBE_DATA)
    centres = rng.uniform(-3.0, 3.0, size=(30, dim))
    which = rng.integers(0, 30, size=n_samples)
    spread = rng.uniform(0.1, 1.0, size=30)[which, None]
    return centres[which] + spread * rng.normal(size=(n_samples, dim))


def _child(args: argparse.Namespace) -> dict[str, Any]:
    import hashlib

    from swarmatlas.clustering import cluster
    from swarmatlas.clustering.budget import estimate_memory
    from swarmatlas.clustering.variants import resolve_method

    if args.npy:
        x = np.ascontiguousarray(np.load(args.npy, mmap_mode="r")[: args.samples], dtype=float)
    else:
        x = mixture(args.samples, args.dim, args.seed)
    n, dim = x.shape
    family, variant = resolve_method(args.method, n)
    name = f"{family}-{variant}"
    # warm up on two far-apart mixtures: every kernel of every path (component linking, dense
    # and Lanczos eigensolvers) is compiled or loaded before the measurement
    warm = np.concatenate([mixture(600, dim, 1), mixture(100, dim, 2) + 100.0])
    cluster(warm, name, k=min(args.k, 20), seed=args.seed)
    gc.collect()
    with open("/proc/self/clear_refs", "w", encoding="ascii") as f:
        f.write("5")  # resets VmHWM to the current RSS
    before = _status_bytes("VmRSS")
    start = time.perf_counter()
    result = cluster(x, name, k=args.k, seed=args.seed, memory_budget=None)
    seconds = time.perf_counter() - start
    peak = _status_bytes("VmHWM") - before
    digest = hashlib.sha256(result.labels.astype("<i8").tobytes()).hexdigest()
    return {
        "method": family,
        "variant": result.variant,
        "n_samples": n,
        "dim": dim,
        "k": args.k,
        "seconds": seconds,
        "peak_bytes": peak,
        "baseline_bytes": before,
        "estimate_bytes": estimate_memory(name, n, dim, args.k),
        "labels_sha256": digest,
    }


def probe(
    method: str,
    n_samples: int,
    *,
    k: int = 20,
    seed: int = 0,
    npy: str | None = None,
    dim: int = 15,
    env: dict[str, str] | None = None,
    timeout: float | None = None,
) -> Probe:
    """Run one clustering in a child process and return its measured time and peak memory."""
    cmd = [sys.executable, "-m", "swarmatlas.clustering.probe", "--method", method]
    cmd += ["--samples", str(n_samples), "--k", str(k), "--seed", str(seed), "--dim", str(dim)]
    if npy:
        cmd += ["--npy", npy]
    out = subprocess.run(
        cmd, capture_output=True, text=True, check=True, env=env or dict(os.environ),
        timeout=timeout,
    )  # fmt: skip
    return Probe(**json.loads(out.stdout.strip().splitlines()[-1]))


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--method", required=True)
    p.add_argument("--samples", type=int, required=True)
    p.add_argument("--k", type=int, default=20)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--npy", default=None, help="vectors: the first N rows of this .npy file")
    p.add_argument("--dim", type=int, default=15, help="dimension of the synthetic vectors")
    print(json.dumps(_child(p.parse_args(argv))))


if __name__ == "__main__":
    main()
