"""Swarm Chemistry breeding (spec §10 and the decisions table), as a tree of generations.

Genomes keep SwarmAtlas's layout ``[A(4), B(4), eta]``: velocities are continuous in [-1, 1],
eta is one of the ordered ``ETA_DOMAIN`` values. Every generation is a node with 8 tiles (genome
+ simulation seed) and a link to the generation it came from, so the history is a tree and Back
is exact. The randomness of node j comes from ``default_rng([seed, j, purpose])``; tile seeds
are drawn the same way, except that parents copied into a child keep their own seed (the person
sees the very animation they picked).

Under another capability model (``ChemistryTree(..., model=)``) the operators are
:mod:`swarmatlas.search.chemistry_model`'s, over that model's genome layout; with
``vary_types=True`` an Advance may also add or remove one type (probability
:data:`P_ADD_TYPE` / :data:`P_REMOVE_TYPE`, where the model allows it): the whole child
generation then lives under the sibling model with one type more or fewer (its selected parents
converted, keeping their seeds), and every node records its model. The paper's tree (the paper's
model, types fixed) draws and writes exactly what it did before models existed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from swarmatlas.capability import MAX_TYPES, PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model, run_agents
from swarmatlas.defaults import PAPER
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import (
    DEFAULT_AGENTS,
    ETA_DOMAIN,
    ETA_INDEX,
    GENOME_LENGTH,
    MAX_AGENTS,
    N_VELOCITY_GENES,
    GenomeError,
    domain_index,
    validate_genomes,
)
from swarmatlas.rng import Purpose, derive_rng, derive_seeds
from swarmatlas.search import chemistry_model as ops
from swarmatlas.search.base import check_seed

TILES = PAPER.chemistry_tiles
SIGMA = 0.2
Origin = Literal["initial", "advance", "skip"]
ORIGINS: tuple[str, ...] = ("initial", "advance", "skip")
#: With ``vary_types``, the chance that an Advance adds a type, and that it removes one (Swarm
#: Chemistry's species duplication and deletion; our choice of rate).
P_ADD_TYPE = 0.1
P_REMOVE_TYPE = 0.1


class ChemistryError(ValueError):
    """A Swarm Chemistry action that cannot be done (unknown node, Back from the first one...)."""


class SelectionError(ChemistryError):
    """Advance with a selection other than 1 or 2 distinct tiles in 0..7."""


# -- operators (pure, Generator in) -----------------------------------------------------------
def random_controller(rng: np.random.Generator) -> np.ndarray:
    """§10.2: 8 velocities ~ U(-1, 1) scaled so the largest magnitude is 1; eta from the list."""
    out = np.empty(GENOME_LENGTH)
    v = rng.uniform(-1.0, 1.0, size=N_VELOCITY_GENES)
    out[:N_VELOCITY_GENES] = v / np.max(np.abs(v))
    out[ETA_INDEX] = ETA_DOMAIN[rng.integers(0, ETA_DOMAIN.size)]
    return out


def mutate_controller(rng: np.random.Generator, genome: np.ndarray) -> np.ndarray:
    """§10.3: every velocity += N(0, 0.2), redrawn until strictly inside (-1, 1); eta one step
    up or down its ordered list (50/50), reflected at the ends. Returns a new ``(9,)`` array."""
    out = np.array(genome, dtype=np.float64, copy=True)
    for i in range(N_VELOCITY_GENES):
        while True:
            value = out[i] + SIGMA * rng.standard_normal()
            if -1.0 < value < 1.0:
                out[i] = value
                break
    idx = domain_index(out[ETA_INDEX], ETA_DOMAIN)
    if idx < 0:
        raise GenomeError(f"eta {out[ETA_INDEX]:g} is not in {np.round(ETA_DOMAIN, 4).tolist()}")
    idx += 1 if rng.random() < 0.5 else -1
    if idx < 0:
        idx = 1
    elif idx >= ETA_DOMAIN.size:
        idx = ETA_DOMAIN.size - 2
    out[ETA_INDEX] = ETA_DOMAIN[idx]
    return out


def breed_controllers(rng: np.random.Generator, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """§10.4 breeding: mutate both; pick a target (50/50) and mutate both again; copy one
    random species block of the supplement into the target except one random position."""
    ma, mb = mutate_controller(rng, a), mutate_controller(rng, b)
    target, supplement = (ma, mb) if rng.random() < 0.5 else (mb, ma)
    target, supplement = mutate_controller(rng, target), mutate_controller(rng, supplement)
    start = 4 * int(rng.integers(0, 2))
    keep = start + int(rng.integers(0, 4))
    child = target.copy()
    child[start : start + 4] = supplement[start : start + 4]
    child[keep] = target[keep]
    return child


# -- the tree ----------------------------------------------------------------------------------
@dataclass
class ChemistryNode:
    """One generation of 8 tiles.

    Attributes:
        id: node id (0 = the initial generation; ids grow by 1 per new node).
        parent_id: the generation it came from (None for the initial one).
        genomes: ``(8, 9) float64``; seeds: ``(8,) int64`` simulation seeds of the tiles.
        origin: ``"initial"``, ``"advance"`` (bred from the parent) or ``"skip"`` (8 random).
        selected: the parent's tiles it was bred from (empty unless origin is ``"advance"``).
        model: the capability model of its genomes (``(8, L)`` with L its genome length).
    """

    id: int
    parent_id: int | None
    genomes: np.ndarray
    seeds: np.ndarray
    origin: str
    selected: list[int] = field(default_factory=list)
    model: CapabilityModel = PAPER_MODEL

    def to_json(self) -> dict[str, Any]:
        """The node as JSON; ``"model"`` (resolve.model_ref) only when it is not the paper's."""
        out: dict[str, Any] = {
            "id": self.id,
            "parent_id": self.parent_id,
            "genomes": [[float(x) for x in row] for row in self.genomes],
            "seeds": [int(s) for s in self.seeds],
            "origin": self.origin,
            "selected": list(self.selected),
        }
        if not self.model.is_paper:
            out["model"] = model_ref(self.model)
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ChemistryNode:
        if not isinstance(data, dict):
            raise ChemistryError(f"a chemistry node is a JSON object, got {type(data).__name__}")
        try:
            model = resolve_model(data.get("model"))  # none stored: the paper's
            genomes = (
                validate_genomes(data["genomes"])
                if model.is_paper
                else model.validate_genomes(data["genomes"])
            )
            seeds = np.array(data["seeds"], dtype=np.int64)
            node = cls(
                id=int(data["id"]),
                parent_id=None if data["parent_id"] is None else int(data["parent_id"]),
                genomes=genomes,
                seeds=seeds,
                origin=str(data["origin"]),
                selected=[int(s) for s in data["selected"]],
                model=model,
            )
        except KeyError as exc:
            raise ChemistryError(f"a chemistry node needs the field {exc.args[0]!r}") from None
        except (TypeError, ValueError) as exc:
            raise ChemistryError(f"bad chemistry node: {exc}") from None
        if genomes.shape != (TILES, model.genome_length) or seeds.shape != (TILES,):
            raise ChemistryError(f"node {node.id}: needs {TILES} genomes and {TILES} seeds")
        if node.origin not in ORIGINS:
            raise ChemistryError(f"node {node.id}: origin must be one of {ORIGINS}")
        return node


