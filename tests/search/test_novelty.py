"""Novelty search ask/tell: config validation, scoring, determinism and exact resume."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.search.archive import Archive
from swarmatlas.search.knn import novelty_scores_reference
from swarmatlas.search.novelty import ConfigError, NoveltyConfig, NoveltySearch, SearchError

SMALL = NoveltyConfig(population=20, generations=6, k=5, representation="handcrafted-aware")


def _run(config, seed, evaluate, generations=None):
    search = NoveltySearch(config, seed)
    for _ in range(config.generations if generations is None else generations):
        search.tell(evaluate(*search.ask()))
    return search


def test_defaults_are_the_papers() -> None:
    c = NoveltyConfig()
    assert (c.population, c.generations, c.k) == (100, 50, 14)
    assert (c.crossover_rate, c.mutation_rate, c.tournament_size) == (0.7, 0.15, 10)
    assert (c.velocity_step_bound, c.eta_step_bound, c.top) == (4, 2, 3)
    assert (c.representation, c.n_agents, c.steps) == ("handcrafted-aware", 24, 1200)


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("population", 1, "population must be an integer >= 2"),
        ("generations", 0, "generations must be an integer >= 1"),
        ("crossover_rate", 1.5, r"crossover_rate must be a probability in \[0, 1\]"),
        ("mutation_rate", -0.1, "mutation_rate"),
        ("k", 2.5, "k must be an integer"),
        ("tournament_p", 0.0, r"tournament_p must be a probability in \(0, 1\]"),
        ("velocity_step_bound", 21, r"velocity_step_bound must be an integer in \[1, 20\]"),
        ("representation", "nope", "representation must be one of .*handcrafted"),
        ("steps", 0, "steps must be an integer in"),
    ],
)
def test_bad_settings_name_the_field(field, value, message) -> None:
    with pytest.raises(ConfigError, match=message):
        NoveltyConfig(**{field: value})


def test_config_dict_round_trip_and_unknown_keys() -> None:
    assert NoveltyConfig.from_dict(SMALL.to_dict()) == SMALL
    with pytest.raises(ConfigError, match="unknown novelty setting"):
        NoveltyConfig.from_dict({"populaton": 3})


def test_ask_is_idempotent_on_grid_and_seeds_change_per_generation(evaluate) -> None:
    search = NoveltySearch(SMALL, 3)
    g1, s1 = search.ask()
    g2, s2 = search.ask()
    assert np.array_equal(g1, g2) and np.array_equal(s1, s2)
    assert g1.shape == (20, 9) and s1.shape == (20,) and s1.dtype == np.int64
    assert np.all((s1 >= 0) & (s1 < 2**31)) and len(set(s1.tolist())) == 20
    search.tell(evaluate(g1, s1))
    _, s3 = search.ask()
    assert not np.array_equal(s1, s3)


def test_novelty_counts_the_current_generation_and_top_is_most_novel(evaluate) -> None:
    search = _run(SMALL, 1, evaluate, generations=3)
    report = search.reports[-1]
    expected = novelty_scores_reference(search.archive.vectors, report.indices, SMALL.k)
    assert np.allclose(report.novelty, expected, rtol=1e-12)
    assert np.array_equal(search.archive.novelty[report.indices], report.novelty)
    order = np.argsort(-report.novelty, kind="stable")[:3]
    assert report.top.tolist() == order.tolist()
    top = report.top_json()
    assert top["generation"] == 2 and len(top["members"]) == 3
    assert top["members"][0]["novelty"] == pytest.approx(report.novelty.max())
    # first generation: scored among itself only (archive = that generation)
    first = search.reports[0]
    assert np.allclose(
        first.novelty, novelty_scores_reference(search.archive.vectors[:20], np.arange(20), SMALL.k)
    )


def test_same_seed_same_bytes_other_seed_other_run(evaluate, tmp_path) -> None:
    a, b, c = (_run(SMALL, s, evaluate) for s in (5, 5, 6))
    for search, name in ((a, "a"), (b, "b"), (c, "c")):
        search.archive.save(tmp_path / f"{name}.jsonl")
    assert (tmp_path / "a.jsonl").read_bytes() == (tmp_path / "b.jsonl").read_bytes()
    assert (tmp_path / "a.jsonl").read_bytes() != (tmp_path / "c.jsonl").read_bytes()


def test_resume_from_a_saved_archive_equals_the_uninterrupted_run(evaluate, tmp_path) -> None:
    full = _run(SMALL, 9, evaluate)
    full.archive.save(tmp_path / "full.jsonl")
    part = _run(SMALL, 9, evaluate, generations=3)
    part.archive.save(tmp_path / "part.jsonl")
    resumed = NoveltySearch.from_archive(SMALL, 9, Archive.load(tmp_path / "part.jsonl"))
    assert resumed.generation == 3
    while not resumed.done:
        resumed.tell(evaluate(*resumed.ask()))
    resumed.archive.save(tmp_path / "resumed.jsonl")
    assert (tmp_path / "resumed.jsonl").read_bytes() == (tmp_path / "full.jsonl").read_bytes()
    assert [r.top.tolist() for r in resumed.reports] == [r.top.tolist() for r in full.reports]


def test_from_archive_refuses_foreign_or_partial_archives(evaluate) -> None:
    part = _run(SMALL, 9, evaluate, generations=2)
    with pytest.raises(SearchError, match="belongs to another run"):
        NoveltySearch.from_archive(SMALL, 10, part.archive)
    cut = part.archive.copy()
    cut.truncate(30)
    with pytest.raises(SearchError, match="generation 1 is incomplete"):
        NoveltySearch.from_archive(SMALL, 9, cut)
    assert NoveltySearch.from_archive(SMALL, 9, cut, drop_incomplete=True).generation == 1


def test_misuse_is_reported(evaluate) -> None:
    search = NoveltySearch(NoveltyConfig(population=4, generations=1, k=2), 0)
    with pytest.raises(SearchError, match=r"shape \(4, D\)"):
        search.tell(np.zeros((3, 15)))
    search.tell(evaluate(*search.ask()))
    assert search.done
    with pytest.raises(SearchError, match="finished all 1 generations"):
        search.ask()
    with pytest.raises(ConfigError, match="seed must be an integer >= 0"):
        NoveltySearch(SMALL, -1)


def _archive_diversity(search) -> float:
    vectors = search.archive.vectors
    return float(novelty_scores_reference(vectors, np.arange(len(vectors)), 5).mean())


def test_selecting_for_novelty_explores_more_than_selecting_against_it(
    evaluate, monkeypatch
) -> None:
    config = NoveltyConfig(population=30, generations=12, k=5)
    novel = [_archive_diversity(_run(config, s, evaluate)) for s in range(3)]
    import swarmatlas.search.novelty as novelty_module

    breed = novelty_module.next_population
    monkeypatch.setattr(
        novelty_module,
        "next_population",
        lambda rng, idx, scores, **kw: breed(rng, idx, -scores, **kw),
    )
    dull = [_archive_diversity(_run(config, s, evaluate)) for s in range(3)]
    assert np.mean(novel) > 1.2 * np.mean(dull)
