"""The paper's model keeps every byte through the capability-model wiring.

The digests below were computed from the code *before* any layer took a capability model
(main at a7f6f4b): a seeded novelty search's archive and its stored config, random and HIL-Rand
samples, a Swarm Chemistry tree, a gallery behaviour's GIF and PNG, and the vectors of four
representations. Each layer now branches on ``model.is_paper``; these must not move.
"""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest

from swarmatlas.gallery import gallery
from swarmatlas.search.chemistry import ChemistryTree
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.search.random_archive import hil_rand_sequence, random_samples
from swarmatlas.workers import tasks

RECORDED = {
    "novelty_archive": "fb83d5f4085363339c03",
    "novelty_config": "32484da8e51bb53eb108",
    "random_samples": "675958a6faa7bb200ec6",
    "hil_rand": "34593ec71af35703fbbc",
    "chemistry": "4ac53eca7ee90b269369",
    "render_gif": "466d925cd3e1b3d03cda",
    "render_png": "73c641eb0e49a900ab9a",
    "handcrafted": "c2dfc0be103581f9fb91",
    "handcrafted-aware": "907d61c98a81f3d8c783",
    "learned-aware": "eca3d8a8306ef61ab2d4",
    "ssl-aware": "c42ad34e13bb913ce93c",
}


def digest(*parts: bytes | np.ndarray) -> str:
    d = hashlib.sha256()
    for p in parts:
        d.update(p if isinstance(p, bytes) else np.ascontiguousarray(p).tobytes())
    return d.hexdigest()[:20]


def test_novelty_search_archive_and_config() -> None:
    cfg = NoveltyConfig(population=12, generations=3, steps=150)
    search = NoveltySearch(cfg, 11)
    while not search.done:
        g, s = search.ask()
        search.tell(tasks.evaluate(g, s, cfg.representation, cfg.n_agents, cfg.steps, threads=1))
    assert digest("".join(search.archive.json_lines()).encode()) == RECORDED["novelty_archive"]
    config = json.dumps(cfg.to_dict(), sort_keys=True).encode()
    assert digest(config) == RECORDED["novelty_config"]


def test_random_and_hil_rand_samples() -> None:
    assert digest(*random_samples(3, 600)) == RECORDED["random_samples"]
    assert digest(*hil_rand_sequence(4)) == RECORDED["hil_rand"]


def test_chemistry_tree() -> None:
    tree = ChemistryTree(5)
    node = tree.advance(tree.root.id, [0, 3])
    node = tree.advance(node.id, [2])
    tree.skip(node.id)
    assert digest(json.dumps(tree.to_json(), sort_keys=True).encode()) == RECORDED["chemistry"]


def test_gallery_render_bytes() -> None:
    pictures = tasks.render_bytes(gallery()[0].genome_array(), 2, 24, 300)
    assert pictures["gif"] is not None and pictures["png"] is not None
    assert digest(pictures["gif"]) == RECORDED["render_gif"]
    assert digest(pictures["png"]) == RECORDED["render_png"]


@pytest.mark.parametrize("name", ["handcrafted", "handcrafted-aware", "learned-aware", "ssl-aware"])
def test_representation_vectors(name: str) -> None:
    genomes, seeds = random_samples(9, 6)
    vectors = tasks.evaluate(genomes, seeds, name, 24, 200, threads=1)
    assert digest(vectors) == RECORDED[name]
