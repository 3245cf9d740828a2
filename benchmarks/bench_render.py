"""Render speed: ms per default GIF / PNG of a 1,200-tick run, and 50 x 50 captures per second.

Run: ``python benchmarks/bench_render.py [--repeats 20]``. Timings are medians over the repeats
after one untimed warm-up call (so first-call JIT compilation is excluded).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from collections.abc import Callable
from functools import partial

import numpy as np

from swarmatlas.genome import random_genomes
from swarmatlas.render.capture import capture_both, capture_colour, capture_grey
from swarmatlas.render.gif import render_frames, render_gif, render_png
from swarmatlas.sim.simulate import Trajectory, simulate

GENOMES = {
    "cyclic": [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5],
    "paper-fig": [0.3, -0.6, 0.5, 0.5, 0.3, 0.4, 0.8, 0.8, 8 / 24],
    "random-1": list(random_genomes(np.random.default_rng(1), 1)[0]),
    "random-2": list(random_genomes(np.random.default_rng(2), 1)[0]),
}


def median_ms(fn: Callable[[], object], repeats: int) -> float:
    fn()  # warm-up: JIT compile / load from cache
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1000.0 * statistics.median(times)


def run(genome: list[float]) -> Trajectory:
    traj = simulate(genome, 0, steps=1200, trajectory=True).trajectory
    assert traj is not None
    return traj


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    n = max(10, args.repeats)
    print(f"# {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(f"# default GIF: 300 px, frame every 10 ticks (121 frames), trail 100; median of {n}")
    print(f"{'genome':<10} {'gif ms':>8} {'draw ms':>8} {'gif KB':>8} {'png ms':>7} {'png KB':>7}")
    for name, genome in GENOMES.items():
        traj = run(genome)
        gif_ms = median_ms(partial(render_gif, traj), n)
        draw_ms = median_ms(partial(render_frames, traj), n)
        png_ms = median_ms(partial(render_png, traj), n)
        gif_kb = len(render_gif(traj)) / 1024
        png_kb = len(render_png(traj)) / 1024
        print(f"{name:<10} {gif_ms:8.1f} {draw_ms:8.1f} {gif_kb:8.1f} {png_ms:7.2f} {png_kb:7.1f}")

    traj = run(GENOMES["random-1"])
    print(f"# captures of a 1,200-tick run (last 159 frames), median of {5 * n}")
    for label, fn in [
        ("capture_grey", capture_grey),
        ("capture_colour", capture_colour),
        ("capture_both", capture_both),
    ]:
        ms = median_ms(partial(fn, traj), 5 * n)
        print(f"{label:<15} {ms:6.2f} ms  {1000.0 / ms:7.0f} captures/s")


if __name__ == "__main__":
    main()
