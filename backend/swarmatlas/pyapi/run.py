"""Runs: ``simulate`` one genome, ``simulate_many`` genomes, on top of ``sim.simulate``.

A :class:`Run` holds every tick of one simulation and its features; in Jupyter it shows as its
animation (a base64 GIF, so no server is needed). Same (genome, seed, agents, steps), same
arrays, alone or inside any batch.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, overload

import numpy as np

from swarmatlas.capability.model import TYPE_LETTERS, CapabilityModel
from swarmatlas.genome import DEFAULT_STEPS, GENE_NAMES
from swarmatlas.pyapi.inputs import (
    GenomeLike,
    ModelLike,
    check_model,
    check_model_size,
    check_seed,
    check_seeds,
    is_single_genome,
    resolve_model_genome,
)

if TYPE_CHECKING:
    from swarmatlas.sim.simulate import SimulationBatch, Trajectory

#: Brown et al.'s five features, in the simulator's order (spec §6).
SWARM_FEATURES: tuple[str, ...] = (
    "speed",
    "angular_momentum",
    "radial_variance",
    "scatter",
    "group_rotation",
)
#: Names of :attr:`Run.features`: type A's five, type B's five, the whole swarm's five.
FEATURE_NAMES: tuple[str, ...] = tuple(
    f"{group}.{name}" for group in ("A", "B", "all") for name in SWARM_FEATURES
)
DEFAULT_REPRESENTATION = "handcrafted-aware"


def feature_names(model: CapabilityModel) -> tuple[str, ...]:
    """The ``5 (M + 1)`` names of a run's features under ``model``: ``"A.speed"`` ... for each
    type, then ``"all.*"`` (the paper's model: :data:`FEATURE_NAMES`)."""
    if model.is_paper:
        return FEATURE_NAMES
    groups = (*TYPE_LETTERS[: model.n_types], "all")
    return tuple(f"{group}.{name}" for group in groups for name in SWARM_FEATURES)


def _look(model: CapabilityModel) -> CapabilityModel | None:
    """What the renderers take: None for the paper's model (its pictures keep their bytes)."""
    return None if model.is_paper else model


def _one(batch: SimulationBatch, b: int) -> SimulationBatch:
    """Simulation b of a batch as a batch of one (what a representation embeds)."""
    rows = slice(b, b + 1)
    trajectories = None if batch.trajectories is None else batch.trajectories[rows]
    return dataclasses.replace(
        batch,
        genomes=batch.genomes[rows],
        seeds=batch.seeds[rows],
        aware=batch.aware[rows],
        final_positions=batch.final_positions[rows],
        final_headings=batch.final_headings[rows],
        final_sensors=batch.final_sensors[rows],
        types=batch.types[rows],
        counts=batch.counts[rows],
        trajectories=trajectories,
    )


def embed(batch: SimulationBatch, representation: str) -> np.ndarray:
    """Behaviour vectors ``(B, D) float64`` of a batch in a registered representation.

    Raises:
        ValueError: an unknown representation (the message lists the registered ones), or
            one that cannot be built (e.g. no ResNet18 weights file).
    """
    from swarmatlas.representations.base import check_vectors
    from swarmatlas.representations.registry import get_representation
    from swarmatlas.representations.weights import WeightFiles

    if not isinstance(representation, str):
        raise TypeError(f"representation must be a name, got {representation!r}")
    if batch.model.is_paper:
        rep = get_representation(representation, WeightFiles.from_environ())
    else:  # sized for the model; one it cannot use: InvalidInputError on representation
        rep = get_representation(representation, WeightFiles.from_environ(), model=batch.model)
    return check_vectors(rep, rep.embed(batch), len(batch))


@dataclass(frozen=True, eq=False, repr=False)
class Run:
    """One simulated swarm: every tick, the features, the behaviour vectors, the animation.

    Attributes:
        genome: ``(9,) float64`` ``[vA_l0, vA_r0, vA_l1, vA_r1, vB_l0, vB_r0, vB_l1, vB_r1,
            eta]`` (another capability model: ``(L,)``, named by :attr:`gene_names`).
        seed: the seed of the initial placement.
        steps: ticks simulated.
        agents: swarm size N.
        name: the gallery behaviour's name when the genome was given by name, else None.
        positions: ``(steps + 1, N, 2) float32`` world units (500 x 500 arena), y down; frame 0
            is the initial placement, frame t the state after tick t.
        headings: ``(steps + 1, N) float32`` radians, never wrapped.
        sensors: ``(steps + 1, N) uint8`` each agent's sensor state after that tick.
        types: ``(N,) int8`` 0 = type A (the first n_A agents), 1 = type B (M types: 0..M-1).
        features: ``(15,) float64`` Brown et al.'s features averaged over the last 100 ticks,
            type-aware: named by :attr:`feature_names` (M types: ``(5 (M + 1),)``).
        model: the capability model it ran under (the paper's by default).
    """

    genome: np.ndarray
    seed: int
    steps: int
    agents: int
    name: str | None
    positions: np.ndarray
    headings: np.ndarray
    sensors: np.ndarray
    types: np.ndarray
    features: np.ndarray
    model: CapabilityModel
    _batch: SimulationBatch = dataclasses.field(repr=False)

    @property
    def feature_names(self) -> tuple[str, ...]:
        """The 15 names of :attr:`features` (``"A.speed"`` ... ``"all.group_rotation"``)."""
        return feature_names(self.model)

    @property
    def gene_names(self) -> tuple[str, ...]:
        """The 9 names of :attr:`genome` (another model: its L names)."""
        return GENE_NAMES if self.model.is_paper else self.model.gene_names

    @property
    def counts(self) -> tuple[int, ...]:
        """``(n_A, n_B)``: how many agents of each type (M types: M counts)."""
        if self.model.is_paper:
            n_b = int(self.types.sum())
            return self.agents - n_b, n_b
        found = np.bincount(self.types.astype(np.int64), minlength=self.model.n_types)
        return tuple(int(c) for c in found)

    @property
    def trajectory(self) -> Trajectory:
        """The simulator's :class:`~swarmatlas.sim.simulate.Trajectory` of this run."""
        assert self._batch.trajectories is not None
        return self._batch.trajectories[0]

    def behaviour(self, representation: str = DEFAULT_REPRESENTATION) -> np.ndarray:
        """This run's behaviour vector in any registered representation.

        Args:
            representation: a name of ``swarmatlas.representations.representation_names()``,
                e.g. ``"handcrafted"`` (5), ``"handcrafted-aware"`` (15), ``"ssl"`` (32).

        Returns:
            ``(D,) float64``.

        Raises:
            ValueError: an unknown representation; the message lists the registered ones.
        """
        return embed(self._batch, representation)[0]

    def gif(
        self, *, size: int = 240, frame_every: int = 10, theme: Literal["light", "dark"] = "light"
    ) -> bytes:
        """The animation as GIF bytes (``render.gif.render_gif``): type A red, type B green.

        Args:
            size: side in pixels, in [32, 2000].
            frame_every: ticks between frames (the last tick is always a frame).
            theme: ``"light"`` or ``"dark"``.
        """
        from swarmatlas.render.gif import render_gif

        return render_gif(
            self.trajectory,
            size=size,
            frame_every=frame_every,
            theme=theme,
            model=_look(self.model),
        )

    def png(self, *, size: int = 240, theme: Literal["light", "dark"] = "light") -> bytes:
        """The last tick with its trails as PNG bytes."""
        from swarmatlas.render.gif import render_png

        return render_png(self.trajectory, size=size, theme=theme, model=_look(self.model))

    def caption(self) -> str:
        """``"Snake · seed 0 · 24 agents · 1200 steps"`` (the genome when it has no name)."""
        from swarmatlas.genome import format_genome

        if self.model.is_paper:
            what = self.name or format_genome(self.genome)
            return f"{what} · seed {self.seed} · {self.agents} agents · {self.steps} steps"
        genes = "[" + ", ".join(f"{v:g}" for v in self.genome) + "]"
        return (
            f"{genes} · model {self.model.name} · seed {self.seed} · {self.agents} agents · "
            f"{self.steps} steps"
        )

    def __repr__(self) -> str:
        return f"Run({self.caption()})"

    def _repr_html_(self) -> str:
        from swarmatlas.pyapi.html import gif_figure

        return gif_figure(self.gif(), self.caption())


class Runs(Sequence[Run]):
    """The runs of :func:`simulate_many`, in the order asked; a sequence of :class:`Run`.

    Attributes:
        genomes: ``(B, 9) float64`` the runs' genomes (another model: ``(B, L)``).
        seeds: ``(B,) int64`` their seeds.
        features: ``(B, 15) float64`` their features, named by :attr:`feature_names`
            (``(B, 5 (M + 1))``).
        model: the capability model they ran under.
    """

    def __init__(self, batch: SimulationBatch, names: Sequence[str | None]) -> None:
        self._batch = batch
        self._runs = tuple(_run(batch, b, names[b]) for b in range(len(batch)))
        self.genomes: np.ndarray = batch.genomes
        self.seeds: np.ndarray = batch.seeds
        self.features: np.ndarray = batch.aware
        self.model: CapabilityModel = batch.model

    def __len__(self) -> int:
        return len(self._runs)

    @overload
    def __getitem__(self, index: int) -> Run: ...

    @overload
    def __getitem__(self, index: slice) -> tuple[Run, ...]: ...

    def __getitem__(self, index: int | slice) -> Run | tuple[Run, ...]:
        return self._runs[index]

    def __iter__(self) -> Iterator[Run]:
        return iter(self._runs)

    @property
    def feature_names(self) -> tuple[str, ...]:
        """The 15 column names of :attr:`features` (M types: ``5 (M + 1)``)."""
        return feature_names(self.model)

    def behaviours(self, representation: str = DEFAULT_REPRESENTATION) -> np.ndarray:
        """Every run's behaviour vector, one batch call: ``(B, D) float64``."""
        return embed(self._batch, representation)

    def __repr__(self) -> str:
        return f"Runs({len(self)} runs, {self._batch.steps} steps, {self._batch.n_agents} agents)"

    def _repr_html_(self) -> str:
        from swarmatlas.pyapi.html import gif_grid

        shown = self._runs[:24]  # a notebook cell stays small; index the rest
        items = [(r.gif(size=160, frame_every=20), r.caption()) for r in shown]
        more = len(self._runs) - len(shown)
        return gif_grid(items, note=f"and {more} more" if more else "")


def _run(batch: SimulationBatch, b: int, name: str | None) -> Run:
    one = _one(batch, b)
    assert one.trajectories is not None
    traj = one.trajectories[0]
    return Run(
        genome=one.genomes[0],
        seed=int(one.seeds[0]),
        steps=batch.steps,
        agents=batch.n_agents,
        name=name,
        positions=traj.positions,
        headings=traj.headings,
        sensors=traj.sensors,
        types=traj.types,
        features=one.aware[0],
        model=batch.model,
        _batch=one,
    )


def _simulate(
    genomes: np.ndarray,
    seeds: np.ndarray,
    agents: int,
    steps: int,
    threads: int | None,
    model: CapabilityModel,
) -> SimulationBatch:
    if model.is_paper:
        from swarmatlas.sim.simulate import simulate_batch

        return simulate_batch(
            genomes, seeds, n_agents=agents, steps=steps, trajectory=True, threads=threads
        )
    from swarmatlas.sim.models import simulate_model_batch

    return simulate_model_batch(
        genomes, seeds, model=model, steps=steps, trajectory=True, threads=threads
    )


def simulate(
    genome: GenomeLike,
    *,
    seed: int = 0,
    steps: int = DEFAULT_STEPS,
    agents: int | None = None,
    model: ModelLike = None,
) -> Run:
    """Simulate one swarm.

    Args:
        genome: 9 numbers ``[vA_l0, vA_r0, vA_l1, vA_r1, vB_l0, vB_r0, vB_l1, vB_r1, eta]``
            (velocities in [-1, 1], eta in (0, 1)), or a gallery behaviour's name (``"Snake"``)
            or :class:`~swarmatlas.gallery.GalleryBehaviour`.
        seed: seed of the initial placement, an integer in [0, 2**31).
        steps: ticks, in [1, 20000] (the paper: 1200).
        agents: swarm size N, in [2, 200] (the paper: 24); any model but the paper's fixes
            its own N (leave it out, or give that N).
        model: the capability model: None (the paper's), a preset name (``"three-types"``),
            a model's JSON or a :class:`~swarmatlas.capability.CapabilityModel`; ``genome`` is
            then ``model.genome_length`` numbers of its layout.

    Returns:
        A :class:`Run` (``positions (steps + 1, N, 2) float32``, ``features (15,) float64``...).

    Raises:
        ValueError, TypeError: the message names the argument and what is allowed.

    Example:
        >>> run = simulate("Snake", seed=1, steps=300)
        >>> run.positions.shape
        (301, 24, 2)
    """
    m = check_model(model)
    g, name = resolve_model_genome(genome, m)
    s = check_seed(seed)
    n, t = check_model_size(m, agents, steps)
    return _run(_simulate(g[None], np.array([s]), n, t, 1, m), 0, name)


def simulate_many(
    genomes: Sequence[GenomeLike] | np.ndarray | GenomeLike,
    *,
    seeds: int | Sequence[int] | np.ndarray = 0,
    steps: int = DEFAULT_STEPS,
    agents: int | None = None,
    threads: int | None = None,
    model: ModelLike = None,
) -> Runs:
    """Simulate B swarms in one batch (numba threads over the simulations).

    Args:
        genomes: B genomes (each as :func:`simulate` takes it, ``(B, 9)`` numbers included),
            or one genome run over every seed of ``seeds``.
        seeds: one seed for every genome, or ``(B,)`` seeds.
        steps: ticks of every run, in [1, 20000].
        agents: swarm size N of every run, in [2, 200] (the paper's model: default 24; any
            other model fixes its own).
        threads: numba threads for the batch (None: numba's setting).
        model: the capability model of every run, as :func:`simulate` takes it.

    Returns:
        :class:`Runs`: B :class:`Run` values in order, ``features (B, 15) float64``; run b is
        identical to ``simulate(genomes[b], seed=seeds[b], ...)``.

    Example:
        >>> runs = simulate_many("Snake", seeds=range(4), steps=300)
        >>> runs.behaviours("handcrafted").shape
        (4, 5)
    """
    m = check_model(model)
    n, t = check_model_size(m, agents, steps)
    if is_single_genome(genomes):
        g, name = resolve_model_genome(genomes, m)  # type: ignore[arg-type]
        s = check_seeds(seeds, None)
        rows, names = np.repeat(g[None], s.size, axis=0), [name] * s.size
    else:
        many: Iterable[GenomeLike] = genomes  # type: ignore[assignment]
        resolved = [
            resolve_model_genome(x, m, argument=f"genomes[{i}]") for i, x in enumerate(many)
        ]
        if not resolved:
            raise ValueError("genomes must hold at least one genome")
        rows = np.stack([g for g, _ in resolved])
        names = [name for _, name in resolved]
        s = check_seeds(seeds, len(resolved))
    return Runs(_simulate(rows, s, n, t, threads, m), names)
