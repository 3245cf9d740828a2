"""The training set of the learned embedding: grey captures of random homogeneous controllers.

Spec §9.3: about 10,000 simulated controllers where both types run the same controller (so the
swarm is homogeneous), each reduced to its 50 x 50 grey "timeless" capture. Controller genes are
drawn uniformly from the discrete velocity domain, eta uniformly from its domain (it does not
change a homogeneous swarm's motion), the placement seed from the same generator.

A dataset folder holds:

- ``meta.json``: ``{"format": 1, "kind": "swarmatlas-embedding-dataset", "size", "seed",
  "n_agents", "steps", "done"}`` (``done`` = how many captures are written; the build resumes
  from there);
- ``genomes.npy`` ``(size, 9) float64``, ``seeds.npy`` ``(size,) int64`` (written first);
- ``grey.npy`` ``(size, 50, 50) uint8`` (filled block by block).

No PyTorch needed. Same (size, seed, n_agents, steps) -> same bytes.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, ETA_DOMAIN, VELOCITY_DOMAIN
from swarmatlas.rng import Purpose, derive_rng
from swarmatlas.training.folders import read_meta as read_folder_meta
from swarmatlas.training.folders import write_meta

FORMAT = 1
KIND = "swarmatlas-embedding-dataset"
BLOCK = 200
IMAGE = 50
SEED_BOUND = 2**31


class DatasetError(ValueError):
    """A dataset folder that is missing, malformed or was built with other settings."""


@dataclass(frozen=True)
class EmbeddingDataset:
    """A loaded dataset: ``grey (N, 50, 50) uint8``, ``genomes (N, 9)``, ``seeds (N,)``."""

    grey: np.ndarray
    genomes: np.ndarray
    seeds: np.ndarray
    meta: dict[str, Any]

    def __len__(self) -> int:
        return int(self.grey.shape[0])


def homogeneous_genomes(seed: int, size: int) -> tuple[np.ndarray, np.ndarray]:
    """``size`` homogeneous genomes ``(size, 9)`` (type B = type A) and seeds ``(size,) int64``."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise DatasetError(f"seed must be an integer >= 0, got {seed!r}")
    if isinstance(size, bool) or not isinstance(size, int) or size < 1:
        raise DatasetError(f"size must be an integer >= 1, got {size!r}")
    rng = derive_rng(seed, Purpose.TRAINING_DATASET)
    controllers = VELOCITY_DOMAIN[rng.integers(0, VELOCITY_DOMAIN.size, size=(size, 4))]
    eta = ETA_DOMAIN[rng.integers(0, ETA_DOMAIN.size, size=size)]
    genomes = np.concatenate([controllers, controllers, eta[:, None]], axis=1)
    seeds = rng.integers(0, SEED_BOUND, size=size, dtype=np.int64)
    return genomes, seeds


def _meta(size: int, seed: int, n_agents: int, steps: int, done: int) -> dict[str, Any]:
    return {
        "format": FORMAT,
        "kind": KIND,
        "size": size,
        "seed": seed,
        "n_agents": n_agents,
        "steps": steps,
        "done": done,
    }


def _write_meta(folder: Path, meta: dict[str, Any]) -> None:
    write_meta(folder, meta)


def read_meta(folder: str | os.PathLike[str]) -> dict[str, Any]:
    return read_folder_meta(folder, kind=KIND, error=DatasetError, what="an embedding dataset")


def build_dataset(
    out: str | os.PathLike[str],
    *,
    size: int = 10_000,
    seed: int = 0,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    threads: int | None = None,
    on_block: Callable[[int, int], None] | None = None,
) -> Path:
    """Simulate and capture the dataset into ``out`` (resumes a partial build of the same settings).

    Args:
        on_block: called with (done, size) after each block of :data:`BLOCK` captures.

    Returns:
        The folder.
    """
    from swarmatlas.render.capture import capture_grey
    from swarmatlas.sim.simulate import check_run_size, simulate_batch

    check_run_size(n_agents, steps)
    genomes, seeds = homogeneous_genomes(seed, size)
    folder = Path(out)
    wanted = _meta(size, seed, n_agents, steps, 0)
    grey_path = folder / "grey.npy"
    if (folder / "meta.json").exists():
        saved = read_meta(folder)
        same = {k: v for k, v in saved.items() if k != "done"} == {
            k: v for k, v in wanted.items() if k != "done"
        }
        if not same:
            raise DatasetError(
                f"{folder} holds a dataset built with other settings ({saved}); "
                "choose another --out or delete it"
            )
        done = int(saved["done"])
        grey = np.lib.format.open_memmap(grey_path, mode="r+")
    else:
        folder.mkdir(parents=True, exist_ok=True)
        np.save(folder / "genomes.npy", genomes)
        np.save(folder / "seeds.npy", seeds)
        grey = np.lib.format.open_memmap(
            grey_path, mode="w+", dtype=np.uint8, shape=(size, IMAGE, IMAGE)
        )
        done = 0
        _write_meta(folder, wanted)
    while done < size:
        sl = slice(done, min(done + BLOCK, size))
        batch = simulate_batch(
            genomes[sl], seeds[sl], n_agents=n_agents, steps=steps, trajectory=True, threads=threads
        )
        assert batch.trajectories is not None
        grey[sl] = np.stack([capture_grey(t) for t in batch.trajectories])
        grey.flush()
        done = sl.stop
        _write_meta(folder, _meta(size, seed, n_agents, steps, done))
        if on_block is not None:
            on_block(done, size)
    del grey
    return folder


def load_dataset(folder: str | os.PathLike[str]) -> EmbeddingDataset:
    """Load a complete dataset folder (raises DatasetError if the build did not finish)."""
    meta = read_meta(folder)
    if int(meta["done"]) != int(meta["size"]):
        raise DatasetError(
            f"{folder} is incomplete ({meta['done']} of {meta['size']} captures); "
            "run `swarmatlas train dataset` again with the same settings to finish it"
        )
    path = Path(folder)
    grey = np.load(path / "grey.npy")
    genomes = np.load(path / "genomes.npy")
    seeds = np.load(path / "seeds.npy")
    if grey.shape != (meta["size"], IMAGE, IMAGE) or grey.dtype != np.uint8:
        raise DatasetError(f"{path / 'grey.npy'} has shape {grey.shape} {grey.dtype}")
    return EmbeddingDataset(grey=grey, genomes=genomes, seeds=seeds, meta=meta)
