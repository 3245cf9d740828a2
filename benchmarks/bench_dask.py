"""Dask figures: per-task overhead, the paper-size search and the sweep on three pools.

    nice -n 19 python -u benchmarks/bench_dask.py [--quick] [--only overhead,search,sweep]

(a) the local pool (``WorkerPool(2)``: spawn processes, SwarmAtlas's own dispatcher),
(b) ``DaskPool("local:2")`` (a LocalCluster of 2 worker processes),
(c) ``DaskPool(tcp://...)`` on a ``dask scheduler`` and 2 ``dask worker --nthreads 1`` processes
    that this script starts on 127.0.0.1,
measured back to back for each figure, with the 1-minute load average beside each. The sweep is
the paper's without ResNet (4 representations x 2 sources x 3 seeds: 24 archives of 5000, 72
clusterings, the renders); ``--quick`` runs its small version (and a 10-generation search). The
last lines project the sweep onto 16 and 64 workers from the per-task costs measured in (c).
Timing never goes into the tests; the archives of (a), (b), (c) are compared and must be equal.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

NO_RESNET = ("handcrafted", "handcrafted-aware", "learned", "learned-aware")


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def noop(x: int) -> int:
    return x


@contextmanager
def dask_processes(n_workers: int, log_dir: Path) -> Any:
    """``dask scheduler`` + ``n_workers`` ``dask worker`` processes on 127.0.0.1."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    dask = [sys.executable, "-m", "dask"]
    env = {**os.environ, "DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION": "1.0"}
    address = f"tcp://127.0.0.1:{port}"
    log = open(log_dir / "dask.log", "ab")  # noqa: SIM115 - closed below
    procs = [
        subprocess.Popen(
            [*dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
            stdout=log,
            stderr=subprocess.STDOUT,
            env=env,
        )
    ]
    time.sleep(2)
    for i in range(n_workers):
        worker = [*dask, "worker", address, "--nthreads", "1", "--no-dashboard", "--name", f"w{i}"]
        procs.append(subprocess.Popen(worker, stdout=log, stderr=subprocess.STDOUT, env=env))
    try:
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=30)
        log.close()


def make_pools(which: str, address: str, steps: int) -> Any:
    from swarmatlas.workers.dask_pool import DaskPool
    from swarmatlas.workers.pool import WorkerPool

    if which == "a":
        return WorkerPool(2, steps=steps)
    return DaskPool("local:2" if which == "b" else address, steps=steps)


LABEL = {
    "a": "(a) local WorkerPool(2)",
    "b": "(b) Dask LocalCluster(2)",
    "c": "(c) dask scheduler + 2 workers",
}


def bench_overhead(address: str) -> dict[str, float]:
    """No-op tasks: throughput cost per task and one task's round trip, on (b) and (c)."""
    out: dict[str, float] = {}
    for which in ("b", "c"):
        pool = make_pools(which, address, 1200)
        pool.warm()
        client = pool.client
        n = 400
        t0 = time.perf_counter()
        client.gather([client.submit(noop, i, pure=False) for i in range(n)])
        per_task = (time.perf_counter() - t0) / n
        trips = []
        for i in range(30):
            t0 = time.perf_counter()
            client.submit(noop, i, pure=False).result()
            trips.append(time.perf_counter() - t0)
        pool.close()
        out[which] = 2 * per_task  # worker-seconds per task on 2 workers
        print(
            f"overhead {LABEL[which]:32s} {1e3 * per_task:6.2f} ms wall per no-op task "
            f"({1e3 * 2 * per_task:.2f} ms of a worker), round trip "
            f"{1e3 * float(np.median(trips)):.2f} ms median; {load()}"
        )
    return out


def bench_search(address: str, generations: int) -> dict[str, float]:
    """The paper-size novelty search (100 a generation, handcrafted-aware) on a, b, c."""
    from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch

    config = NoveltyConfig(population=100, generations=generations)
    walls: dict[str, float] = {}
    archives = {}
    for which in ("a", "b", "c"):
        pool = make_pools(which, address, config.steps)
        pool.warm()
        before = load()
        search = NoveltySearch(config, 0)
        t0 = time.perf_counter()
        while not search.done:
            genomes, seeds = search.ask()
            search.tell(pool.evaluate(genomes, seeds, config.representation))
        walls[which] = time.perf_counter() - t0
        archives[which] = search.archive.vectors
        pool.close()
        print(
            f"search {generations}x100 {LABEL[which]:32s} {walls[which]:7.2f} s "
            f"({before} -> {load()})"
        )
    same = all(np.array_equal(archives["a"], archives[w]) for w in "bc")
    print(
        f"search ratios (b)/(a) {walls['b'] / walls['a']:.3f}, (c)/(a) "
        f"{walls['c'] / walls['a']:.3f}; archives identical: {same}"
    )
    return walls