class ChemistryTree:
    """The whole Swarm Chemistry history of one session.

    ``advance``/``skip`` add a child of the given node and return it; ``back`` returns the
    parent node itself (same genomes, same seeds). Nothing is ever removed.
    """

    def __init__(
        self,
        seed: int,
        *,
        n_agents: int | None = None,
        model: CapabilityModel = PAPER_MODEL,
        vary_types: bool = False,
    ) -> None:
        """Args:
        seed: the session's seed (every draw derives from it).
        n_agents: N of the paper's model (default 24); any other model fixes its own N
            (a different value is an InvalidInputError on ``n_agents``).
        model: the capability model of the initial generation.
        vary_types: let an Advance add or remove a type (where the model allows it;
            otherwise an InvalidInputError on ``vary_types``).
        """
        self.seed = check_seed(seed)
        n_agents = run_agents(model, n_agents)
        if not isinstance(n_agents, int) or not 2 <= n_agents <= MAX_AGENTS:
            raise ChemistryError(f"n_agents must be an integer in [2, {MAX_AGENTS}]")
        if vary_types:
            why = ops.types_can_vary(model)
            if why is not None:
                raise InvalidInputError(f"vary_types: {why}", field="vary_types")
        self.n_agents = n_agents
        self.model = model
        self.vary_types = bool(vary_types)
        self.nodes: dict[int, ChemistryNode] = {}
        rng = derive_rng(self.seed, 0, Purpose.CHEMISTRY_BREED)
        genomes = np.stack([_random(rng, model) for _ in range(TILES)])
        self._add(None, genomes, self._fresh_seeds(0), "initial", [], model)

    @property
    def root(self) -> ChemistryNode:
        return self.nodes[0]

    def node(self, node_id: int) -> ChemistryNode:
        try:
            return self.nodes[node_id]
        except KeyError:
            raise ChemistryError(
                f"no generation with id {node_id}; ids are 0..{len(self.nodes) - 1}"
            ) from None

    def children(self, node_id: int) -> list[ChemistryNode]:
        self.node(node_id)
        return [n for n in self.nodes.values() if n.parent_id == node_id]

    def depth(self, node_id: int) -> int:
        """Generation number: 0 for the initial node, parent's + 1 otherwise."""
        d, node = 0, self.node(node_id)
        while node.parent_id is not None:
            d, node = d + 1, self.nodes[node.parent_id]
        return d

    def _fresh_seeds(self, node_id: int) -> np.ndarray:
        return derive_seeds(self.seed, node_id, Purpose.CHEMISTRY_SEEDS, n=TILES)

    def _add(
        self,
        parent_id: int | None,
        genomes: np.ndarray,
        seeds: np.ndarray,
        origin: str,
        selected: list[int],
        model: CapabilityModel,
    ) -> ChemistryNode:
        node = ChemistryNode(len(self.nodes), parent_id, genomes, seeds, origin, selected, model)
        self.nodes[node.id] = node
        return node

    def advance(self, node_id: int, selected: list[int]) -> ChemistryNode:
        """Breed the next generation from 1 or 2 selected tiles of ``node_id`` (§10.4).

        One tile c: 6 mutants of c, c, 1 random. Two tiles c1, c2: 5 offspring, c1, c2, 1 random.

        Raises:
            SelectionError: not 1 or 2 distinct tile indices in 0..7.
        """
        parent = self.node(node_id)
        sel = _check_selection(selected)
        new_id = len(self.nodes)
        rng = derive_rng(self.seed, new_id, Purpose.CHEMISTRY_BREED)
        seeds = self._fresh_seeds(new_id)
        chosen = [parent.genomes[i] for i in sel]
        model = parent.model
        if self.vary_types:
            model, chosen = _maybe_change_types(rng, model, chosen)
        if len(sel) == 1:
            rows = [_mutate(rng, model, chosen[0]) for _ in range(6)]
        else:
            rows = [_breed(rng, model, chosen[0], chosen[1]) for _ in range(5)]
        rows += chosen
        for j, tile in enumerate(sel):
            seeds[len(rows) - len(sel) + j] = parent.seeds[tile]
        rows.append(_random(rng, model))
        return self._add(parent.id, np.stack(rows), seeds, "advance", sel, model)

    def skip(self, node_id: int) -> ChemistryNode:
        """A child of ``node_id`` with 8 fresh random controllers."""
        parent = self.node(node_id)
        new_id = len(self.nodes)
        rng = derive_rng(self.seed, new_id, Purpose.CHEMISTRY_BREED)
        genomes = np.stack([_random(rng, parent.model) for _ in range(TILES)])
        return self._add(parent.id, genomes, self._fresh_seeds(new_id), "skip", [], parent.model)

    def back(self, node_id: int) -> ChemistryNode:
        """The generation ``node_id`` came from, unchanged.

        Raises:
            ChemistryError: ``node_id`` is the initial generation.
        """
        node = self.node(node_id)
        if node.parent_id is None:
            raise ChemistryError("the initial generation has no previous generation to go back to")
        return self.nodes[node.parent_id]

    def to_json(self) -> dict[str, Any]:
        """``{"seed", "n_agents", "nodes"}``, plus ``"model"`` (model_ref) for a model other
        than the paper's and ``"vary_types": true`` when set: the paper's tree is unchanged."""
        out: dict[str, Any] = {
            "seed": self.seed,
            "n_agents": self.n_agents,
            "nodes": [self.nodes[i].to_json() for i in sorted(self.nodes)],
        }
        if not self.model.is_paper:
            out["model"] = model_ref(self.model)
        if self.vary_types:
            out["vary_types"] = True
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ChemistryTree:
        """Rebuild a tree saved with :meth:`to_json`; new nodes continue deterministically."""
        if not isinstance(data, dict):
            raise ChemistryError(f"a chemistry tree is a JSON object, got {type(data).__name__}")
        try:
            model = resolve_model(data.get("model"))
            tree = cls(
                int(data["seed"]),
                n_agents=int(data.get("n_agents", DEFAULT_AGENTS)),
                model=model,
                vary_types=bool(data.get("vary_types", False)),
            )
            raw_nodes = list(data["nodes"])
        except (KeyError, TypeError) as exc:
            raise ChemistryError(f"a chemistry tree needs 'seed' and 'nodes': {exc}") from None
        nodes = [ChemistryNode.from_json(n) for n in raw_nodes]
        if [n.id for n in nodes] != list(range(len(nodes))) or not nodes:
            raise ChemistryError("chemistry node ids must be 0, 1, 2, ... in order")
        for n in nodes:
            if (n.parent_id is None) != (n.id == 0) or (
                n.parent_id is not None and not 0 <= n.parent_id < n.id
            ):
                raise ChemistryError(f"node {n.id}: parent_id must point at an earlier node")
        tree.nodes = {n.id: n for n in nodes}
        return tree


