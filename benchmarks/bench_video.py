"""Video encode speed: ms per default GIF, MP4 (H.264) and WebM (VP9) of a 1,200-tick run.

Run: ``python benchmarks/bench_video.py [--repeats 5] [--size 300]`` (needs the ``video``
extra). Medians over the repeats after one untimed warm-up call; the frames (121 + 25 held at
25 fps for the videos) are drawn inside each timed call, as the server does.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from collections.abc import Callable

from swarmatlas.render.gif import render_gif
from swarmatlas.render.video import render_video
from swarmatlas.sim.simulate import simulate

GENOME = [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]


def median_ms(fn: Callable[[], bytes], repeats: int) -> tuple[float, int]:
    size = len(fn())  # warm-up: JIT compile / load from cache
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1000.0 * statistics.median(times), size


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--size", type=int, default=300)
    args = ap.parse_args()
    traj = simulate(GENOME, 0, trajectory=True).trajectory
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, size {args.size}")
    cases: dict[str, Callable[[], bytes]] = {
        "gif": lambda: render_gif(traj, size=args.size),
        "mp4": lambda: render_video(traj, format="mp4", size=args.size),
        "webm": lambda: render_video(traj, format="webm", size=args.size),
    }
    for name, fn in cases.items():
        ms, nbytes = median_ms(fn, args.repeats)
        print(f"{name:5s} {ms:8.1f} ms  {nbytes / 1024:7.1f} KiB")


if __name__ == "__main__":
    main()
