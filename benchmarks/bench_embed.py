"""Embedding speed: ms to embed 100 captures with the learned networks (NumPy) and ResNet18.

Run: ``python benchmarks/bench_embed.py [--repeats 20] [--resnet-weights FILE]``. The captures
come from 100 random 1,200-tick simulations; capture time is excluded (see bench_render.py),
except for the ssl embeddings, whose input-making from the 100 trajectories (the time-sliced
density captures) is timed on its own line.
Without ``--resnet-weights`` (or ``$SWARMATLAS_RESNET_WEIGHTS``) ResNet18 is timed with a
randomly initialised network of the same architecture (same cost). Medians after a warm-up.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time
from collections.abc import Callable

import numpy as np

from swarmatlas.genome import random_genomes
from swarmatlas.render.capture import capture_both
from swarmatlas.render.motion import motion_captures
from swarmatlas.representations.learned import learned, learned_aware
from swarmatlas.representations.ssl import ssl, ssl_aware
from swarmatlas.sim.simulate import simulate_batch


def median_ms(fn: Callable[[], object], repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1000.0 * statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--resnet-weights", default=os.environ.get("SWARMATLAS_RESNET_WEIGHTS"))
    parser.add_argument("--no-resnet", action="store_true")
    args = parser.parse_args()
    batch = simulate_batch(
        random_genomes(np.random.default_rng(0), 100), np.arange(100), trajectory=True
    )
    assert batch.trajectories is not None
    pairs = [capture_both(t) for t in batch.trajectories]
    grey = np.stack([g for g, _ in pairs])
    colour = np.stack([c for _, c in pairs])
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"load {os.getloadavg()[0]:.2f}"
    )
    agn, aware = learned(), learned_aware()
    ms_agn = median_ms(lambda: agn.embed_images(grey), args.repeats)
    ms_aware = median_ms(lambda: aware.embed_images(colour), args.repeats)
    print(f"learned       (NumPy/numba) 100 captures: {ms_agn:8.2f} ms")
    print(f"learned-aware (NumPy/numba) 100 captures: {ms_aware:8.2f} ms (3 images per capture)")
    trajs = list(batch.trajectories)
    for rep in (ssl(), ssl_aware()):
        inputs = motion_captures(trajs, aware=rep.type_aware)
        ms_in = median_ms(lambda r=rep: motion_captures(trajs, aware=r.type_aware), args.repeats)
        ms_net = median_ms(lambda r=rep, x=inputs: r.embed_inputs(x), args.repeats)
        print(
            f"{rep.name:<13} (NumPy)       100 inputs:   {ms_net:8.2f} ms "
            f"(inputs {tuple(inputs.shape[1:])}; making them from 100 trajectories: "
            f"{ms_in:.2f} ms)"
        )
    if args.no_resnet:
        return
    from swarmatlas.representations.resnet import resnet, resnet_aware, write_random_state_dict

    weights = args.resnet_weights
    note = "ImageNet weights"
    if not weights:
        weights = write_random_state_dict(os.path.join(tempfile.mkdtemp(), "r18.pth"))
        note = "random init, same cost"
    import torch

    rn, rna = resnet(weights), resnet_aware(weights)
    reps = max(3, args.repeats // 5)
    print(
        f"resnet        (torch {torch.__version__}, {torch.get_num_threads()} threads, {note}) "
        f"100 captures: {median_ms(lambda: rn.embed_images(grey), reps):8.1f} ms"
    )
    print(
        f"resnet-aware  100 captures: {median_ms(lambda: rna.embed_images(colour), reps):8.1f} ms"
    )


if __name__ == "__main__":
    main()
