"""Our simulator against swarmsim 1.2.0 on the same worlds: features, nearest behaviour, time.

For each gallery behaviour: export (genome, seed) as a swarmsim world file, run it in swarmsim
itself (headless, its own loop, the paper's 1,200 steps), and compute our five whole-swarm
features (speed, angular momentum, radial variance, scatter, group rotation; the mean over the
last 100 ticks, ``sim/features.py``) on both runs. Printed per behaviour:

- ``ours`` and ``swarmsim``: the five features of each run;
- ``|d|``: the Euclidean distance of the two vectors; ``seed |d|``: for scale, the distance
  between our own runs of the same genome at seed s and seed s + 1 (what another placement
  changes);
- ``nearest``: the gallery behaviour whose run of ours (seed s, 15 type-aware features) is
  nearest swarmsim's run, Euclidean; ``out``: swarmsim's agents ending past our walls
  (a centre outside [15, 485]);
- ``s``: seconds swarmsim took (ours takes milliseconds);
- with ``--walls``, three more columns for a diagnostic beyond the file: swarmsim with its own
  ``Wall`` added around our arena in Python (``run.add_walls``; a world file cannot hold one):
  ``|d| wall``, its ``nearest`` and its ``out``.

Run: ``python benchmarks/bench_swarmsim.py [--behaviours a,b,c | --all] [--seed 0] [--walls]``
(needs the ``swarmsim`` extra).
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

from swarmatlas.gallery import find_behaviour, gallery
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS
from swarmatlas.sim.simulate import simulate, simulate_batch
from swarmatlas.swarmsim_export.compare import compare
from swarmatlas.swarmsim_export.run import swarmsim_version

DEFAULT = "nested-cycles,aggregation,cyclic-pursuit,milling,dispersal,wall-following"


def _row(cells: list[str], widths: list[int]) -> str:
    return "  ".join(
        c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths, strict=True))
    )


def _vec(v: np.ndarray) -> str:
    return " ".join(f"{x:6.3f}" for x in v)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--behaviours", default=DEFAULT, help="comma-separated gallery slugs")
    parser.add_argument("--all", action="store_true", help="every gallery behaviour (23)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--walls", action="store_true", help="also run with swarmsim's Wall")
    args = parser.parse_args()
    chosen = (
        list(gallery()) if args.all else [find_behaviour(s) for s in args.behaviours.split(",")]
    )
    n, steps, seed = DEFAULT_AGENTS, DEFAULT_STEPS, args.seed
    print(
        f"swarmsim {swarmsim_version()} against SwarmAtlas; {n} agents, {steps} steps, seed {seed}"
    )
    print(f"{platform.platform()}, Python {platform.python_version()}, {os.cpu_count()} cores")
    every = gallery()
    refs = simulate_batch([b.genome for b in every], [seed] * len(every), n_agents=n, steps=steps)
    widths = [22, 41, 41, 6, 8, 22, 4, 4]
    head = ["behaviour", "ours (speed ang rv scatter rot)", "swarmsim", "|d|", "seed |d|"]
    head += ["nearest (swarmsim run)", "out", "s"]
    if args.walls:
        widths += [7, 22, 4]
        head += ["|d| wall", "nearest (with Wall)", "out"]
    print(_row(head, widths))
    same = [0, 0]

    def nearest(features: np.ndarray) -> str:
        return every[int(np.argmin(np.linalg.norm(refs.aware - features, axis=1)))].slug

    for b in chosen:
        t0 = time.perf_counter()
        c = compare(b.genome, seed, n_agents=n, steps=steps)
        took = time.perf_counter() - t0
        other = simulate(b.genome, seed + 1, n_agents=n, steps=steps).agnostic
        seed_d = float(np.linalg.norm(c.ours[10:] - other))
        near = nearest(c.swarmsim)
        same[0] += near == b.slug
        cells = [b.slug, _vec(c.ours[10:]), _vec(c.swarmsim[10:]), f"{c.agnostic_distance:.3f}"]
        cells += [f"{seed_d:.3f}", near, str(c.escaped), f"{took:.0f}"]
        if args.walls:
            w = compare(b.genome, seed, n_agents=n, steps=steps, walls=True)
            near_w = nearest(w.swarmsim)
            same[1] += near_w == b.slug
            cells += [f"{w.agnostic_distance:.3f}", near_w, str(w.escaped)]
        print(_row(cells, widths))
    print(f"swarmsim's run is nearest its own behaviour for {same[0]} of {len(chosen)}")
    if args.walls:
        print(f"with swarmsim's Wall added: {same[1]} of {len(chosen)}")


if __name__ == "__main__":
    main()
