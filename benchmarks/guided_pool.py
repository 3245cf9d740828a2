"""The explored pool and the simulated people of ``bench_guided_offline.py`` (no server).

The pool is what a Guided session explores in the background: random genomes from the discrete
domain, each simulated once at the paper's size with seed = its row, kept as the views a method
or a person may look at: ``aware`` (the 15 hand-crafted type-aware features), ``ssl`` (the
32-number ``ssl-aware`` embedding) and ``look`` (a final-frame appearance descriptor no
representation of SwarmAtlas computes). It is cached in an ``.npz`` so a sweep of settings
simulates once.

People (each knows the 23 gallery behaviours, simulated over seeds 0-19 in its own view; only
the benchmark builds them, never the method):

- ``ours``: ``bench_discovery.SimulatedPerson`` (every hand-crafted feature within 3 seed
  spreads of a behaviour's centre);
- ``ssl``: judges in the ``ssl-aware`` embedding: the nearest behaviour centre whose distance is
  within the 90th percentile of that behaviour's own seeds' distances;
- ``look``: judges the last frame on screen (how far each type spreads, how far apart the types
  sit, how fast each moves over the last 20 ticks): every number within 3 seed spreads.

Each marks what it cannot name "Random" one time in four (its own repeatable boredom).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))

KNOWN_SEEDS = range(20)
CHUNK = 500


def appearance(positions: np.ndarray, types: np.ndarray) -> np.ndarray:
    """Final-frame look of B runs: ``(B, 10)``.

    Args:
        positions: ``(B, T, N, 2)`` the last T >= 21 frames of every run.
        types: ``(B, N)`` 0 = type A, 1 = type B.

    Per type: the 25th/50th/90th percentile of the agents' distances to their type's centre,
    and the mean displacement over the last 20 ticks; then the distance between the types'
    centres and the whole swarm's median distance to its centre (world units).
    """
    last = positions[:, -1]
    out = []
    for b in range(last.shape[0]):
        row = []
        for t in (0, 1):
            sel = types[b] == t
            pts = last[b, sel]
            r = np.linalg.norm(pts - pts.mean(axis=0), axis=1)
            row += list(np.percentile(r, [25, 50, 90]))
            row.append(
                float(np.linalg.norm(positions[b, -1, sel] - positions[b, -21, sel], axis=1).mean())
            )
        ca, cb = last[b, types[b] == 0].mean(axis=0), last[b, types[b] == 1].mean(axis=0)
        row.append(float(np.linalg.norm(ca - cb)))
        row.append(float(np.median(np.linalg.norm(last[b] - last[b].mean(axis=0), axis=1))))
        out.append(row)
    return np.asarray(out, dtype=np.float64)


def views(genomes: np.ndarray, seeds: np.ndarray) -> dict[str, np.ndarray]:
    """Simulate and embed: ``aware (B, 15)``, ``ssl (B, 32)``, ``look (B, 10)``."""
    from swarmatlas.representations import get_representation
    from swarmatlas.sim.simulate import simulate_batch

    ssl = get_representation("ssl-aware")
    parts: dict[str, list[np.ndarray]] = {"aware": [], "ssl": [], "look": []}
    for a in range(0, len(genomes), CHUNK):
        batch = simulate_batch(genomes[a : a + CHUNK], seeds[a : a + CHUNK], trajectory=True)
        assert batch.trajectories is not None
        pos = np.stack([t.positions[-21:] for t in batch.trajectories]).astype(np.float64)
        parts["aware"].append(batch.aware)
        parts["ssl"].append(ssl.embed(batch))
        parts["look"].append(appearance(pos, batch.types))
    return {k: np.concatenate(v) for k, v in parts.items()}


def pool(size: int, cache: Path) -> dict[str, np.ndarray]:
    """The explored pool of ``size`` random genomes (pool seed 0), cached in ``cache``."""
    from swarmatlas.genome import random_genomes

    path = cache / f"guided-pool-{size}.npz"
    if path.exists():
        with np.load(path) as data:
            return {k: data[k] for k in data.files}
    genomes = random_genomes(np.random.default_rng([0, 1808]), size)
    seeds = np.arange(size, dtype=np.int64)
    out = {"genomes": genomes, "seeds": seeds, **views(genomes, seeds)}
    cache.mkdir(parents=True, exist_ok=True)
    np.savez(path, **out)
    return out


def gallery_views(cache: Path) -> dict[str, np.ndarray]:
    """The gallery's 23 behaviours over seeds 0-19 in every view: ``(23, 20, d)`` each."""
    from swarmatlas.gallery import gallery

    path = cache / "guided-gallery.npz"
    if path.exists():
        with np.load(path) as data:
            return {k: data[k] for k in data.files}
    items = gallery()
    g = np.repeat(np.array([b.genome for b in items]), len(KNOWN_SEEDS), axis=0)
    s = np.tile(np.array(list(KNOWN_SEEDS), dtype=np.int64), len(items))
    out = {k: v.reshape(len(items), len(KNOWN_SEEDS), -1) for k, v in views(g, s).items()}
    cache.mkdir(parents=True, exist_ok=True)
    np.savez(path, **out)
    return out


