"""Swarm Chemistry: controllers, mutation, breeding, and the generation tree."""

from __future__ import annotations

import json

import numpy as np
import pytest

import swarmatlas.search.chemistry as chem
from swarmatlas.genome import ETA_DOMAIN, validate_genome
from swarmatlas.search.chemistry import (
    ChemistryError,
    ChemistryTree,
    SelectionError,
    breed_controllers,
    mutate_controller,
    random_controller,
)


def _eta_index(genome) -> int:
    return int(np.argmin(np.abs(ETA_DOMAIN - genome[8])))


def test_random_controllers_are_normalised_with_eta_from_the_list() -> None:
    rng = np.random.default_rng(0)
    for _ in range(100):
        c = random_controller(rng)
        validate_genome(c)
        assert np.max(np.abs(c[:8])) == 1.0
        assert np.min(np.abs(ETA_DOMAIN - c[8])) == 0.0


def test_mutation_is_gaussian_inside_the_open_interval() -> None:
    rng = np.random.default_rng(1)
    start = np.array([0.0] * 4 + [0.99, -0.99, 1.0, -1.0] + [ETA_DOMAIN[2]])
    deltas = []
    for _ in range(3000):
        m = mutate_controller(rng, start)
        assert np.all(np.abs(m[:8]) < 1.0)
        deltas.append(m[:4])
    assert np.std(deltas) == pytest.approx(0.2, abs=0.01)
    assert abs(np.mean(deltas)) < 0.01


def test_eta_moves_one_step_and_reflects_at_the_ends() -> None:
    rng = np.random.default_rng(2)
    base = np.zeros(9)
    for start, allowed in [(0, {1}), (4, {3}), (2, {1, 3})]:
        base[8] = ETA_DOMAIN[start]
        seen = {_eta_index(mutate_controller(rng, base)) for _ in range(200)}
        assert seen == allowed


def test_breeding_copies_one_block_but_one_position(monkeypatch) -> None:
    monkeypatch.setattr(chem, "mutate_controller", lambda rng, g: np.array(g, copy=True))
    a = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, ETA_DOMAIN[0]])
    b = -a.copy()
    b[8] = ETA_DOMAIN[4]
    rng = np.random.default_rng(3)
    blocks = set()
    for _ in range(200):
        child = breed_controllers(rng, a, b)
        target = a if child[8] == a[8] else b
        other = b if target is a else a
        from_other = np.nonzero(child[:8] == other[:8])[0]
        assert len(from_other) == 3
        block = from_other[0] // 4
        assert np.all(from_other // 4 == block)
        assert np.array_equal(child[8], target[8])
        blocks.add(int(block))
    assert blocks == {0, 1}


def test_advance_with_one_tile_gives_six_mutants_the_parent_and_one_random() -> None:
    tree = ChemistryTree(5)
    root = tree.root
    node = tree.advance(0, [3])
    assert node.parent_id == 0 and node.origin == "advance" and node.selected == [3]
    assert np.array_equal(node.genomes[6], root.genomes[3]) and node.seeds[6] == root.seeds[3]
    for m in node.genomes[:6]:
        assert abs(_eta_index(m) - _eta_index(root.genomes[3])) == 1  # one step, always
        assert not np.array_equal(m, root.genomes[3])
    assert np.max(np.abs(node.genomes[7, :8])) == 1.0
    assert len(set(node.seeds[:6].tolist() + [node.seeds[7]])) == 7


def test_advance_with_two_tiles_gives_five_offspring_both_parents_and_one_random() -> None:
    tree = ChemistryTree(6)
    node = tree.advance(0, [1, 4])
    assert np.array_equal(node.genomes[5], tree.root.genomes[1])
    assert np.array_equal(node.genomes[6], tree.root.genomes[4])
    assert node.seeds[5] == tree.root.seeds[1] and node.seeds[6] == tree.root.seeds[4]
    assert np.max(np.abs(node.genomes[7, :8])) == 1.0


@pytest.mark.parametrize(
    ("selected", "message"),
    [
        ([], "select 1 or 2 tiles to advance, got 0"),
        ([0, 1, 2], "got 3"),
        ([8], r"in 0..7"),
        ([2, 2], "2 different tiles"),
        (["a"], "list of tile indices"),
    ],
)
def test_bad_selections_raise_a_value_error(selected, message) -> None:
    with pytest.raises(SelectionError, match=message) as info:
        ChemistryTree(0).advance(0, selected)
    assert isinstance(info.value, ValueError)


def test_back_returns_the_exact_previous_generation_and_skip_is_random() -> None:
    tree = ChemistryTree(7)
    a = tree.advance(0, [0])
    b = tree.skip(a.id)
    assert b.origin == "skip" and b.parent_id == a.id and b.selected == []
    assert np.all(np.max(np.abs(b.genomes[:, :8]), axis=1) == 1.0)
    back = tree.back(b.id)
    assert back is a
    assert tree.back(a.id) is tree.root
    with pytest.raises(ChemistryError, match="no previous generation"):
        tree.back(0)
    with pytest.raises(ChemistryError, match="no generation with id 9"):
        tree.skip(9)


def test_history_is_a_tree_and_branches_differ() -> None:
    tree = ChemistryTree(8)
    first = tree.advance(0, [2])
    second = tree.advance(0, [2])  # after Back, the same choice again
    assert [c.id for c in tree.children(0)] == [first.id, second.id]
    assert not np.array_equal(first.genomes[:6], second.genomes[:6])
    assert tree.depth(tree.advance(second.id, [0, 1]).id) == 2


def test_same_seed_and_actions_same_tree_and_json_round_trip_continues_identically() -> None:
    def play(tree):
        n = tree.advance(0, [1])
        n = tree.advance(n.id, [0, 6])
        tree.skip(n.id)
        return tree

    a, b = play(ChemistryTree(9)), play(ChemistryTree(9))
    assert json.dumps(a.to_json()) == json.dumps(b.to_json())
    assert json.dumps(play(ChemistryTree(10)).to_json()) != json.dumps(a.to_json())
    restored = ChemistryTree.from_json(json.loads(json.dumps(a.to_json())))
    assert restored.to_json() == a.to_json()
    assert restored.advance(3, [5]).to_json() == a.advance(3, [5]).to_json()
    with pytest.raises(ChemistryError, match="ids must be 0, 1, 2"):
        ChemistryTree.from_json({"seed": 1, "nodes": a.to_json()["nodes"][1:]})
