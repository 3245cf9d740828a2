"""Table I cells labelled by the simulated person: the paper's three methods beside ``guided``.

Runs the automated sweep (the same code as ``swarmatlas experiment automated``, without renders
or sessions; resumable in ``--out``) and labels every taxonomy's 20 representatives with
``bench_discovery.SimulatedPerson``, who sees each representative's own run (genome and seed
simulated again) and saves each behaviour it can name once. A cell is the distinct behaviours
saved, mean ± s.e. over the seeds, as the Taxonomy screen computes it.

    nice python benchmarks/bench_guided_table.py --out RESULTS [--representations
        handcrafted-aware,ssl-aware] [--sources random,novelty] [--seeds 0,1,2]
        [--methods kmedoids,hierarchical,spectral,guided]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).parent))
from bench_discovery import SimulatedPerson  # noqa: E402
from swarmatlas.experiments.driver import run_sweep  # noqa: E402
from swarmatlas.experiments.plan import SweepConfig  # noqa: E402
from swarmatlas.workers.pool import SerialPool  # noqa: E402


def found(person: SimulatedPerson, taxonomy: dict[str, Any]) -> int:
    """Distinct behaviours the person names among the representatives."""
    reps = taxonomy["representatives"]
    tiles = [
        {"genome": m["genome"], "seed": m["seed"], "n_agents": 24, "steps": 1200} for m in reps
    ]
    names = {person.name(v) for v in person.perceive(tiles)}
    return len(names - {None})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--representations", default="handcrafted-aware,ssl-aware")
    parser.add_argument("--sources", default="random,novelty")
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--methods", default="kmedoids,hierarchical,spectral,guided")
    args = parser.parse_args()
    split = lambda s: tuple(x for x in s.split(",") if x)  # noqa: E731
    config = SweepConfig(
        representations=split(args.representations),
        sources=split(args.sources),
        methods=split(args.methods),
        seeds=tuple(int(s) for s in split(args.seeds)),
    )
    pool = SerialPool(n_agents=config.n_agents, steps=config.steps)
    with pool:
        taxonomies, _ = run_sweep(args.out, config, pool, renders=False, runs_at_once=1)
    person = SimulatedPerson(0)
    cells: dict[tuple[str, str, str], list[int]] = {}
    for tax in taxonomies:
        key = (tax["representation"], tax["source"], tax["method"])
        cells.setdefault(key, []).append(found(person, tax))
    print(f"distinct behaviours in 20 representatives (our person), seeds {args.seeds}:")
    for (rep, source, method), counts in sorted(cells.items()):
        mean = statistics.fmean(counts)
        se = statistics.stdev(counts) / len(counts) ** 0.5 if len(counts) > 1 else 0.0
        print(f"  {rep:18s} {source:8s} {method:13s} {mean:5.2f} ± {se:.2f}  {counts}")
    print(f"best cell: {max(statistics.fmean(c) for c in cells.values()):.2f}")


if __name__ == "__main__":
    main()
