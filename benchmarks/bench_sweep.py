"""Wall time of the automated Table I sweep, per representation and archive source.

Run: ``nice -n 19 python benchmarks/bench_sweep.py --out RESULTS [--quick] [--representations
handcrafted,handcrafted-aware,learned,learned-aware] [--workers 2 | --scheduler ADDRESS]
[--no-renders]``.
It calls the same code as ``swarmatlas experiment automated`` (without creating sessions) and
prints the seconds of every run and clustering, the renders, and the totals. A results folder
that already holds finished runs is resumed (finished runs cost ~0 s), so use a fresh --out.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from collections import defaultdict

from swarmatlas.experiments.driver import run_sweep
from swarmatlas.experiments.plan import SweepConfig

NO_RESNET = "handcrafted,handcrafted-aware,learned,learned-aware"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", required=True)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--representations", default=NO_RESNET)
    parser.add_argument("--workers", type=int, default=0)
    parser.add_argument("--scheduler", default=None, help="tcp://HOST:PORT or local:N (Dask)")
    parser.add_argument("--no-renders", action="store_true")
    args = parser.parse_args()
    reps = tuple(x for x in args.representations.split(",") if x)
    config = (
        SweepConfig.quick(representations=reps) if args.quick else SweepConfig(representations=reps)
    )
    from swarmatlas.workers.pool import SerialPool, WorkerPool, dask_pool

    sizes = {"n_agents": config.n_agents, "steps": config.steps}
    if args.scheduler:
        pool = dask_pool(args.scheduler, **sizes)
    elif args.workers == 0:
        pool = SerialPool(**sizes)
    else:
        pool = WorkerPool(args.workers, **sizes)
    pool.warm()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"load {os.getloadavg()[0]:.2f} at start; workers={args.workers} "
        f"scheduler={args.scheduler}"
    )
    t0 = time.perf_counter()
    with pool:
        _, times = run_sweep(
            args.out,
            config,
            pool,
            renders=not args.no_renders,
            runs_at_once=1 if args.workers == 0 and not args.scheduler else None,
        )
    wall = time.perf_counter() - t0
    per_rep: dict[str, float] = defaultdict(float)
    for slug, sec in times.runs.items():
        rep, run = slug.split("/")
        per_rep[f"{rep} {run.split('-')[0]}"] += sec
        print(f"run {slug:36s} {sec:8.1f} s")
    for key, sec in sorted(per_rep.items()):
        print(f"total {key:34s} {sec:8.1f} s")
    print(f"clustering (all)                           {sum(times.clustering.values()):8.1f} s")
    print(f"renders ({times.rendered})                            {times.renders:8.1f} s")
    print(f"runs (all)                                 {sum(times.runs.values()):8.1f} s")
    print(
        f"WALL                                       {wall:8.1f} s "
        f"(load {os.getloadavg()[0]:.2f} at end)"
    )


if __name__ == "__main__":
    main()
