"""Pure, top-level task functions a worker process runs (picklable by reference, no state).

Every task takes plain arrays, ints and strings and returns arrays or small dicts; the
representation travels by *name*, with the weights files it is built from (a
:class:`~swarmatlas.representations.weights.WeightFiles` value), and is looked up in the
worker's own registry by both: a worker never reads its environment for them.
"""

from __future__ import annotations

import os
import threading
import time
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, GenomeError
from swarmatlas.representations.base import Representation, check_vectors, needs_trajectory
from swarmatlas.representations.registry import get_representation
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel


def is_paper(model: CapabilityModel) -> bool:
    """``model.is_paper``, at once for the paper's own value (the property costs ~50 us)."""
    return model is PAPER_MODEL or model.is_paper


def _resolve(
    representation: str | Representation,
    weights: WeightFiles,
    model: CapabilityModel = PAPER_MODEL,
) -> Representation:
    if isinstance(representation, str):
        if is_paper(model):
            return get_representation(representation, weights)
        return get_representation(representation, weights, model=model)  # sized for its M
    return representation


def evaluate(
    genomes: np.ndarray,
    seeds: np.ndarray,
    representation: str | Representation,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    *,
    threads: int | None = None,
    weights: WeightFiles = DEFAULT_WEIGHTS,
    model: CapabilityModel = PAPER_MODEL,
) -> np.ndarray:
    """Simulate B (genome, seed) pairs and embed them: ``(B, L), (B,) -> (B, D) float64``.

    Args:
        representation: a registered name (what crosses process boundaries) or an object.
        n_agents: N; for a model other than the paper's, its own N (``n_agents`` is then
            ignored unless it is None or that N, see ``capability.resolve.run_agents``; the
            pools pass the model's N).
        threads: numba threads for the batch (None = the process's setting; workers use 1).
        weights: the files a named representation is built from (the caller's settings).
        model: the capability model the genomes ``(B, L = model.genome_length)`` belong to;
            the paper's runs exactly as before (``simulate_batch``).
    """
    rep = _resolve(representation, weights, model)
    g = np.asarray(genomes, dtype=np.float64)
    if g.ndim != 2:
        raise GenomeError(f"genomes must have shape (B, {model.genome_length}), got {g.shape}")
    if g.shape[0] == 0:
        return np.zeros((0, rep.dim))
    if is_paper(model):
        from swarmatlas.sim.simulate import simulate_batch

        batch = simulate_batch(
            g,
            np.asarray(seeds, dtype=np.int64),
            n_agents=n_agents,
            steps=steps,
            trajectory=needs_trajectory(rep),
            threads=threads,
        )
    else:
        from swarmatlas.sim.models import simulate_model_batch

        batch = simulate_model_batch(
            g,
            np.asarray(seeds, dtype=np.int64),
            model=model,
            steps=steps,
            trajectory=needs_trajectory(rep),
            threads=threads,
        )
    return check_vectors(rep, rep.embed(batch), g.shape[0])


def render(
    genome: np.ndarray,
    seed: int,
    n_agents: int | None = None,
    steps: int = DEFAULT_STEPS,
    gif_path: str | None = None,
    png_path: str | None = None,
    *,
    size: int = 300,
    frame_every: int = 10,
    theme: Literal["light", "dark"] = "light",
    model: CapabilityModel | None = None,
) -> dict[str, Any]:
    """Simulate one (genome, seed) with its trajectory and write a GIF and/or a PNG.

    Returns:
        ``{"gif": path or None, "png": path or None, "gif_bytes": int, "png_bytes": int}``.
    """
    data = render_bytes(
        genome,
        seed,
        n_agents,
        steps,
        gif=gif_path is not None,
        png=png_path is not None,
        size=size,
        frame_every=frame_every,
        theme=theme,
        model=model,
    )
    return write_render(data, gif_path, png_path)


def model_trajectory(
    genome: np.ndarray,
    seed: int,
    n_agents: int | None = None,
    steps: int = DEFAULT_STEPS,
    *,
    model: CapabilityModel | None = None,
) -> Any:
    """One run's trajectory under ``model`` (None = the paper's): the paper's model runs
    ``sim.simulate.simulate`` exactly as before (``n_agents`` default 24); any other model
    runs ``sim.models.simulate_model`` at its own N (``resolve.run_agents``).

    Raises:
        InvalidInputError / GenomeError: an ``n_agents`` the model fixes otherwise, a genome
            not of the model's layout (naming the gene).
    """
    from swarmatlas.capability import PAPER_MODEL
    from swarmatlas.capability.resolve import run_agents

    model = PAPER_MODEL if model is None else model
    n = run_agents(model, n_agents)
    if model.is_paper:
        from swarmatlas.sim.simulate import simulate

        return simulate(genome, int(seed), n_agents=n, steps=steps, trajectory=True).trajectory
    from swarmatlas.render._input import RunTrajectory
    from swarmatlas.sim.models import simulate_model

    runs = simulate_model([genome], [int(seed)], model=model, steps=steps, trajectory=True)
    assert runs.positions is not None and runs.headings is not None
    return RunTrajectory(runs.positions[0], runs.headings[0], runs.types[0])