@dataclass
class Person:
    """A frozen judge: ``name(row) -> behaviour or None`` on the pool's rows; ``bored()``."""

    label: str
    names: list[str]
    codes: np.ndarray  # (P,) behaviour index of each pool row, -1 when it names none

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(0)

    def reset(self, seed: int) -> None:
        self.rng = np.random.default_rng([seed, 4242])

    def name(self, row: int) -> str | None:
        c = int(self.codes[row])
        return None if c < 0 else self.names[c]

    def bored(self) -> bool:
        return bool(self.rng.random() < 0.25)


def _box_codes(vectors: np.ndarray, known: np.ndarray, z_max: float) -> np.ndarray:
    """SimulatedPerson's rule in any view: every number within ``z_max`` seed spreads."""
    centre = known.mean(axis=1)
    floor = 0.05 * known.reshape(-1, known.shape[-1]).std(axis=0) + 1e-9
    spread = np.maximum(known.std(axis=1), floor)
    z = np.abs(vectors[:, None, :] - centre[None]) / spread[None]  # (P, 23, d)
    inside = z.max(axis=2) <= z_max
    score = np.where(inside, z.mean(axis=2), np.inf)
    return np.where(inside.any(axis=1), score.argmin(axis=1), -1)


def _radius_codes(vectors: np.ndarray, known: np.ndarray, factor: float) -> np.ndarray:
    """Nearest centre within ``factor`` x the 90th percentile of its own seeds' distances."""
    centre = known.mean(axis=1)
    own = np.linalg.norm(known - centre[:, None], axis=2)
    radius = factor * np.percentile(own, 90, axis=1)
    d = np.linalg.norm(vectors[:, None, :] - centre[None], axis=2) / radius[None]
    return np.where(d.min(axis=1) <= 1.0, d.argmin(axis=1), -1)


def people(p: dict[str, np.ndarray], cache: Path) -> list[Person]:
    """Our person and the two others, each labelling every pool row once up front."""
    from bench_discovery import SimulatedPerson
    from swarmatlas.gallery import gallery

    names = [b.name for b in gallery()]
    ours = SimulatedPerson(0)
    codes = np.full(len(p["aware"]), -1)
    for i, v in enumerate(p["aware"]):
        n = ours.name(v)
        codes[i] = -1 if n is None else ours.names.index(n)
    known = gallery_views(cache)
    return [
        Person("ours", names, codes),
        Person("ssl", names, _radius_codes(p["ssl"], known["ssl"], 1.0)),
        Person("look", names, _box_codes(p["look"], known["look"], 3.0)),
    ]