def _tree(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes()
        for p in sorted(root.rglob("*"))
        if p.is_file() and p.name != "times.json"
    }


def bench_sweep(address: str, quick: bool, tmp: Path) -> dict[str, Any]:
    """The sweep without ResNet on a, b, c; (c) also records every task's compute time."""
    import distributed

    from swarmatlas.experiments.driver import run_sweep
    from swarmatlas.experiments.plan import SweepConfig

    config = (
        SweepConfig.quick(representations=NO_RESNET)
        if quick
        else SweepConfig(representations=NO_RESNET)
    )
    walls: dict[str, float] = {}
    trees = {}
    stream: list[dict[str, Any]] = []
    costs: dict[Any, float] = {}
    times: Any = None
    for which in ("a", "b", "c"):
        pool = make_pools(which, address, config.steps)
        pool.warm()
        before = load()
        out = tmp / f"sweep-{which}"
        t0 = time.perf_counter()
        if which == "c":
            with distributed.get_task_stream(client=pool.client) as ts:
                _, times = run_sweep(out, config, pool)
            stream = ts.data
            costs = pool.costs()
        else:
            run_sweep(out, config, pool)
        walls[which] = time.perf_counter() - t0
        pool.close()
        trees[which] = _tree(out)
        shutil.rmtree(out)
        print(f"sweep {LABEL[which]:32s} {walls[which]:8.1f} s ({before} -> {load()})")
    same = all(trees["a"] == trees[w] for w in "bc")
    print(
        f"sweep ratios (b)/(a) {walls['b'] / walls['a']:.3f}, (c)/(a) "
        f"{walls['c'] / walls['a']:.3f}; results identical, byte for byte: {same}"
    )
    return {"walls": walls, "stream": stream, "costs": costs, "config": config, "times": times}


def project(sweep: dict[str, Any], overhead: float) -> None:
    """The sweep's time on W workers from (c)'s per-task costs.

    T(W) = max(work / W, longest chain): ``work`` is every task's compute plus the per-task
    overhead; the chain is the slowest run: its generations one after another (each as long as
    its largest chunk at W workers, plus the round trip and the client's novelty scoring), then
    its slowest clustering and render.
    """
    config, stream, costs = sweep["config"], sweep["stream"], sweep["costs"]
    by_kind: dict[str, list[float]] = defaultdict(list)
    for task in stream:
        kind = str(task["key"]).split("-", 1)[0]
        compute = sum(
            s["stop"] - s["start"] for s in task["startstops"] if s["action"] == "compute"
        )
        by_kind[kind].append(compute)
    work = sum(map(sum, by_kind.values()))
    tasks = sum(map(len, by_kind.values()))
    for kind, secs in sorted(by_kind.items()):
        print(
            f"tasks {kind:22s} {len(secs):6d} tasks, {sum(secs):8.1f} s compute, "
            f"max {max(secs):.2f} s"
        )
    wall_c = sweep["walls"]["c"]
    print(
        f"measured: {work:.1f} s of compute in {tasks} tasks; (c) kept 2 workers busy "
        f"{100 * work / (2 * wall_c):.0f} % of its {wall_c:.1f} s"
    )
    clustering = max(by_kind.get("swarmatlas_task", [0.0]))
    render = max(by_kind.get("swarmatlas_render", [0.0]))
    per_sim = {key[0]: sec for key, sec in costs.items()}
    client_gen = 0.02  # novelty scoring + breeding of one generation in the client (bench_search)
    from swarmatlas.workers.dask_pool import MIN_TASK_SECONDS

    for w in (2, 16, 64):
        chain = 0.0
        for _rep, c in per_sim.items():
            lo = max(1, int(np.ceil(MIN_TASK_SECONDS / c)))
            chunks = min(w, max(1, 100 // lo))
            per_gen = int(np.ceil(100 / chunks)) * c + client_gen + 0.005
            chain = max(chain, per_gen * max(config.generations, config.samples // 100))
        chain += clustering + render
        total = (work + tasks * overhead) / w
        print(
            f"projected sweep on {w:2d} workers: {max(total, chain):7.1f} s "
            f"(work/W {total:.1f} s, longest chain {chain:.1f} s)"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="small sweep, 10-generation search")
    parser.add_argument("--only", default="overhead,search,sweep")
    args = parser.parse_args()
    only = set(args.only.split(","))
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}; {load()} at start"
    )
    with tempfile.TemporaryDirectory() as d, dask_processes(2, Path(d)) as address:
        tmp = Path(d)
        overhead = {"c": 0.005}
        if "overhead" in only:
            overhead = bench_overhead(address)
        if "search" in only:
            bench_search(address, 10 if args.quick else 50)
        if "sweep" in only:
            sweep = bench_sweep(address, args.quick, tmp)
            project(sweep, overhead["c"])
    print(f"{load()} at the end")


if __name__ == "__main__":
    main()
