"""Novelty search, random archives, HIL-Rand and archives in a capability model's domain.

Vectors come from a deterministic stand-in (no simulation); the worker-process runs are in
test_model_search_workers.py.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from swarmatlas.capability import PAPER_MODEL, get_model
from swarmatlas.genome import GenomeError, random_genomes
from swarmatlas.search import operators
from swarmatlas.search.archive import Archive, ArchiveError
from swarmatlas.search.base import ConfigError, SearchError
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.search.random_archive import RandomSearch, hil_rand_sequence, random_samples
from swarmatlas.search.space import IndexSpace

MODELS = ["homogeneous", "three-types", "four-types", "two-sensor", "fov-noisy", "large"]


def fake_vectors(genomes: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """``(B, L) -> (B, 5)``: smooth in the genes, so novelty has something to rank."""
    g = np.asarray(genomes, dtype=np.float64)
    w = np.random.default_rng(g.shape[1]).normal(size=(g.shape[1], 5))
    return np.sin(g @ w) + (seeds % 100)[:, None] * 1e-4


def in_domain(model, genomes: np.ndarray) -> bool:
    """Every wheel gene a value of wheel_values, the counts a split, each angle an angle value."""
    w = model.n_wheel_genes
    wheel = np.isclose(genomes[:, :w, None], np.asarray(model.wheel_values)).any(axis=2).all()
    splits = all(tuple(c) in model.splits for c in model.counts_batch(genomes))
    angles = True
    if model.angle_genes:
        tail = genomes[:, w + model.n_split_genes :, None]
        angles = bool(np.isclose(tail, np.asarray(model.angle_values)).any(axis=2).all())
    return bool(wheel) and splits and angles


def run(config: NoveltyConfig, seed: int) -> NoveltySearch:
    search = NoveltySearch(config, seed)
    while not search.done:
        search.tell(fake_vectors(*search.ask()))
    return search


@pytest.mark.parametrize("name", MODELS)
def test_index_space_round_trips_the_models_random_genomes(name) -> None:
    model = get_model(name)
    space = IndexSpace(model)
    g = model.random_genomes(np.random.default_rng(3), 50)
    idx = space.to_indices(g)
    split = 1 if model.n_types > 1 else 0
    assert idx.shape == (50, model.n_wheel_genes + split + len(model.angle_genes))
    assert (idx >= 0).all() and (idx < space.sizes).all()
    assert np.array_equal(space.from_indices(idx), g)


def test_the_paper_index_space_is_the_operators_own() -> None:
    space = IndexSpace(PAPER_MODEL)
    g = random_genomes(np.random.default_rng(1), 20)
    assert np.array_equal(space.to_indices(g), operators.to_indices(g))
    assert np.array_equal(space.sizes, operators.DOMAIN_SIZES)


def test_index_space_errors_name_the_gene() -> None:
    model = get_model("three-types")
    space = IndexSpace(model)
    g = model.random_genomes(np.random.default_rng(0), 2)
    off = g.copy()
    off[1, 3] = 0.05
    with pytest.raises(GenomeError, match=r"genome 1: gene 3 \(t0_s1_right\) = 0.05"):
        space.to_indices(off)
    other = g.copy()
    other[0, 12:14] = [2 / 24, 2 / 24]  # counts (2, 2, 20): valid, but not a search split
    with pytest.raises(GenomeError, match=r"genome 0: split genes from t0_fraction.*\(2, 2, 20\)"):
        space.to_indices(other)
    with pytest.raises(GenomeError, match=r"shape \(B, 14\)"):
        space.to_indices(g[:, :9])


@pytest.mark.parametrize("name", ["three-types", "two-sensor", "homogeneous", "large"])
def test_a_search_stays_in_the_models_domain_and_is_deterministic(name) -> None:
    model = get_model(name)
    cfg = NoveltyConfig(population=10, generations=4, k=3, model=name)
    a, b = run(cfg, 5), run(cfg, 5)
    assert a.archive.model == model and a.archive.genomes.shape == (40, model.genome_length)
    assert in_domain(model, a.archive.genomes)
    assert "".join(a.archive.json_lines()) == "".join(b.archive.json_lines())
    assert len({tuple(r) for r in a.archive.genomes}) > 10  # breeding moves it
    assert cfg.n_agents == model.n_agents


def test_mutation_steps_within_bounds_with_wrap_around() -> None:
    model = get_model("two-sensor")
    space = IndexSpace(model)
    bounds = space.bounds(4, 2)
    assert bounds.tolist() == [4] * 8 + [4]  # angle genes take the wheel bound
    idx = space.to_indices(model.random_genomes(np.random.default_rng(0), 200))
    out = operators.mutate(np.random.default_rng(1), idx, 1.0, sizes=space.sizes, bounds=bounds)
    step = (out - idx) % space.sizes
    moved = np.minimum(step, space.sizes - step)
    assert (moved >= 1).all() and (moved <= bounds).all()
    one_split = IndexSpace(get_model("homogeneous"))
    assert one_split.bounds(4, 2).tolist() == [4, 4, 4, 4]


def test_crossover_cuts_within_the_genome_length() -> None:
    a, b = np.zeros(13, dtype=np.int64), np.ones(13, dtype=np.int64)
    cuts = set()
    rng = np.random.default_rng(0)
    for _ in range(400):
        c1, c2 = operators.crossover(rng, a, b, 1.0)
        cut = int(np.argmax(c1))
        assert c1[:cut].sum() == 0 and (c1[cut:] == 1).all() and np.array_equal(c2, 1 - c1)
        cuts.add(cut)
    assert cuts == set(range(1, 12))


def test_config_json_names_the_model_only_when_not_the_papers() -> None:
    assert "model" not in NoveltyConfig().to_dict()
    cfg = NoveltyConfig(model="three-types", population=4, top=2)
    data = json.loads(json.dumps(cfg.to_dict()))
    assert data["model"] == "three-types"
    assert NoveltyConfig.from_dict(data) == cfg
    own = get_model("three-types").to_json() | {"name": "my-three"}
    mine = NoveltyConfig.from_dict({"model": own})
    assert mine.to_dict()["model"] == own and mine.model.name == "my-three"
    assert NoveltyConfig(model="large").n_agents == 96


@pytest.mark.parametrize(
    ("settings", "field", "match"),
    [
        ({"model": "nope"}, "model", "presets are paper"),
        ({"model": get_model("three-types").to_json() | {"n_types": 9}}, "model.n_types", "1 to 4"),
        ({"model": "large", "n_agents": 50}, "n_agents", "N = 96"),
        ({"model": "three-types", "representation": "learned-aware"}, "representation", "2 types"),
        ({"model": "three-types", "velocity_step_bound": 21}, "velocity_step_bound", "in"),
    ],
)
def test_bad_model_settings_name_the_field(settings, field, match) -> None:
    with pytest.raises(ConfigError, match=match) as exc:
        NoveltyConfig.from_dict(settings)
    assert exc.value.field is not None and exc.value.field.startswith(field)


def test_archive_files_name_a_models_header_and_load_back(tmp_path) -> None:
    model = get_model("three-types")
    search = run(NoveltyConfig(population=6, generations=2, k=3, top=2, model=model), 1)
    path = tmp_path / "archive.jsonl"
    search.archive.save(path)
    lines = path.read_text().splitlines()
    assert json.loads(lines[0]) == {"model": "three-types"} and len(lines) == 13
    loaded = Archive.load(path)
    assert loaded.model == model and np.array_equal(loaded.genomes, search.archive.genomes)
    assert "".join(loaded.json_lines()) == "".join(search.archive.json_lines())
    with pytest.raises(ArchiveError, match="model 'three-types', not of 'paper'"):
        Archive.load(path, model=PAPER_MODEL)
    again = tmp_path / "appended.jsonl"
    search.archive.append_to_file(again, 0)
    assert again.read_text() == path.read_text()
    paper = run(NoveltyConfig(population=4, generations=1, k=2, top=2), 1).archive
    paper.save(tmp_path / "paper.jsonl")
    assert (tmp_path / "paper.jsonl").read_text().startswith('{"generation": 0')
    assert Archive.load(tmp_path / "paper.jsonl").model == PAPER_MODEL


def test_an_archive_refuses_genomes_of_another_length_and_a_search_another_model() -> None:
    archive = Archive(model=get_model("homogeneous"))
    with pytest.raises(ArchiveError, match=r"shape \(B, 4\) \(model 'homogeneous'\)"):
        archive.append(
            genomes=np.zeros((1, 9)), seeds=np.array([0]), vectors=np.zeros((1, 5)), generation=0
        )
    three = run(NoveltyConfig(population=4, generations=2, k=2, top=2, model="three-types"), 2)
    with pytest.raises(SearchError, match="model 'three-types', the search is of 'four-types'"):
        NoveltySearch.from_archive(
            NoveltyConfig(population=4, generations=2, k=2, top=2, model="four-types"),
            2,
            three.archive,
        )
    back = NoveltySearch.from_archive(three.config, 2, three.archive)
    assert back.done and back.archive.model == three.archive.model


@pytest.mark.parametrize("name", ["three-types", "two-sensor"])
def test_random_archives_and_hil_rand_draw_the_models_genomes(name) -> None:
    model = get_model(name)
    g, s = random_samples(3, 250, model=model)
    assert g.shape == (250, model.genome_length) and in_domain(model, g)
    head, _ = random_samples(3, 120, model=model)
    assert np.array_equal(head, g[:120])  # any prefix is the same
    h, hs = hil_rand_sequence(3, 150, model=model)
    assert h.shape == (150, model.genome_length) and in_domain(model, h)
    assert not np.array_equal(h[:100], g[:100])  # HIL-Rand has its own draws
    paper_g, paper_s = random_samples(3, 250)
    assert paper_g.shape == (250, 9) and np.array_equal(paper_s, s)
    search = RandomSearch(3, 130, model=model)
    while not search.done:
        search.tell(fake_vectors(*search.ask()))
    assert search.archive.model == model and np.array_equal(search.archive.genomes, g[:130])
    resumed = RandomSearch.from_archive(3, 130, search.archive)
    assert resumed.done and resumed.model == model
    with pytest.raises(SearchError, match="not of 'paper'"):
        RandomSearch.from_archive(3, 130, search.archive, model=PAPER_MODEL)