def _random(rng: np.random.Generator, model: CapabilityModel) -> np.ndarray:
    return random_controller(rng) if model.is_paper else ops.random_genome(rng, model)


def _mutate(rng: np.random.Generator, model: CapabilityModel, genome: np.ndarray) -> np.ndarray:
    return (
        mutate_controller(rng, genome) if model.is_paper else ops.mutate_genome(rng, model, genome)
    )


def _breed(
    rng: np.random.Generator, model: CapabilityModel, a: np.ndarray, b: np.ndarray
) -> np.ndarray:
    if model.is_paper:
        return breed_controllers(rng, a, b)
    return ops.breed_genomes(rng, model, a, b)


def _maybe_change_types(
    rng: np.random.Generator, model: CapabilityModel, chosen: list[np.ndarray]
) -> tuple[CapabilityModel, list[np.ndarray]]:
    """One draw: add a type (P_ADD_TYPE), remove one (P_REMOVE_TYPE) or neither; the chosen
    parents converted to the sibling model when the count changes."""
    u = rng.random()
    m = model.n_types
    if u < P_ADD_TYPE and m < MAX_TYPES and m < model.n_agents:
        target = m + 1
    elif u >= 1.0 - P_REMOVE_TYPE and m > 1:
        target = m - 1
    else:
        return model, chosen
    out = []
    sibling = model
    for genome in chosen:
        sibling, converted = ops.change_types(rng, model, genome, target)
        out.append(converted)
    return sibling, out


def _check_selection(selected: list[int]) -> list[int]:
    items = list(selected) if isinstance(selected, list | tuple | np.ndarray) else None
    if items is None or not all(
        isinstance(s, int | np.integer) and not isinstance(s, bool) for s in items
    ):
        raise SelectionError(f"selected must be a list of tile indices, got {selected!r}")
    sel = [int(s) for s in items]
    if not 1 <= len(sel) <= 2:
        raise SelectionError(f"select 1 or 2 tiles to advance, got {len(sel)}")
    if len(set(sel)) != len(sel):
        raise SelectionError(f"select 2 different tiles, got {sel}")
    bad = [s for s in sel if not 0 <= s < TILES]
    if bad:
        raise SelectionError(f"tile indices must be in 0..{TILES - 1}, got {bad}")
    return sel
