"""Reproduce the search behind docs/beyond-two-types.md: a random archive under a capability
model, k-medoids in its 5 (M + 1) feature space, and the medoids to look at.

    python scripts/explore_models.py --model three-types --samples 3000 --k 16 --seed 0 \
        --out /tmp/explore-three-types

writes ``archive.npz`` (genomes ``(S, L)``, seeds ``(S,)``, features ``(S, 5 (M + 1))``) and
``medoids.json`` (each cluster's medoid: its row of archive.npz, genome, seed, features, cluster
size; a run's seed is ``1,000,000 * --seed + row``), and with ``--look`` each medoid's GIF.
The same arguments give the same bytes. Each medoid is then rendered and looked at by a person;
the picks of the gallery (``swarmatlas/data/gallery-<model>.json``) are medoids, or archive
members of a medoid's cluster, that showed a behaviour the paper's 23 do not have.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.capability import CapabilityModel, get_model
from swarmatlas.clustering.methods import kmedoids_cluster
from swarmatlas.gallery import gallery
from swarmatlas.sim.models import simulate_model


def paper_parts(model: CapabilityModel, rng: np.random.Generator, n: int) -> np.ndarray:
    """``(n, L)`` genomes whose every type runs one of the 46 type controllers of the paper's
    23 behaviours (drawn independently per type), with a split drawn from the model's splits:
    recombining known behaviours is where new mixtures are likeliest."""
    parts = np.array([g for b in gallery() for g in (b.genome[0:4], b.genome[4:8])])
    m = model.n_types
    if model.n_sensor_states != 2 or model.n_split_genes != m - 1:
        raise SystemExit(f"--source paper-parts needs one binary sensor, not {model.name}")
    picks = rng.integers(0, len(parts), size=(n, m))
    splits = np.array(model.splits)[rng.integers(0, len(model.splits), size=n)]
    wheels = parts[picks].reshape(n, 4 * m)
    return np.hstack([wheels, np.stack([model.split_genes(c) for c in splits])])


def structured(features: np.ndarray) -> np.ndarray:
    """``(S,) bool`` the runs whose whole swarm rotates, circles or gathers (most random
    genomes only disperse or sit at the walls, and would take most of the medoids)."""
    whole = features[:, -5:]
    return (np.abs(whole[:, 4]) >= 0.3) | (np.abs(whole[:, 1]) >= 0.15) | (whole[:, 3] <= 0.15)


def nested_score(features: np.ndarray, n_types: int) -> np.ndarray:
    """``(S,)`` how much a run looks like nested rings: every type turning (its smallest
    |angular momentum|, capped at 0.5) times the gaps between the types' sorted scatters,
    over the largest radial variance (a ring's is small). 0 for fewer than 2 types."""
    if n_types < 2:
        return np.zeros(features.shape[0])
    per = features[:, : 5 * n_types].reshape(-1, n_types, 5)
    turning = np.minimum(np.abs(per[:, :, 1]).min(axis=1), 0.5)
    gaps = np.prod(np.diff(np.sort(per[:, :, 3], axis=1), axis=1), axis=1)
    return turning * gaps / (per[:, :, 2].max(axis=1) + 0.05)


def random_archive(
    model_name: str, samples: int, seed: int, source: str = "random"
) -> dict[str, np.ndarray]:
    """``samples`` genomes of the model (uniform, or ``paper-parts``), each run once on its
    own seed."""
    model = get_model(model_name)
    rng = np.random.default_rng(seed)
    if source == "paper-parts":
        genomes = paper_parts(model, rng, samples)
    else:
        genomes = model.random_genomes(rng, samples)
    seeds = np.arange(samples, dtype=np.int64) + seed * 1_000_000
    runs = simulate_model(genomes, seeds, model=model)
    return {"genomes": genomes, "seeds": seeds, "features": runs.features}


def medoids(archive: dict[str, np.ndarray], k: int, seed: int) -> list[dict[str, Any]]:
    """The k-medoids (FasterPAM) medoids of the archive's features, largest cluster first."""
    clustering = kmedoids_cluster(archive["features"], k, seed=seed)
    assert clustering.medoids is not None
    sizes = clustering.sizes()
    rows = []
    for c in range(k):
        i = int(clustering.medoids[c])
        rows.append(
            {
                "cluster": c,
                "size": int(sizes[c]),
                "index": int(archive["index"][i]),
                "seed": int(archive["seeds"][i]),
                "genome": [float(v) for v in archive["genomes"][i]],
                "features": [round(float(v), 6) for v in archive["features"][i]],
            }
        )
    return sorted(rows, key=lambda r: -int(r["size"]))


def finish_gallery(path: Path, gif_dir: Path | None) -> None:
    """Re-simulate every pick of a gallery data file on its seed and store its features (what
    the tests hold it to); with ``gif_dir``, also write each pick's GIF there (the bytes
    ``GET /api/gallery/<model>/<slug>.gif`` serves)."""
    data = json.loads(path.read_text(encoding="utf-8"))
    model = get_model(data["model"])
    rows = data["behaviours"]
    runs = simulate_model([r["genome"] for r in rows], [r["seed"] for r in rows], model=model)
    for i, r in enumerate(rows):
        r["features"] = [float(v) for v in runs.features[i]]
    path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    if gif_dir is None:
        return
    from swarmatlas.api.routes.gallery import behaviour_gif
    from swarmatlas.gallery import model_gallery

    model_gallery.cache_clear()
    gif_dir.mkdir(parents=True, exist_ok=True)
    for b in model_gallery(model.name):
        (gif_dir / f"{b.slug}.gif").write_bytes(behaviour_gif(b))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--finish", type=Path, help="a gallery data file to re-simulate")
    parser.add_argument("--gif-dir", type=Path, help="with --finish: render each pick's GIF")
    parser.add_argument("--model", help="a capability model preset name")
    parser.add_argument("--samples", type=int, default=3000)
    parser.add_argument("--k", type=int, default=16)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--source", choices=("random", "paper-parts"), default="random")
    parser.add_argument(
        "--structured", action="store_true", help="cluster only runs that rotate or gather"
    )
    parser.add_argument(
        "--top", type=int, default=0, help="also write top.json: the N runs of highest nested_score"
    )
    parser.add_argument(
        "--look", action="store_true", help="also write each medoid's GIF (medoid-<cluster>.gif)"
    )
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    if args.finish is not None:
        finish_gallery(args.finish, args.gif_dir)
        return
    if args.model is None or args.out is None:
        parser.error("--model and --out are needed to search (or --finish FILE)")
    args.out.mkdir(parents=True, exist_ok=True)
    archive = random_archive(args.model, args.samples, args.seed, args.source)
    np.savez(
        args.out / "archive.npz",
        genomes=archive["genomes"],
        seeds=archive["seeds"],
        features=archive["features"],
    )
    archive["index"] = np.arange(args.samples)  # each run's row of archive.npz
    if args.structured:
        keep = structured(archive["features"])
        archive = {k: v[keep] for k, v in archive.items()}
        print(f"{int(keep.sum())} of {args.samples} runs rotate or gather")
    rows = medoids(archive, args.k, args.seed)
    (args.out / "medoids.json").write_text(json.dumps(rows, indent=1) + "\n", encoding="utf-8")
    if args.top > 0:
        score = nested_score(archive["features"], get_model(args.model).n_types)
        top = [
            {
                "index": int(archive["index"][i]),
                "seed": int(archive["seeds"][i]),
                "score": round(float(score[i]), 6),
                "genome": [float(v) for v in archive["genomes"][i]],
            }
            for i in np.argsort(-score, kind="stable")[: args.top]
        ]
        (args.out / "top.json").write_text(json.dumps(top, indent=1) + "\n", encoding="utf-8")
    if args.look:
        from swarmatlas.api.routes.gallery import run_gif

        model = get_model(args.model)
        for r in rows:
            gif = run_gif(model, r["genome"], int(r["seed"]))
            (args.out / f"medoid-{r['cluster']}.gif").write_bytes(gif)
    print(f"{args.model}: {args.samples} runs, {args.k} medoids -> {args.out}")


if __name__ == "__main__":
    main()
