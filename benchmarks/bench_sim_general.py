"""Cost per agent-tick of the general simulator (``sim/general.py``) against the swarm size.

Usage: python benchmarks/bench_sim_general.py [--runs 40] [--steps 1200] [--repeats 3]
Prints, for N = 24, 48, 96, 192 and M = 2, 3 (random controllers from the paper's 21-value gene
domain, random types, the paper's sensor), the process CPU time per agent-tick (the least of the
repeats, 1 thread: the machine is shared; CPU time is disturbed less than wall time, and the
least of several repeats least of all), with
by default, with the all-pair scans and with the grid for collisions and rays; and the paper's
kernel (``simulate_batch``) at N = 24 for reference. Issue 19's goal: at N = 192 no more than 3x
the cost per agent-tick at N = 24.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from swarmatlas.genome import VELOCITY_DOMAIN, random_genomes
from swarmatlas.sim.general import GRID_MIN_AGENTS, simulate_general
from swarmatlas.sim.simulate import initial_poses_batch, simulate_batch

PAPER_SENSOR = np.array([[0.0, 0.0, 0.0, np.inf, -1.0, 0.0, 0.0]])


def _cpu(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        c0 = time.process_time()
        fn()
        times.append(time.process_time() - c0)
    return min(times)


def general_cost(n: int, m: int, args, **force: bool) -> float:
    """Least CPU nanoseconds per agent-tick of ``args.runs`` runs of n agents, m types."""
    rng = np.random.default_rng(n * 10 + m)
    ctrl = VELOCITY_DOMAIN[rng.integers(0, VELOCITY_DOMAIN.size, (args.runs, m, 2, 2))]
    types = np.sort(rng.integers(0, m, (args.runs, n)), axis=1).astype(np.int8)
    seeds = np.arange(args.runs, dtype=np.int64)
    x, y, th = initial_poses_batch(seeds, n)

    def go() -> None:
        simulate_general(ctrl, types, x, y, th, steps=args.steps, sensors=PAPER_SENSOR,
                         seeds=seeds, n_types=m, threads=1, **force)  # fmt: skip

    simulate_general(ctrl[:1], types[:1], x[:1], y[:1], th[:1], steps=5, sensors=PAPER_SENSOR,
                     seeds=seeds[:1], n_types=m, **force)  # fmt: skip
    return _cpu(go, args.repeats) * 1e9 / (args.runs * args.steps * n)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--steps", type=int, default=1200)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    genomes = random_genomes(np.random.default_rng(0), args.runs)
    seeds = np.arange(args.runs)
    simulate_batch(genomes[:2], seeds[:2], steps=5)
    paper = _cpu(lambda: simulate_batch(genomes, seeds, steps=args.steps, threads=1), args.repeats)
    print(f"{args.runs} runs x {args.steps} ticks, 1 thread, process CPU time, least of "
          f"{args.repeats}; grid from {GRID_MIN_AGENTS} agents on")  # fmt: skip
    per = paper * 1e9 / (args.runs * args.steps * 24)
    print(f"paper kernel (simulate_batch), N = 24: {per:.1f} ns per agent-tick")
    print("ns per agent-tick: default (all pairs below 128 agents, then the collision grid), all")
    print("pairs, the grid for collisions and rays (force_grid); the default's ratio to N = 24")
    print(" M    N   default   all-pair   full grid   default / default(N=24)")
    for m in (2, 3):
        base = None
        for n in (24, 48, 96, 192):
            cost = general_cost(n, m, args)
            pairs = general_cost(n, m, args, force_all_pairs=True)
            full = general_cost(n, m, args, force_grid=True)
            base = base or cost
            print(f"{m:2d} {n:4d} {cost:9.1f} {pairs:10.1f} {full:11.1f} {cost / base:25.2f}")


if __name__ == "__main__":
    main()
