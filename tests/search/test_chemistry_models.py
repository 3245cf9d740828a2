"""Swarm Chemistry under other capability models, and the mutation that adds or removes a type."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest

from swarmatlas.capability import PAPER_MODEL, PRESETS, CapabilityModel, SensorSpec
from swarmatlas.errors import InvalidInputError
from swarmatlas.search.chemistry import ChemistryTree
from swarmatlas.search.chemistry_model import change_types, mutate_genome, with_types

#: sha256 of json.dumps(tree.to_json(), sort_keys=True) for the trees of _paper_trees, recorded
#: on main's code before capability models reached Swarm Chemistry.
PAPER_TREE = "8dab1665bf96abb73d27b8079de182b1d3bb3f6e19461579b998ffce69761333"
PAPER_TREE_30 = "6d36f89ac0f7195f28bc48d677f8a59cc1b484b5cf8ac14550f1601f8ee62751"


def _digest(data: object) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def test_the_papers_trees_keep_their_bytes() -> None:
    t = ChemistryTree(7)
    a = t.advance(0, [2])
    b = t.advance(a.id, [1, 4])
    t.skip(b.id)
    t.advance(0, [0, 7])
    assert _digest(t.to_json()) == PAPER_TREE
    t30 = ChemistryTree(3, n_agents=30)
    t30.advance(0, [5])
    assert _digest(t30.to_json()) == PAPER_TREE_30
    assert "model" not in t.to_json() and "model" not in t.to_json()["nodes"][0]


def _grow(tree: ChemistryTree, steps: int = 12) -> None:
    node = tree.root
    for i in range(steps):
        node = tree.advance(node.id, [i % 8] if i % 3 else [i % 8, (i + 3) % 8])
        if i % 5 == 4:
            tree.skip(node.id)


@pytest.mark.parametrize("preset", ["three-types", "two-sensor", "homogeneous", "large"])
def test_a_models_tree_breeds_valid_genomes_and_round_trips(preset: str) -> None:
    model = PRESETS[preset]
    tree = ChemistryTree(11, model=model)
    _grow(tree)
    for node in tree.nodes.values():
        assert node.model == model
        assert node.genomes.shape == (8, model.genome_length)
        model.validate_genomes(node.genomes)
    data = tree.to_json()
    assert data["model"] == preset and data["n_agents"] == model.n_agents
    again = ChemistryTree.from_json(json.loads(json.dumps(data)))
    assert again.to_json() == data
    np.testing.assert_array_equal(again.advance(3, [1]).genomes, tree.advance(3, [1]).genomes)


def test_two_sensor_angles_stay_on_their_list_and_move_one_step() -> None:
    model = PRESETS["two-sensor"]
    genome = model.random_genomes(np.random.default_rng(0), 1)[0]
    angles = list(model.angle_values)
    rng = np.random.default_rng(1)
    for _ in range(20):
        child = mutate_genome(rng, model, genome)
        step = angles.index(child[-1]) - angles.index(genome[-1])
        assert abs(step) == 1 or (step == 0 and len(angles) == 1)
        genome = child


def test_three_types_mutation_moves_the_split_along_the_models_list() -> None:
    model = PRESETS["three-types"]
    rng = np.random.default_rng(2)
    genome = model.random_genomes(rng, 1)[0]
    for _ in range(20):
        child = mutate_genome(rng, model, genome)
        assert tuple(model.counts(child)) in model.splits
        genome = child


def test_siblings_are_the_presets_where_they_exist() -> None:
    assert with_types(PAPER_MODEL, 3) is PRESETS["three-types"]
    assert with_types(PRESETS["three-types"], 4) is PRESETS["four-types"]
    assert with_types(PRESETS["three-types"], 2) is PAPER_MODEL
    assert with_types(PAPER_MODEL, 1) is PRESETS["homogeneous"]
    large3 = with_types(PRESETS["large"], 3)
    assert large3.n_agents == 96 and large3.n_types == 3 and large3.name == "large (3 types)"
    assert all(c % 16 == 0 for split in large3.splits for c in split)
    assert with_types(large3, 4).name == "large (4 types)"


def test_adding_and_removing_a_type_keeps_the_genome_valid() -> None:
    rng = np.random.default_rng(3)
    model = PRESETS["three-types"]
    genome = model.random_genomes(rng, 1)[0]
    up, more = change_types(rng, model, genome, 4)
    assert up is PRESETS["four-types"] and more.shape == (up.genome_length,)
    # the new type is a copy of an existing type's controller
    blocks = more[: up.n_wheel_genes].reshape(4, 4)
    assert any(np.array_equal(blocks[3], blocks[t]) for t in range(3))
    down, fewer = change_types(rng, model, genome, 2)
    assert down is PAPER_MODEL and fewer.shape == (9,)
    PAPER_MODEL.validate_genome(fewer)


def test_vary_types_trees_record_each_nodes_model_and_round_trip() -> None:
    tree = ChemistryTree(5, vary_types=True)
    _grow(tree, 40)
    seen = {node.model.n_types for node in tree.nodes.values()}
    assert len(seen) > 1  # 40 advances at 0.2 a change: some generation changed its types
    data = tree.to_json()
    assert data["vary_types"] is True and "model" not in data  # the tree starts on the paper
    for node, raw in zip(tree.nodes.values(), data["nodes"], strict=True):
        node.model.validate_genomes(node.genomes)
        assert ("model" in raw) == (not node.model.is_paper)
        parent = tree.nodes.get(node.parent_id) if node.parent_id is not None else None
        if parent is not None:
            assert abs(parent.model.n_types - node.model.n_types) <= 1
    again = ChemistryTree.from_json(json.loads(json.dumps(data)))
    assert again.to_json() == data


def test_vary_types_is_refused_where_a_sensor_sees_one_type() -> None:
    picky = CapabilityModel(
        name="picky", n_types=2, n_agents=24, splits=((12, 12),), sensors=(SensorSpec(sees=1),)
    )
    with pytest.raises(InvalidInputError) as err:
        ChemistryTree(0, model=picky, vary_types=True)
    assert err.value.field == "vary_types"
    ChemistryTree(0, model=picky)  # fixed types are fine


def test_another_models_n_agents_is_its_own() -> None:
    with pytest.raises(InvalidInputError) as err:
        ChemistryTree(0, model=PRESETS["three-types"], n_agents=30)
    assert err.value.field == "n_agents"
    assert ChemistryTree(0, model=PRESETS["large"]).n_agents == 96


def test_a_saved_tree_with_a_bad_model_or_genome_is_refused_by_name() -> None:
    from swarmatlas.search.chemistry import ChemistryError

    data = ChemistryTree(2, model=PRESETS["three-types"]).to_json()
    with pytest.raises(InvalidInputError) as err:
        ChemistryTree.from_json({**data, "model": "no-such-model"})
    assert err.value.field == "model"
    nine = ChemistryTree(2).to_json()["nodes"][0]  # the paper's 9 genes under three-types
    with pytest.raises(ChemistryError, match="14 genes"):
        ChemistryTree.from_json({**data, "nodes": [{**nine, "model": "three-types"}]})
    with pytest.raises(ChemistryError, match="JSON object"):
        ChemistryTree.from_json({**data, "nodes": [[1, 2]]})