def render_bytes(
    genome: np.ndarray,
    seed: int,
    n_agents: int | None = None,
    steps: int = DEFAULT_STEPS,
    *,
    gif: bool = True,
    png: bool = True,
    size: int = 300,
    frame_every: int = 10,
    theme: Literal["light", "dark"] = "light",
    model: CapabilityModel | None = None,
) -> dict[str, bytes | None]:
    """The GIF and/or PNG of one (genome, seed) as bytes, written nowhere: for workers on other
    machines, whose files the caller would never see. ``{"gif": bytes|None, "png": ...}``.

    ``model`` (None = the paper's, whose pictures keep their bytes): a non-paper model's run is
    simulated at its own N and drawn in its type colours with a legend."""
    from swarmatlas.render.gif import render_gif, render_png

    traj = model_trajectory(genome, seed, n_agents, steps, model=model)
    look = None if model is None or model.is_paper else model
    out: dict[str, bytes | None] = {"gif": None, "png": None}
    if gif:
        out["gif"] = render_gif(traj, size=size, frame_every=frame_every, theme=theme, model=look)
    if png:
        out["png"] = render_png(traj, size=size, theme=theme, model=look)
    return out


def render_many(
    runs: list[tuple[list[float], int]],
    n_agents: int | None = None,
    steps: int = DEFAULT_STEPS,
    **kwargs: Any,
) -> list[dict[str, bytes | None]]:
    """:func:`render_bytes` of several ``(genome, seed)`` runs in one task (a sweep's renders:
    one task per few renders keeps a cluster's per-task cost small); ``kwargs`` may hold
    ``model``."""
    return [render_bytes(np.asarray(g), int(s), n_agents, steps, **kwargs) for g, s in runs]


def write_render(
    data: dict[str, bytes | None], gif_path: str | None, png_path: str | None
) -> dict[str, Any]:
    """Write :func:`render_bytes`' pictures to the paths; the summary :func:`render` returns."""
    out: dict[str, Any] = {"gif": None, "png": None, "gif_bytes": 0, "png_bytes": 0}
    for kind, path in (("gif", gif_path), ("png", png_path)):
        blob = data.get(kind)
        if path is None or blob is None:
            continue
        with open(path, "wb") as fh:
            fh.write(blob)
        out[kind], out[f"{kind}_bytes"] = str(path), len(blob)
    return out


def warm_up(hold: float = 0.0, models: tuple[str, ...] = ()) -> int:
    """Run a tiny simulation so numba's kernels are loaded/compiled; returns this process id.

    ``models``: capability-model presets whose kernel to warm too (the general kernel, for any
    model but the paper's). By default only the paper's kernel: a cold numba cache compiles
    the general kernel for most of a minute, which every new pool worker would pay.
    ``hold`` keeps the worker busy that many seconds, so a round of warm-up tasks spreads over
    all the pool's workers instead of one fast worker taking them all.
    """
    from swarmatlas.sim.simulate import simulate_batch

    genome = np.array([[0.5, -0.5, 1.0, 0.2, -0.3, 0.4, 0.9, -1.0, 0.5]])
    simulate_batch(genome, np.array([0]), n_agents=4, steps=3, trajectory=True)
    if models:
        from swarmatlas.capability import get_model
        from swarmatlas.sim.models import simulate_model

        rng = np.random.default_rng(0)
        for name in models:
            model = get_model(name)
            genomes = model.random_genomes(rng, 1)
            simulate_model(genomes, [0], model=model, steps=3, trajectory=True)
    if hold > 0:
        time.sleep(hold)
    return os.getpid()


def init_worker() -> None:
    """Process-pool initializer: one numba thread per worker (a worker is one core), then warm."""
    import numba

    from swarmatlas.representations.resnet import limit_torch_threads

    numba.set_num_threads(1)
    limit_torch_threads(1)  # applied when a representation first needs torch
    warm_up()


#: How often a local pool worker checks that the process that started it is still there.
PARENT_CHECK_SECONDS = 1.0


def init_pool_worker(parent: int) -> None:
    """Initializer of the local pool's processes: :func:`init_worker`, and exit once the server
    (or CLI), process ``parent``, that started the process is gone. A SIGKILLed parent cannot
    tell its workers, and they would otherwise wait on their task queue forever (they hold its
    write end too)."""
    exit_with_parent(parent)
    init_worker()


def exit_with_parent(parent: int, every: float = PARENT_CHECK_SECONDS) -> threading.Thread:
    """Start a daemon thread that ends this process (``os._exit``) when its parent is no
    longer ``parent`` (an orphan is re-parented, so ``getppid`` changes)."""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(every)
        os._exit(0)

    thread = threading.Thread(target=watch, name="swarmatlas-parent-watch", daemon=True)
    thread.start()
    return thread


def worker_pid() -> int:
    """This process id (used by tests to find a busy worker)."""
    return os.getpid()
