"""Robustness reports: (a) the cost of one discovery's default report, (b) a report for the 23
gallery behaviours (seeds x swarm sizes x two noise levels) judged against a taxonomy made of
the gallery itself (23 labels).

Usage: python benchmarks/bench_robustness.py [--seeds 10] [--repeats 3] [--markdown]

(a) runs ``swarmatlas.robustness.robustness`` on the gallery's Spiral with the default grid
(seeds 0-9 x N = 12, 24, 48 x noise 0 / 5 % x gain spread 0 / 0.1 x delay 0 / 2 ticks: 240
runs), judged by the gallery taxonomy, in this process on all cores: the first call (numba's
cache loaded) and the best of the repeats. Its time includes the gallery reference (115 runs),
the taxonomy's vectors and the discovery's own run.
(b) the taxonomy: each behaviour's runs with seeds 0-4 at the paper's size and length, labelled
with its name (the suggestions' prior); each behaviour is re-run with seeds 100.. (none of the
taxonomy's) at N = 12, 24, 48 with noise 0 and 5 % (false positive = false negative), no gain
spread, no delay. A cell is the share of runs the taxonomy's label model still names as the
behaviour.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numba
import numpy as np

from swarmatlas.defaults import PAPER
from swarmatlas.gallery import gallery
from swarmatlas.genome import random_genomes
from swarmatlas.robustness import NoiseLevel, RobustnessRequest, gallery_taxonomy, robustness
from swarmatlas.robustness.evaluate import gallery_reference, vectors_of
from swarmatlas.robustness.judge import make_judge
from swarmatlas.robustness.report import summarise
from swarmatlas.robustness.runs import run_grid
from swarmatlas.sim.perturbed import Perturbation, simulate_perturbed_batch
from swarmatlas.sim.simulate import simulate_batch

EXAMPLE_SEEDS = tuple(range(5))


def _load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def default_report_cost(repeats: int) -> tuple[float, float, int]:
    """Seconds of the first and of the best default report, and its number of runs."""
    spiral = next(b for b in gallery() if b.name == "Spiral")
    taxonomy = gallery_taxonomy(EXAMPLE_SEEDS)
    times = []
    for _ in range(1 + repeats):
        t0 = time.perf_counter()
        report = robustness(spiral.genome, taxonomy, label="Spiral")
        times.append(time.perf_counter() - t0)
    return times[0], min(times[1:]), report.request.runs


def gallery_table(seeds: int) -> tuple[list[str], list[list[float]], float, str]:
    """Rows (behaviour names) x 6 shares, the seconds, and the judge's reason."""
    rep = PAPER.representation
    request = RobustnessRequest(
        seeds=tuple(range(100, 100 + seeds)),
        sizes=(12, 24, 48),
        noise=(NoiseLevel(), NoiseLevel(0.05, 0.05)),
        gain_spreads=(0.0,),
        delays=(0,),
    )
    t0 = time.perf_counter()
    scale, gap = gallery_reference(rep)
    taxonomy = gallery_taxonomy(EXAMPLE_SEEDS)
    examples = vectors_of([(r.genome, r.seed, r.n_agents, r.steps) for r in taxonomy], rep)
    labels = [r.label for r in taxonomy]
    names, rows, reason = [], [], ""
    for i, b in enumerate(gallery()):
        nominal = examples[i * len(EXAMPLE_SEEDS)]  # its seed-0 run
        judge = make_judge(
            scale=scale, vectors=examples, labels=labels, nominal=nominal, label=b.name, gap=gap
        )
        vectors = run_grid(b.genome, request, steps=PAPER.steps, representation=rep)
        report = summarise(judge, request, vectors, discovery={}, representation=rep)
        names.append(b.name)
        rows.append([r.share for r in report.results])
        reason = f"{judge.rule}, {len(judge.to_json()['labels'])} labels"
    return names, rows, time.perf_counter() - t0, reason


def perturbed_cost(n: int) -> tuple[float, float]:
    """CPU ms per simulation (24 agents, 1200 ticks, 1 thread) of the paper's kernel and of
    the perturbed path (5 % noise, gain spread 0.1, delay 2) on ``n`` random genomes."""
    genomes = random_genomes(np.random.default_rng(0), n)
    seeds = np.arange(n)
    p = Perturbation(0.05, 0.05, 0.1, 2)
    simulate_perturbed_batch(genomes[:2], seeds[:2], p, threads=1)  # compile / load the cache
    out = []
    for run in (
        lambda: simulate_batch(genomes, seeds, threads=1),
        lambda: simulate_perturbed_batch(genomes, seeds, p, threads=1),
    ):
        c0 = time.process_time()
        run()
        out.append(1000 * (time.process_time() - c0) / n)
    return out[0], out[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cores, numba {numba.__version__} "
        f"({numba.get_num_threads()} threads); load average before: {_load()}"
    )
    first, best, runs = default_report_cost(args.repeats)
    print(
        f"(a) one discovery's default report ({runs} runs, Spiral, judged by the 23-label "
        f"gallery taxonomy): first {first:.2f} s, best of {args.repeats} {best:.2f} s"
    )
    paper, perturbed = perturbed_cost(300)
    print(
        f"    per simulation (24 agents, 1200 ticks, CPU time, 1 thread): paper's kernel "
        f"{paper:.2f} ms, perturbed path (noise 5 %, gains 0.1, delay 2) {perturbed:.2f} ms"
    )
    names, rows, seconds, reason = gallery_table(args.seeds)
    n_runs = len(names) * 6 * args.seeds
    print(f"(b) 23 gallery behaviours x {args.seeds} seeds x N = 12, 24, 48 x noise 0 / 5 %: ")
    print(f"    {n_runs} runs in {seconds:.1f} s; judge: {reason}")
    print()
    print("| behaviour | N=12 | N=24 | N=48 | N=12, 5 % | N=24, 5 % | N=48, 5 % |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    # the report's order is noise-major: [noise 0: 12, 24, 48, noise 5 %: 12, 24, 48]
    for name, row in zip(names, rows, strict=True):
        print(f"| {name} | " + " | ".join(f"{x:.1f}" for x in row) + " |")
    mean = np.mean(np.asarray(rows), axis=0)
    print("| **mean** | " + " | ".join(f"**{x:.2f}**" for x in mean) + " |")
    print(f"\nload average after: {_load()}")


if __name__ == "__main__":
    main()
