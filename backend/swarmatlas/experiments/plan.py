"""What the automated sweep of the paper's Table I runs, and where each piece lives on disk.

For every representation, archive source (a novelty search or a random archive) and seed there
is one *run*; every run is clustered with every method into one *taxonomy*; every taxonomy
becomes one Automated session for a person to label. A results folder holds::

    sweep.json                                   the settings (a re-run must match them)
    runs/<representation>/<source>-s<seed>/      run folders (swarmatlas.search.runs format)
    taxonomies/<representation>/<source>-s<seed>/<method>.json   clustering + representatives
    renders/<key>.gif|png                        representatives' renders (content-addressed,
                                                 same keys as the server's render store)
    sessions.json                                session id of every taxonomy (with --data-dir)
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model
from swarmatlas.clustering import METHODS
from swarmatlas.clustering.exemplars import EXTRA_METHODS
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS

#: The six representations of the paper's comparison, in the table's column order.
REPRESENTATIONS: tuple[str, ...] = (
    "handcrafted",
    "handcrafted-aware",
    "learned",
    "learned-aware",
    "resnet",
    "resnet-aware",
)
SOURCES: tuple[str, ...] = ("novelty", "random")
FORMAT = 1


class PlanError(ValueError):
    """A sweep setting out of range; the message names the field and what is allowed."""


def family(representation: str) -> str:
    """``"learned-aware"`` -> ``"learned"``."""
    return representation.removesuffix("-aware")


def is_aware(representation: str) -> bool:
    return representation.endswith("-aware")


@dataclass(frozen=True)
class SweepConfig:
    """Settings of a sweep; the defaults are the paper's (50 x 100 novelty, 5000 random, k 20,
    its three clustering methods; ``guided`` is an extra method one may add).

    ``model`` (a CapabilityModel, a preset name or a model's JSON; default the paper's) is the
    capability model of every run: another model fixes ``n_agents`` (its N), and the default
    representations become the paper's six that fit it (representations.models); naming one
    that does not fit is an InvalidInputError on ``representation``.
    """

    representations: tuple[str, ...] = REPRESENTATIONS
    sources: tuple[str, ...] = SOURCES
    methods: tuple[str, ...] = METHODS
    seeds: tuple[int, ...] = (0, 1, 2)
    k: int = 20
    population: int = 100
    generations: int = 50
    samples: int = 5000
    n_agents: int = DEFAULT_AGENTS
    steps: int = DEFAULT_STEPS
    render_size: int = 300
    render_frame_every: int = 10
    model: CapabilityModel = PAPER_MODEL

    def __post_init__(self) -> None:
        from swarmatlas.representations import representation_names

        _choices("representations", self.representations, tuple(representation_names()))
        self._check_model()
        _choices("sources", self.sources, SOURCES)
        _choices("methods", self.methods, METHODS + EXTRA_METHODS)
        if not self.seeds or any(
            isinstance(s, bool) or not isinstance(s, int) or s < 0 for s in self.seeds
        ):
            raise PlanError(f"seeds must be integers >= 0, got {list(self.seeds)}")
        for name in ("population", "generations", "samples", "render_size", "render_frame_every"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise PlanError(f"{name} must be an integer >= 1, got {value!r}")
        smallest = min(
            self.population * self.generations if "novelty" in self.sources else self.samples,
            self.samples if "random" in self.sources else self.population * self.generations,
        )
        if isinstance(self.k, bool) or not isinstance(self.k, int) or not 2 <= self.k <= smallest:
            raise PlanError(f"k must be an integer in [2, {smallest}] (archive size), got {self.k}")

    def _check_model(self) -> None:
        """Resolve ``model``; fix N for another model; check each representation fits it."""
        from swarmatlas.capability.resolve import run_agents
        from swarmatlas.representations.models import check_usable, fits

        model = resolve_model(self.model)
        object.__setattr__(self, "model", model)
        if model.is_paper:
            return
        given = None if self.n_agents in (DEFAULT_AGENTS, model.n_agents) else self.n_agents
        object.__setattr__(self, "n_agents", run_agents(model, given))
        if self.representations == REPRESENTATIONS:
            usable = tuple(r for r in REPRESENTATIONS if fits(r, model)[0])
            object.__setattr__(self, "representations", usable)
        for name in self.representations:  # ssl-aware: with the CLI's files, when built
            check_usable(name, model)

    @classmethod
    def quick(cls, **overrides: Any) -> SweepConfig:
        """The smoke-test sweep: 20 x 5 novelty, 500 random samples, 300 ticks."""
        base: dict[str, Any] = {"population": 20, "generations": 5, "samples": 500, "steps": 300}
        return cls(**{**base, **overrides})

    def to_dict(self) -> dict[str, Any]:
        """The settings as JSON; ``"model"`` (model_ref) only for a model other than the
        paper's, so a paper sweep's ``sweep.json`` keeps its bytes."""
        out = {
            f.name: list(v) if isinstance(v, tuple) else v
            for f in dataclasses.fields(self)
            if f.name != "model"
            for v in [getattr(self, f.name)]
        }
        if not self.model.is_paper:
            out["model"] = model_ref(self.model)
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SweepConfig:
        fields = {f.name for f in dataclasses.fields(cls)}
        kwargs: dict[str, Any] = {
            k: tuple(v) if isinstance(v, list) and k != "model" else v
            for k, v in data.items()
            if k in fields
        }
        return cls(**kwargs)

    def render_settings(self) -> dict[str, Any]:
        """The render settings, as the server's render store keys them."""
        return {"size": self.render_size, "frame_every": self.render_frame_every}

    def runs(self) -> list[RunSpec]:
        """Every run, representation-major (all of one representation's runs together)."""
        return [
            RunSpec(rep, source, seed)
            for rep in self.representations
            for source in self.sources
            for seed in self.seeds
        ]

    def run_size(self, source: str) -> int:
        return self.population * self.generations if source == "novelty" else self.samples


def _choices(name: str, values: tuple[str, ...], allowed: tuple[str, ...]) -> None:
    bad = [v for v in values if v not in allowed]
    if not values or bad or len(set(values)) != len(values):
        raise PlanError(
            f"{name} must be distinct values from {', '.join(allowed)}, got {list(values)}"
        )


@dataclass(frozen=True)
class RunSpec:
    """One archive: (representation, source, seed)."""

    representation: str
    source: str
    seed: int

    @property
    def slug(self) -> str:
        return f"{self.representation}/{self.source}-s{self.seed}"

    def folder(self, root: Path) -> Path:
        return Path(root) / "runs" / self.representation / f"{self.source}-s{self.seed}"

    def taxonomy_path(self, root: Path, method: str) -> Path:
        return (
            Path(root)
            / "taxonomies"
            / self.representation
            / f"{self.source}-s{self.seed}"
            / f"{method}.json"
        )

    def key(self, method: str) -> str:
        """The identity of one (representation, source, method, seed) taxonomy/session."""
        return f"{self.representation}/{self.source}/{method}/s{self.seed}"
