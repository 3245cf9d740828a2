"""How well each representation separates the paper's gallery behaviours.

Run: ``python benchmarks/bench_representations.py [--seeds 10] [--resnet-weights FILE]``.

Each of the 23 gallery genomes is simulated with seeds 0..S-1 (1,200 ticks) and embedded with
every representation. Printed per representation:

- **LOO 1-NN**: leave-one-out nearest-neighbour accuracy of recovering the behaviour name from
  the vector (Euclidean; chance = 1/23);
- **triplets**: the share of triplets (anchor, same behaviour with another seed, a different
  behaviour) where the anchor is closer to the same-behaviour run (ties count half).

Baselines: ``learned-untrained`` / ``learned-aware-untrained`` = the same network at its
initialisation (needs torch), and, without ImageNet weights, ``resnet`` with a random init.
"""

from __future__ import annotations

import argparse
import os
import tempfile

import numpy as np

from swarmatlas.gallery import gallery
from swarmatlas.representations import get_representation
from swarmatlas.representations.learned import LearnedRepresentation
from swarmatlas.sim.simulate import simulate_batch


def loo_accuracy(d: np.ndarray, labels: np.ndarray) -> float:
    d = d.copy()
    np.fill_diagonal(d, np.inf)
    return float(np.mean(labels[np.argmin(d, axis=1)] == labels))


def triplet_share(d: np.ndarray, labels: np.ndarray) -> float:
    good = 0.0
    total = 0
    idx = np.arange(len(labels))
    for a in idx:
        pos = d[a, (labels == labels[a]) & (idx != a)]
        neg = np.sort(d[a, labels != labels[a]])
        lo = np.searchsorted(neg, pos, side="left")
        hi = np.searchsorted(neg, pos, side="right")
        good += float(np.sum(neg.size - hi) + 0.5 * np.sum(hi - lo))
        total += pos.size * neg.size
    return good / total


def untrained(tmp: str) -> list[LearnedRepresentation]:
    from swarmatlas.training.model import new_model, save_weights

    path = save_weights(os.path.join(tmp, "untrained.npz"), new_model(0))
    return [
        LearnedRepresentation("learned-untrained", 5, False, str(path)),
        LearnedRepresentation("learned-aware-untrained", 15, True, str(path)),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--resnet-weights", default=os.environ.get("SWARMATLAS_RESNET_WEIGHTS"))
    parser.add_argument("--no-resnet", action="store_true")
    args = parser.parse_args()
    behaviours = gallery()
    genomes = np.array([b.genome for b in behaviours for _ in range(args.seeds)])
    seeds = np.array([s for _ in behaviours for s in range(args.seeds)])
    labels = np.repeat(np.arange(len(behaviours)), args.seeds)
    batch = simulate_batch(genomes, seeds, trajectory=True)
    tmp = tempfile.mkdtemp()
    reps: list = [
        get_representation(n)
        for n in ("handcrafted", "handcrafted-aware", "learned", "learned-aware")
    ]
    try:
        reps += untrained(tmp)
    except ImportError:
        print("(torch not installed: no untrained baseline)")
    if not args.no_resnet:
        from swarmatlas.representations.resnet import resnet, resnet_aware, write_random_state_dict

        weights = args.resnet_weights
        suffix = ""
        if not weights:
            weights = write_random_state_dict(os.path.join(tmp, "r18.pth"))
            suffix = " (random init: no ImageNet weights here)"
        reps += [resnet(weights), resnet_aware(weights)]
    print(f"{len(behaviours)} behaviours x {args.seeds} seeds = {len(labels)} runs, 1,200 ticks")
    print("| representation | dim | LOO 1-NN accuracy | triplets ranked correctly |")
    print("|---|---|---|---|")
    for rep in reps:
        v = rep.embed(batch)
        d = np.sqrt(((v[:, None, :] - v[None, :, :]) ** 2).sum(-1))
        name = rep.name + (suffix if rep.name.startswith("resnet") and not args.no_resnet else "")
        print(
            f"| {name} | {rep.dim} | {loo_accuracy(d, labels):.3f} | "
            f"{triplet_share(d, labels):.3f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
