"""``sa.novelty_search``, ``sa.random_archive`` and ``sa.cluster``: generations as they finish,
the same archive as the search package's own loop, the behaviour map and the medoids' GIFs."""

from __future__ import annotations

import re

import numpy as np
import pytest

import swarmatlas as sa
from swarmatlas.clustering import taxonomy
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.search.random_archive import RandomSearch
from swarmatlas.workers.tasks import evaluate
from tests.pyapi.support import inline_gifs

STEPS = 40
SMALL = {"population": 12, "generations": 3, "steps": STEPS, "representation": "handcrafted"}


@pytest.fixture(scope="module")
def archive() -> sa.Archive:
    return sa.novelty_search(seed=7, **SMALL).run()  # type: ignore[arg-type]


def test_iterating_a_search_yields_each_generation_as_it_finishes() -> None:
    search = sa.novelty_search(seed=7, **SMALL)  # type: ignore[arg-type]
    assert search.total == 3 and search.generation == 0
    seen = []
    for gen in search:
        seen.append(gen.generation)
        assert gen.genomes.shape == (12, 9) and gen.seeds.shape == (12,)
        assert gen.vectors.shape == (12, 5) and gen.novelty is not None
        assert gen.novelty.shape == (12,)
        assert gen.archive_size == 12 * (gen.generation + 1) == len(search.archive)
    assert seen == [0, 1, 2] and search.done


def test_the_archive_is_the_search_packages_own(archive: sa.Archive) -> None:
    config = NoveltyConfig(
        population=12, generations=3, representation="handcrafted", steps=STEPS, top=3
    )
    ref = NoveltySearch(config, 7)
    while not ref.done:
        genomes, seeds = ref.ask()
        ref.tell(evaluate(genomes, seeds, "handcrafted", 24, STEPS))
    np.testing.assert_array_equal(archive.genomes, ref.archive.genomes)
    np.testing.assert_array_equal(archive.seeds, ref.archive.seeds)
    np.testing.assert_array_equal(archive.vectors, ref.archive.vectors)
    np.testing.assert_array_equal(archive.novelty, ref.archive.novelty)
    assert archive.generations.tolist() == [g for g in range(3) for _ in range(12)]


def test_same_seed_same_archive_other_seed_another() -> None:
    a = sa.novelty_search(seed=2, **SMALL).run()  # type: ignore[arg-type]
    b = sa.novelty_search(seed=2, **SMALL).run()  # type: ignore[arg-type]
    c = sa.novelty_search(seed=3, **SMALL).run()  # type: ignore[arg-type]
    np.testing.assert_array_equal(a.vectors, b.vectors)
    assert not np.array_equal(a.genomes, c.genomes)


def test_a_random_archive_comes_in_blocks_of_a_hundred() -> None:
    search = sa.random_archive(samples=150, seed=4, steps=STEPS, representation="handcrafted")
    sizes = [gen.archive_size for gen in search]
    assert sizes == [100, 150]
    arc = search.archive
    ref = RandomSearch(4, 150)
    np.testing.assert_array_equal(arc.genomes, ref._genomes)
    assert np.isnan(arc.novelty).all() and arc.generations.max() == 1


def test_an_archive_shows_its_behaviour_map(archive: sa.Archive) -> None:
    html = archive._repr_html_()
    assert html.count("<svg") == 1
    assert len(re.findall(r"<circle ", html)) == len(archive) == 36
    assert "PC1" in html and "PC2" in html


def test_cluster_gives_labels_and_medoids_that_are_members_of_their_cluster(
    archive: sa.Archive,
) -> None:
    clusters = sa.cluster(archive, k=4, method="kmedoids", seed=1)
    assert clusters.labels.shape == (36,) and clusters.labels.dtype == np.int64
    assert clusters.medoids.shape == (4,) and clusters.sizes.sum() == 36
    ref, members = taxonomy(archive.raw, "kmedoids", k=4, seed=1)
    np.testing.assert_array_equal(clusters.labels, ref.labels)
    assert clusters.medoids.tolist() == [m.representative.index for m in members]
    for c, index in enumerate(clusters.medoids):
        assert clusters.labels[index] == c
    np.testing.assert_array_equal(clusters.genomes, archive.genomes[clusters.medoids])
    hier = sa.cluster(archive, k=3, method="hierarchical")
    assert hier.method == "hierarchical" and hier.medoids.shape == (3,)


def test_clusters_show_the_medoids_as_animations(archive: sa.Archive) -> None:
    clusters = sa.cluster(archive, k=3)
    html = clusters._repr_html_()
    gifs = inline_gifs(html)
    assert len(gifs) == 3 and all(g.n_frames > 1 for g in gifs)
    runs = clusters.runs()
    for run, g, s in zip(runs, clusters.genomes, clusters.seeds, strict=True):
        np.testing.assert_array_equal(run.genome, g)
        assert run.seed == s and run.steps == STEPS


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: sa.novelty_search(population=1), ValueError, r"population must be an integer"),
        (lambda: sa.novelty_search(generations=0), ValueError, r"generations must be"),
        (lambda: sa.novelty_search(seed=-2), ValueError, r"seed must be an integer in \[0,"),
        (lambda: sa.novelty_search(representation="x"), ValueError, r"registered: .*handcrafted"),
        (lambda: sa.random_archive(samples=0), ValueError, r"samples must be an integer in \[1,"),
        (lambda: sa.random_archive(steps=2.5), TypeError, r"steps must be an integer"),
        (lambda: sa.cluster([[0.0]]), TypeError, r"archive must be an Archive"),
    ],
)
def test_bad_settings_name_the_argument(call, error, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(error, match=message):
        call()


def test_bad_clustering_names_the_method_and_k(archive: sa.Archive) -> None:
    with pytest.raises(ValueError, match=r"kmedoids"):
        sa.cluster(archive, method="kmeans")
    with pytest.raises(ValueError, match=r"k must be an integer in \[2, n = 36\]"):
        sa.cluster(archive, k=99)
