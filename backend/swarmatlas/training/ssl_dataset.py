"""The training set of the self-supervised embedding: trajectory tails of random genomes.

Genomes are drawn uniformly from the heterogeneous search domain (velocities {-1.0, ..., 1.0},
eta in the ordered list), a share ``homogeneous`` of them with type B given type A's controller.
The paper's 23 gallery genomes are the test set of ``benchmarks/bench_representations.py``: a
draw equal to one of them is replaced by a fresh draw, so none is ever trained on. Every genome
is simulated with ``n_seeds`` placement seeds (a positive pair of the contrastive objective is
the same genome at two seeds).

Only what the embedding's input reads is kept (:mod:`swarmatlas.render.motion`): the last
:data:`TAIL_FRAMES` frames at stride :data:`~swarmatlas.render.motion.FRAME_STRIDE` (320
ticks, twice the input window, so training can shift the window in time), positions in
hundredths of a world unit as uint16.

A dataset folder holds:

- ``meta.json``: ``{"format": 1, "kind": "swarmatlas-ssl-dataset", "size", "n_seeds", "seed",
  "homogeneous", "n_agents", "steps", "tail_frames", "frame_stride", "done"}`` (``done`` = how
  many genomes are simulated; a build resumes from there);
- ``genomes.npy`` ``(size, 9) float64``, ``seeds.npy`` ``(size, n_seeds) int64``,
  ``types.npy`` ``(size, n_agents) int8`` (written first);
- ``positions.npy`` ``(size, n_seeds, tail_frames, n_agents, 2) uint16`` (block by block).

Under another capability model (``model=``, for retraining ssl-aware for that model): the
genomes are the model's random genomes (``(size, L)``), a share ``homogeneous`` of them with
every type given type 0's controller; nothing is excluded (the gallery is the paper's); runs
are simulated with :func:`~swarmatlas.sim.models.simulate_model_batch` at the model's N; the
meta also records ``"model"`` (resolve.model_ref) and ``"n_types"``. The paper's dataset is
unchanged (no model keys).

No PyTorch needed. Same settings -> same bytes.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, agent_types, random_genomes
from swarmatlas.render.motion import FRAME_STRIDE, WINDOW_FRAMES, window_frames
from swarmatlas.rng import Purpose, derive_rng
from swarmatlas.training.folders import read_meta as read_folder_meta
from swarmatlas.training.folders import write_meta

FORMAT = 1
KIND = "swarmatlas-ssl-dataset"
#: Frames kept per run: twice the input window.
TAIL_FRAMES = 2 * WINDOW_FRAMES
#: Stored positions are world units times this, rounded, as uint16 (world <= 500 -> <= 50,000).
POSITION_SCALE = 100.0
BLOCK = 100  # genomes per simulated block
SEED_BOUND = 2**31


class SslDatasetError(ValueError):
    """A dataset folder that is missing, malformed or was built with other settings."""


@dataclass(frozen=True)
class SslDataset:
    """A loaded dataset (shapes in the module doc)."""

    positions: np.ndarray
    types: np.ndarray
    genomes: np.ndarray
    seeds: np.ndarray
    meta: dict[str, Any]

    def __len__(self) -> int:
        return int(self.positions.shape[0])

    @property
    def model(self) -> CapabilityModel:
        """The capability model the runs were simulated under (none recorded: the paper's)."""
        return resolve_model(self.meta.get("model"))

    def world_positions(self, index: np.ndarray, seed_index: np.ndarray) -> np.ndarray:
        """``(B, tail_frames, N, 2) float32`` world units of runs ``(index[b], seed_index[b])``."""
        raw = self.positions[index, seed_index]
        return (raw.astype(np.float32) / np.float32(POSITION_SCALE)).astype(np.float32)


def _int(name: str, value: object, lo: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < lo:
        raise SslDatasetError(f"{name} must be an integer >= {lo}, got {value!r}")
    return int(value)


def ssl_genomes(
    seed: int, size: int, *, n_seeds: int = 2, homogeneous: float = 0.2
) -> tuple[np.ndarray, np.ndarray]:
    """``size`` training genomes ``(size, 9)`` and their placement seeds ``(size, n_seeds)``.

    Never a gallery genome (see module doc); the seeds of one genome are distinct.
    """
    from swarmatlas.gallery import gallery

    _int("seed", seed, 0)
    _int("size", size, 1)
    _int("n_seeds", n_seeds, 1)
    if not 0.0 <= homogeneous <= 1.0:
        raise SslDatasetError(f"homogeneous must be a share in [0, 1], got {homogeneous!r}")
    rng = derive_rng(seed, Purpose.TRAINING_SSL_DATASET)
    genomes = random_genomes(rng, size)
    same = rng.random(size) < homogeneous
    genomes[same, 4:8] = genomes[same, 0:4]
    test = np.array([b.genome for b in gallery()])
    for i in range(size):
        while np.any(np.all(np.isclose(test, genomes[i]), axis=1)):
            genomes[i] = random_genomes(rng, 1)[0]
    seeds = np.empty((size, n_seeds), dtype=np.int64)
    for i in range(size):
        seeds[i] = rng.choice(SEED_BOUND, size=n_seeds, replace=False)
    return genomes, seeds


def model_genomes(
    seed: int, size: int, model: CapabilityModel, *, n_seeds: int = 2, homogeneous: float = 0.2
) -> tuple[np.ndarray, np.ndarray]:
    """``size`` random genomes ``(size, L)`` of ``model`` and their seeds ``(size, n_seeds)``;
    a share ``homogeneous`` with every type given type 0's controller."""
    _int("seed", seed, 0)
    _int("size", size, 1)
    _int("n_seeds", n_seeds, 1)
    if not 0.0 <= homogeneous <= 1.0:
        raise SslDatasetError(f"homogeneous must be a share in [0, 1], got {homogeneous!r}")
    rng = derive_rng(seed, Purpose.TRAINING_SSL_DATASET)
    genomes = model.random_genomes(rng, size)
    same = rng.random(size) < homogeneous
    block = 2 * model.n_sensor_states
    for t in range(1, model.n_types):
        genomes[same, t * block : (t + 1) * block] = genomes[same, 0:block]
    seeds = np.empty((size, n_seeds), dtype=np.int64)
    for i in range(size):
        seeds[i] = rng.choice(SEED_BOUND, size=n_seeds, replace=False)
    return genomes, seeds


def tail(positions: np.ndarray) -> np.ndarray:
    """The stored tail of one run's ``(T+1, N, 2)`` positions: ``(TAIL_FRAMES, N, 2) uint16``.

    The frames are :func:`~swarmatlas.render.motion.window_frames` with a window of
    :data:`TAIL_FRAMES`; a run too short for that repeats its first kept frame in front.
    """
    idx = window_frames(positions.shape[0], TAIL_FRAMES, FRAME_STRIDE)
    if idx.size < TAIL_FRAMES:
        idx = np.concatenate([np.full(TAIL_FRAMES - idx.size, idx[0]), idx])
    q = np.round(np.asarray(positions, dtype=np.float64)[idx] * POSITION_SCALE)
    return np.clip(q, 0, np.iinfo(np.uint16).max).astype(np.uint16)


def _meta(settings: dict[str, Any], done: int) -> dict[str, Any]:
    return {"format": FORMAT, "kind": KIND, **settings, "done": done}


def _write_meta(folder: Path, meta: dict[str, Any]) -> None:
    write_meta(folder, meta)


def read_meta(folder: str | os.PathLike[str]) -> dict[str, Any]:
    return read_folder_meta(
        folder,
        kind=KIND,
        error=SslDatasetError,
        what="an ssl dataset",
        hint=" (build it with `train ssl-dataset`)",
    )


def build_ssl_dataset(
    out: str | os.PathLike[str],
    *,
    size: int = 8000,
    n_seeds: int = 2,
    seed: int = 0,
    homogeneous: float = 0.2,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    threads: int | None = None,
    on_block: Callable[[int, int], None] | None = None,
    model: CapabilityModel = PAPER_MODEL,
) -> Path:
    """Simulate the dataset into ``out`` (resumes a partial build of the same settings).

    Args:
        on_block: called with (genomes done, size) after each block of :data:`BLOCK` genomes.
        model: the capability model (module doc); another model than the paper's fixes N
            (``n_agents`` must then be left at its default or be the model's N).

    Returns:
        The folder.
    """
    from swarmatlas.capability.resolve import run_agents
    from swarmatlas.sim.simulate import check_run_size

    paper = model.is_paper
    n_agents = run_agents(model, None if n_agents == DEFAULT_AGENTS else n_agents)
    check_run_size(n_agents, steps)
    if paper:
        genomes, seeds = ssl_genomes(seed, size, n_seeds=n_seeds, homogeneous=homogeneous)
    else:
        genomes, seeds = model_genomes(seed, size, model, n_seeds=n_seeds, homogeneous=homogeneous)
    settings: dict[str, Any] = {
        "size": size,
        "n_seeds": n_seeds,
        "seed": seed,
        "homogeneous": homogeneous,
        "n_agents": n_agents,
        "steps": steps,
        "tail_frames": TAIL_FRAMES,
        "frame_stride": FRAME_STRIDE,
    }
    if not paper:
        settings.update({"model": model_ref(model), "n_types": model.n_types})
    folder = Path(out)
    pos_path = folder / "positions.npy"
    shape = (size, n_seeds, TAIL_FRAMES, n_agents, 2)
    if (folder / "meta.json").exists():
        saved = read_meta(folder)
        if {k: saved.get(k) for k in settings} != settings:
            raise SslDatasetError(
                f"{folder} holds a dataset built with other settings ({saved}); "
                "choose another --out or delete it"
            )
        done = int(saved["done"])
        positions = np.lib.format.open_memmap(pos_path, mode="r+")
    else:
        folder.mkdir(parents=True, exist_ok=True)
        np.save(folder / "genomes.npy", genomes)
        np.save(folder / "seeds.npy", seeds)
        if paper:
            types = np.stack([agent_types(g[8], n_agents) for g in genomes])
        else:
            types = np.stack([model.types(g) for g in genomes])
        np.save(folder / "types.npy", types)
        positions = np.lib.format.open_memmap(pos_path, mode="w+", dtype=np.uint16, shape=shape)
        done = 0
        _write_meta(folder, _meta(settings, 0))
    while done < size:
        stop = min(done + BLOCK, size)
        batch = _simulate(
            model, np.repeat(genomes[done:stop], n_seeds, axis=0), seeds[done:stop].reshape(-1),
            n_agents, steps, threads,
        )  # fmt: skip
        assert batch.trajectories is not None
        tails = np.stack([tail(t.positions) for t in batch.trajectories])
        positions[done:stop] = tails.reshape(stop - done, n_seeds, *tails.shape[1:])
        positions.flush()
        done = stop
        _write_meta(folder, _meta(settings, done))
        if on_block is not None:
            on_block(done, size)
    del positions
    return folder


def _simulate(
    model: CapabilityModel,
    genomes: np.ndarray,
    seeds: np.ndarray,
    n_agents: int,
    steps: int,
    threads: int | None,
) -> Any:
    """One block's runs with trajectories (the paper's exactly as before)."""
    if model.is_paper:
        from swarmatlas.sim.simulate import simulate_batch

        return simulate_batch(
            genomes, seeds, n_agents=n_agents, steps=steps, trajectory=True, threads=threads
        )
    from swarmatlas.sim.models import simulate_model_batch

    return simulate_model_batch(
        genomes, seeds, model=model, steps=steps, trajectory=True, threads=threads
    )


def load_ssl_dataset(folder: str | os.PathLike[str]) -> SslDataset:
    """Load a complete dataset folder (raises SslDatasetError if the build did not finish)."""
    meta = read_meta(folder)
    if int(meta["done"]) != int(meta["size"]):
        raise SslDatasetError(
            f"{folder} is incomplete ({meta['done']} of {meta['size']} genomes); "
            "run `swarmatlas train ssl-dataset` again with the same settings to finish it"
        )
    path = Path(folder)
    positions = np.load(path / "positions.npy")
    want = (meta["size"], meta["n_seeds"], meta["tail_frames"], meta["n_agents"], 2)
    if positions.shape != want or positions.dtype != np.uint16:
        raise SslDatasetError(
            f"{path / 'positions.npy'} has shape {positions.shape} {positions.dtype}, "
            f"expected {want} uint16"
        )
    return SslDataset(
        positions=positions,
        types=np.load(path / "types.npy"),
        genomes=np.load(path / "genomes.npy"),
        seeds=np.load(path / "seeds.npy"),
        meta=meta,
    )
