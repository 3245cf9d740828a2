"""``sa.robustness_report``: will a behaviour survive other seeds, sizes, noise, gains, delay?

A thin layer over :func:`swarmatlas.robustness.robustness` that takes what the rest of the
Python API gives (a gallery name, a :class:`~swarmatlas.pyapi.run.Run`, a
:class:`~swarmatlas.pyapi.taxonomy.Taxonomy` from :func:`open_taxonomy`), so a notebook asks
in one line. The name is not ``robustness``: that is the subpackage's, and Python would put the
module at ``swarmatlas.robustness`` as soon as anything imports it.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from swarmatlas.defaults import PAPER
from swarmatlas.pyapi.inputs import GenomeLike, resolve_genome
from swarmatlas.pyapi.run import Run
from swarmatlas.pyapi.taxonomy import Taxonomy

if TYPE_CHECKING:  # the simulator and numba load on the first report, not on import
    from swarmatlas.robustness import LabelledRun, RobustnessReport


def _labelled(taxonomy: Taxonomy) -> list[LabelledRun]:
    from swarmatlas.robustness import LabelledRun

    return [
        LabelledRun(tuple(r.genome), r.seed, r.n_agents, r.steps, r.label)
        for r in taxonomy.records
        if r.label
    ]


def robustness_report(
    genome: GenomeLike | Run,
    taxonomy: Taxonomy | str | Path | Sequence[LabelledRun] | None = None,
    *,
    label: str | None = None,
    seed: int = 0,
    agents: int = PAPER.n_agents,
    steps: int = PAPER.steps,
    representation: str = PAPER.representation,
    **grid: Any,
) -> RobustnessReport:
    """Re-run a behaviour over a grid of conditions and judge each run with a taxonomy.

    Args:
        genome: 9 numbers, a gallery behaviour's name, or a :class:`Run` (its genome, seed,
            agents and steps are then the nominal run's).
        taxonomy: the judge: a :class:`Taxonomy` (its labelled records), an export file, a
            list of :class:`~swarmatlas.robustness.LabelledRun`; None: the paper's 23 gallery
            behaviours (one run each).
        label: the behaviour's label in the taxonomy (None: what the taxonomy's nearest-label
            classifier calls the nominal run; a gallery name is its own label).
        seed: the nominal run's seed (a :class:`Run` brings its own, and its size).
        agents: the nominal run's swarm size N.
        steps: the nominal run's ticks.
        representation: the space the classifier judges in.
        **grid: the conditions (``seeds=range(10), sizes=(12, 24, 48),
            noise=[(0.0, 0.0), (0.05, 0.05)], gain_spreads=(0.0, 0.1), delays=(0, 2)``).

    Returns:
        A :class:`~swarmatlas.robustness.RobustnessReport`: per condition the share of runs
        that keep the behaviour with its 95 % Wilson interval (``to_csv()``, ``to_json()``);
        in Jupyter it shows as its heat map.

    Raises:
        InvalidInputError: a bad genome, label or condition (naming it and what is allowed).
    """
    from swarmatlas.robustness import gallery_taxonomy, robustness

    if isinstance(genome, Run):
        genes, seed, agents, steps = genome.genome, genome.seed, genome.agents, genome.steps
    else:
        genes, name = resolve_genome(genome)
        if label is None and taxonomy is None:
            label = name  # a gallery behaviour judged by the gallery is its own label
    if taxonomy is None:
        judge: Any = gallery_taxonomy()
    elif isinstance(taxonomy, Taxonomy):
        judge = _labelled(taxonomy)
    else:
        judge = taxonomy
    return robustness(
        genes,
        judge,
        label=label,
        seed=seed,
        n_agents=agents,
        steps=steps,
        representation=representation,
        **grid,
    )
