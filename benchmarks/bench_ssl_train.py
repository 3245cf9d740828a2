"""Training cost of the ssl embeddings: dataset build rate and seconds per training step.

Run: ``python benchmarks/bench_ssl_train.py [--genomes 300] [--steps 20]`` (needs torch).

Builds a small ssl dataset (1,200-tick runs, two seeds per genome) and times it, trains each
network for a few steps of the shipped batch size, and extrapolates both to the shipped recipe
(read from the card ``data/ssl_embedding.json``, whose recorded times are printed as well).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

from swarmatlas.representations.ssl import shipped_card
from swarmatlas.training.contrastive import SslConfig, train_ssl
from swarmatlas.training.ssl_dataset import build_ssl_dataset, load_ssl_dataset
from swarmatlas.training.ssl_model import Architecture


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--genomes", type=int, default=300)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    card = shipped_card()
    recipe = card["training"]
    print(f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.2f} at start")
    folder = os.path.join(tempfile.mkdtemp(), "ds")
    build_ssl_dataset(folder, size=2, seed=1, steps=50, threads=args.threads)  # compile first
    t0 = time.perf_counter()
    ds = load_ssl_dataset(
        build_ssl_dataset(os.path.join(folder, "b"), size=args.genomes, threads=args.threads)
    )
    build = time.perf_counter() - t0
    runs = args.genomes * 2
    full_runs = card["dataset"]["runs"]
    print(
        f"dataset: {runs} runs in {build:.1f} s ({1000 * build / runs:.2f} ms a run); "
        f"the recipe's {full_runs} runs -> about {build / runs * full_runs:.0f} s"
    )
    total = build / runs * full_runs
    for name, aware in (("agnostic", False), ("aware", True)):
        arch = Architecture(aware=aware)
        steps = int(recipe["steps"][name])
        cfg = SslConfig(steps=args.steps, batch_size=recipe["batch_size"], threads=args.threads)
        train_ssl(ds, arch, config=SslConfig(steps=1, batch_size=8, threads=args.threads))
        _, hist = train_ssl(ds, arch, config=cfg)
        per = hist.seconds / args.steps
        total += per * steps
        print(
            f"{name:<8} network: {per:.3f} s a step of {recipe['batch_size']} pairs; "
            f"the recipe's {steps} steps -> about {per * steps:.0f} s"
        )
    print(
        f"whole recipe extrapolated: about {total / 60:.1f} min (load now {os.getloadavg()[0]:.2f})"
    )
    recorded = card.get("seconds_total_with_dataset")
    print(
        f"recorded on the card: dataset {card['dataset'].get('build', {}).get('seconds')} s, "
        f"training {card['seconds_training']} s, total {recorded} s, load "
        f"{card['load_average_1min']}"
    )


if __name__ == "__main__":
    main()
