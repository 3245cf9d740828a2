"""How well each representation separates the paper's gallery behaviours.

Run: ``python benchmarks/bench_representations.py [--seeds 10] [--resnet-weights FILE]
[--no-resnet] [--no-write]``.

Each of the 23 gallery genomes is simulated with seeds 0..S-1 (1,200 ticks) and embedded with
every representation. Printed per representation:

- **LOO 1-NN**: leave-one-out nearest-neighbour accuracy of recovering the behaviour name from
  the vector (Euclidean; chance = 1/23);
- **triplets**: the share of triplets (anchor, same behaviour with another seed, a different
  behaviour) where the anchor is closer to the same-behaviour run (ties count half).

The gallery genomes are never trained on (the ssl dataset excludes them; the learned embedding
trains on homogeneous controllers only), so these are test figures.

Baselines: ``learned-untrained`` / ``learned-aware-untrained`` and ``ssl-untrained`` /
``ssl-aware-untrained`` = the same networks at their initialisation (needs torch), and, without
ImageNet weights, ``resnet`` with a random init.

Unless ``--no-write``, the figures of the registered representations measured are written into
the package data file ``backend/swarmatlas/data/representation_quality.json`` (other entries
are kept), which ``swarmatlas.representations.quality(name)`` reads.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import shlex
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.gallery import gallery
from swarmatlas.representations import get_representation
from swarmatlas.representations.learned import LearnedRepresentation
from swarmatlas.representations.ssl import SslRepresentation
from swarmatlas.sim.simulate import simulate_batch

QUALITY = (
    Path(__file__).resolve().parents[1] / "backend/swarmatlas/data/representation_quality.json"
)
MEASURED = ("handcrafted", "handcrafted-aware", "learned", "learned-aware", "ssl", "ssl-aware")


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


def untrained(tmp: str) -> list[Any]:
    from swarmatlas.training.model import new_model, save_weights
    from swarmatlas.training.ssl_model import Architecture, new_net, save_ssl_weights

    path = save_weights(os.path.join(tmp, "untrained.npz"), new_model(0))
    ssl_path = save_ssl_weights(
        os.path.join(tmp, "ssl-untrained.npz"),
        [
            (f"{v}.", new_net(Architecture(aware=a), 0))
            for v, a in (("agnostic", False), ("aware", True))
        ],
    )
    return [
        LearnedRepresentation("learned-untrained", 5, False, str(path)),
        LearnedRepresentation("learned-aware-untrained", 15, True, str(path)),
        SslRepresentation("ssl-untrained", 32, False, str(ssl_path)),
        SslRepresentation("ssl-aware-untrained", 32, True, str(ssl_path)),
    ]


def write_quality(
    rows: list[dict[str, Any]], args: argparse.Namespace, runs: int, load: float
) -> None:
    """Merge the measured registered representations into the package's quality file."""
    try:
        doc = json.loads(QUALITY.read_text(encoding="utf-8"))
    except FileNotFoundError:
        doc = {}
    table: dict[str, Any] = dict(doc.get("representations", {}))
    command = "python benchmarks/bench_representations.py " + shlex.join(sys.argv[1:])
    for row in rows:
        table[row["name"]] = {
            "dim": row["dim"],
            "nn1_accuracy": round(row["nn1"], 3),
            "triplet_accuracy": round(row["triplets"], 3),
            "behaviours": len(gallery()),
            "seeds": args.seeds,
            "runs": runs,
            "command": command.strip(),
            "date": datetime.date.today().isoformat(),
            "load_average_1min": round(load, 2),
            **({"note": row["note"]} if row.get("note") else {}),
        }
    doc = {
        "format": 1,
        "benchmark": "benchmarks/bench_representations.py",
        "test_set": "the paper's 23 gallery genomes x seeds 0..S-1, 1,200 ticks, 24 agents; "
        "nn1_accuracy = leave-one-out 1-nearest-neighbour accuracy of the behaviour name "
        "(chance 1/23); triplet_accuracy = share of (same behaviour other seed, other "
        "behaviour) triplets ranked right",
        "representations": dict(sorted(table.items())),
    }
    QUALITY.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    print(f"(figures written to {QUALITY})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--resnet-weights", default=os.environ.get("SWARMATLAS_RESNET_WEIGHTS"))
    parser.add_argument("--no-resnet", action="store_true")
    parser.add_argument("--no-write", action="store_true", help="do not update the quality file")
    args = parser.parse_args()
    behaviours = gallery()
    genomes = np.array([b.genome for b in behaviours for _ in range(args.seeds)])
    seeds = np.array([s for _ in behaviours for s in range(args.seeds)])
    labels = np.repeat(np.arange(len(behaviours)), args.seeds)
    batch = simulate_batch(genomes, seeds, trajectory=True)
    tmp = tempfile.mkdtemp()
    reps: list = [get_representation(n) for n in MEASURED]
    try:
        reps += untrained(tmp)
    except ImportError:
        print("(torch not installed: no untrained baselines)")
    resnet_note = ""
    if not args.no_resnet:
        from swarmatlas.representations.resnet import resnet, resnet_aware, write_random_state_dict

        weights = args.resnet_weights
        if not weights:
            weights = write_random_state_dict(os.path.join(tmp, "r18.pth"))
            resnet_note = "random init: no ImageNet weights here"
        reps += [resnet(weights), resnet_aware(weights)]
    print(f"{len(behaviours)} behaviours x {args.seeds} seeds = {len(labels)} runs, 1,200 ticks")
    load = os.getloadavg()[0]
    print(f"load average (1 min): {load:.2f}")
    print("| representation | dim | LOO 1-NN accuracy | triplets ranked correctly |")
    print("|---|---|---|---|")
    rows = []
    for rep in reps:
        v = rep.embed(batch)
        d = np.sqrt(((v[:, None, :] - v[None, :, :]) ** 2).sum(-1))
        note = resnet_note if rep.name.startswith("resnet") else ""
        row = {
            "name": rep.name,
            "dim": rep.dim,
            "nn1": loo_accuracy(d, labels),
            "triplets": triplet_share(d, labels),
            "note": note,
        }
        label = rep.name + (f" ({note})" if note else "")
        print(f"| {label} | {rep.dim} | {row['nn1']:.3f} | {row['triplets']:.3f} |", flush=True)
        if "untrained" not in rep.name:
            rows.append(row)
    if not args.no_write:
        write_quality(rows, args, len(labels), load)


if __name__ == "__main__":
    main()
