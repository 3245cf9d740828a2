"""The CLI's marginal cost per simulation: `swarmatlas simulate --genomes FILE --json`, 500 - 50.

Usage: python benchmarks/bench_cli.py [--small 50] [--large 500] [--repeats 7] [--seed 0]
Writes two genome CSVs (random genomes of the search domain, drawn from --seed) to a temporary
directory, runs the real console script `swarmatlas` on each as a subprocess (alternately, after
one warm-up run each), and prints the medians, the marginal cost (T_large - T_small) /
(large - small) per simulation, that figure times the number of cores (the CLI simulates on all
of them), and, for comparison, the in-process `simulate_batch` figure per simulation per core on
the same genomes (what benchmarks/bench_sim.py measures). Issue 11's goal: the CLI figure at most
10% above the in-process one. The machine's speed drifts on a shared host, so every repeat also
times simulate_batch on the marginal rows right after its two CLI runs, and the ratio of each
repeat's pair is reported too (its median is the figure least moved by the drift).
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np

from swarmatlas.genome import random_genomes
from swarmatlas.sim.simulate import simulate_batch


def _console_script() -> list[str]:
    here = Path(sys.executable).parent / "swarmatlas"
    exe = str(here) if here.exists() else shutil.which("swarmatlas")
    if exe is None:
        raise SystemExit("the `swarmatlas` console script is not installed next to this Python")
    return [exe]


def _write_csv(path: Path, genomes: np.ndarray) -> None:
    header = "vA_l0,vA_r0,vA_l1,vA_r1,vB_l0,vB_r0,vB_l1,vB_r1,eta"
    rows = [",".join(repr(float(v)) for v in g) for g in genomes]
    path.write_text("\n".join([header, *rows]) + "\n")


def _child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _run(cmd: list[str]) -> tuple[float, float]:
    """Wall seconds and CPU seconds (all threads) of one run of ``cmd``."""
    c0 = _child_cpu()
    t0 = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, check=True)
    elapsed = time.perf_counter() - t0
    if not out.stdout:
        raise SystemExit(f"no output from {' '.join(cmd)}")
    return elapsed, _child_cpu() - c0


def _in_process(genomes: np.ndarray, repeats: int) -> tuple[float, float]:
    """Median wall seconds per simulation per core, and CPU seconds per simulation, of
    simulate_batch on all cores."""
    seeds = np.zeros(genomes.shape[0], dtype=np.int64)
    simulate_batch(genomes[:4], seeds[:4], steps=50)
    cores = numba.get_num_threads()
    walls, cpus = [], []
    for _ in range(repeats):
        c0 = time.process_time()
        t0 = time.perf_counter()
        simulate_batch(genomes, seeds)
        walls.append((time.perf_counter() - t0) / genomes.shape[0] * cores)
        cpus.append((time.process_time() - c0) / genomes.shape[0])
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--small", type=int, default=50)
    ap.add_argument("--large", type=int, default=500)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    genomes = random_genomes(np.random.default_rng(args.seed), args.large)
    cores = numba.get_num_threads()
    load = os.getloadavg()
    print(
        f"machine: {os.cpu_count()} cores ({cores} numba threads), numba {numba.__version__}; "
        f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"
    )
    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for n in (args.small, args.large):
            files[n] = Path(tmp) / f"genomes-{n}.csv"
            _write_csv(files[n], genomes[:n])
        base = [*_console_script(), "simulate", "--json", "--genomes"]
        for n in files:  # warm-up: imports, numba's cache
            _run([*base, str(files[n])])
        runs: dict[int, list[tuple[float, float]]] = {n: [] for n in files}
        paired: list[float] = []  # per repeat: CLI marginal / in-process, measured together
        marginal_rows = genomes[args.small : args.large]
        _in_process(marginal_rows[:8], 1)  # compile (or load numba's cache) here too
        for _ in range(args.repeats):
            for n in files:
                runs[n].append(_run([*base, str(files[n])]))
            here, _ = _in_process(marginal_rows, 1)
            cli = (runs[args.large][-1][0] - runs[args.small][-1][0]) / marginal_rows.shape[0]
            paired.append(cli * cores / here)
    wall = {n: statistics.median(w for w, _ in r) for n, r in runs.items()}
    cpu = {n: statistics.median(c for _, c in r) for n, r in runs.items()}
    for n, r in runs.items():
        print(
            f"  {n:4d} rows: wall median {wall[n]:.3f} s (min {min(w for w, _ in r):.3f} s), "
            f"CPU median {cpu[n]:.3f} s ({len(r)} runs)"
        )
    rows = args.large - args.small
    marginal = (wall[args.large] - wall[args.small]) / rows
    marginal_cpu = (cpu[args.large] - cpu[args.small]) / rows
    per_core, per_sim_cpu = _in_process(genomes, max(3, args.repeats // 2))
    print(
        f"CLI marginal cost: {marginal * 1e3:.3f} ms per simulation, {marginal * cores * 1e3:.3f} "
        f"ms x {cores} cores (CPU {marginal_cpu * 1e3:.3f} ms per simulation)\n"
        f"in-process simulate_batch on the same genomes: {per_core * 1e3:.3f} ms per simulation "
        f"per core (CPU {per_sim_cpu * 1e3:.3f} ms)\n"
        f"CLI / in-process: {marginal * cores / per_core:.2f} wall, "
        f"{marginal_cpu / per_sim_cpu:.2f} CPU (goal <= 1.10)\n"
        f"paired per repeat (CLI marginal / in-process on the marginal rows, timed together): "
        f"median {statistics.median(paired):.2f} (min {min(paired):.2f}, max {max(paired):.2f})"
    )
    load = os.getloadavg()
    print(f"load average after: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")


if __name__ == "__main__":
    main()
