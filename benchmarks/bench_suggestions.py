"""Label suggestions: accuracy on the paper's 23 behaviours and the cost per shown swarm.

Each gallery genome is simulated with seeds 0-4, and those 115 runs are saved as discoveries
labelled with the behaviour's name; then seeds 5-9 of each are asked for suggestions. Printed:
top-1 and top-3 accuracy (goal with handcrafted-aware: >= 0.85 and >= 0.95), the mean
confidence of the top suggestion against its hit rate, and the cost per shown swarm of the
suggestions alone (given the vectors) and with the vector computed too (a simulation).

    python benchmarks/bench_suggestions.py [--representation handcrafted-aware ...]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument(
        "--representation",
        action="append",
        default=None,
        help="repeatable; default handcrafted-aware and handcrafted",
    )
    args = parser.parse_args()

    from swarmatlas.gallery import gallery
    from swarmatlas.learning import Scale, fit_label_model
    from swarmatlas.workers.serial import SerialPool

    pool = SerialPool(threads=1)
    items = gallery()
    genomes = np.array([b.genome for b in items], dtype=np.float64)
    names = [b.name for b in items]

    def runs(seeds: range, rep: str) -> tuple[np.ndarray, list[str]]:
        g = np.repeat(genomes, len(seeds), axis=0)
        s = np.tile(np.array(list(seeds), dtype=np.int64), len(items))
        return pool.evaluate(g, s, rep), [n for n in names for _ in seeds]

    print(f"load average {os.getloadavg()[0]:.1f}; 1 numba thread")
    for rep in args.representation or ["handcrafted-aware", "handcrafted"]:
        saved, saved_labels = runs(range(5), rep)
        asked, truth = runs(range(5, 10), rep)
        # the server's standardisation: the gallery's seeds 0-4 (here the same runs as saved)
        model = fit_label_model(saved, saved_labels, scale=Scale.of(saved))
        suggestions = model.suggest(asked)
        top1 = np.mean([row[0][0] == t for row, t in zip(suggestions, truth, strict=True)])
        top3 = np.mean(
            [t in [lab for lab, _ in row] for row, t in zip(suggestions, truth, strict=True)]
        )
        confidence = np.mean([row[0][1] for row in suggestions])
        reps = 200
        t0 = time.perf_counter()
        for _ in range(reps):
            model.suggest(asked[:8])  # one Swarm Chemistry generation's tiles
        per_tile = (time.perf_counter() - t0) / (reps * 8)
        t0 = time.perf_counter()
        pool.evaluate(genomes[:8], np.arange(8, dtype=np.int64), rep)
        simulate = (time.perf_counter() - t0) / 8
        print(
            f"{rep}: top-1 {top1:.3f}, top-3 {top3:.3f} ({len(truth)} asked, "
            f"{len(saved_labels)} saved); mean top confidence {confidence:.3f}; "
            f"cost per shown swarm {1e3 * per_tile:.3f} ms (suggestions) + "
            f"{1e3 * simulate:.2f} ms (its vector: a simulation of 24 x 1200)"
        )


if __name__ == "__main__":
    main()
