"""Every preset: its layout, counts that add up, JSON that round-trips, an immutable value."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from swarmatlas.capability import (
    GECCO_ANGLES,
    HOMOGENEOUS_EXAMPLES,
    PRESETS,
    CapabilityModel,
    SensorSpec,
    get_model,
    load_model,
    model_names,
)
from swarmatlas.genome import MAX_AGENTS, GenomeError

NAMES = list(PRESETS)


def test_the_presets_are_the_issues():
    assert model_names()[0] == "paper"
    assert set(NAMES) == {
        "paper", "homogeneous", "three-types", "four-types", "two-sensor", "fov-noisy", "large"
    }  # fmt: skip
    assert [PRESETS[n].n_types for n in NAMES] == [2, 1, 3, 4, 1, 2, 2]
    assert PRESETS["large"].n_agents >= 96
    assert all(PRESETS[n].n_agents == 24 for n in NAMES if n != "large")


@pytest.mark.parametrize("name", NAMES)
def test_layout_length_and_names(name):
    m = PRESETS[name]
    s = 2 ** len(m.sensors)
    assert m.n_sensor_states == s
    assert m.genome_length == m.n_types * s * 2 + m.n_types - 1 + len(m.angle_genes)
    assert len(m.gene_names) == m.genome_length == len(set(m.gene_names))


def test_generic_gene_names():
    names = PRESETS["three-types"].gene_names
    assert names[:4] == ("t0_s0_left", "t0_s0_right", "t0_s1_left", "t0_s1_right")
    assert names[-2:] == ("t0_fraction", "t1_fraction")
    assert PRESETS["two-sensor"].gene_names[-1] == "sensor1_angle"
    assert PRESETS["two-sensor"].gene_names[6] == "t0_s3_left"  # both sensors on


@pytest.mark.parametrize("name", NAMES)
def test_counts_are_whole_positive_and_add_up_for_random_genomes(name):
    m = PRESETS[name]
    g = m.random_genomes(np.random.default_rng(11), 500)
    assert g.shape == (500, m.genome_length)
    counts = m.counts_batch(g)
    assert counts.shape == (500, m.n_types) and counts.dtype == np.int64
    assert (counts.sum(axis=1) == m.n_agents).all() and (counts >= 1).all()
    for row, c in zip(g[:50], counts[:50], strict=True):
        assert m.counts(row).tolist() == c.tolist()
        t = m.types(row)
        assert t.shape == (m.n_agents,) and t.dtype == np.int8
        assert np.bincount(t, minlength=m.n_types).tolist() == c.tolist()
        assert (np.diff(t) >= 0).all()  # type 0 first, then 1, ...


@pytest.mark.parametrize("name", NAMES)
def test_counts_add_up_for_any_valid_fractions(name):
    m = PRESETS[name]
    rng = np.random.default_rng(5)
    for _ in range(300):
        g = m.random_genomes(rng, 1)[0]
        if m.n_types > 1:  # any fractions in (0, 1) adding to less than 1, rounding or not
            f = rng.dirichlet(np.ones(m.n_types))[:-1]
            g[m.n_wheel_genes : m.n_wheel_genes + m.n_types - 1] = np.clip(f, 1e-9, None)
        c = m.counts(g)
        assert c.sum() == m.n_agents and c.min() >= 1


@pytest.mark.parametrize("name", NAMES)
def test_every_split_of_the_domain_round_trips_through_its_genes(name):
    m = PRESETS[name]
    g = m.random_genomes(np.random.default_rng(0), 1)[0]
    for split in m.splits:
        g[m.n_wheel_genes : m.n_wheel_genes + m.n_types - 1] = m.split_genes(split)
        assert tuple(m.counts(g)) == split


@pytest.mark.parametrize("name", NAMES)
def test_random_genomes_stay_in_the_domain_and_cover_it(name):
    m = PRESETS[name]
    g = m.random_genomes(np.random.default_rng(1), 4000)
    wheel = g[:, : m.n_wheel_genes]
    assert set(np.unique(wheel)) == set(m.wheel_values)
    assert {tuple(c) for c in m.counts_batch(g)} == set(m.splits)
    if m.angle_genes:
        assert set(np.unique(g[:, -1])) == set(m.angle_values)
    m.validate_genomes(g)  # every draw is valid
    again = m.random_genomes(np.random.default_rng(1), 4000)
    assert again.tobytes() == g.tobytes()


def test_three_and_four_types_splits_are_multiples_of_four():
    for name, m_types in (("three-types", 3), ("four-types", 4)):
        splits = PRESETS[name].splits
        assert len(splits) == 10 and all(len(s) == m_types for s in splits)
        assert all(c % 4 == 0 for s in splits for c in s)
    assert PRESETS["three-types"].splits[4] == (8, 8, 8)


def test_two_sensor_is_gecco_2023():
    m = PRESETS["two-sensor"]
    assert m.genome_length == 9 and m.n_types == 1 and m.angle_genes == (1,)
    assert len(GECCO_ANGLES) == 15
    assert GECCO_ANGLES[0] == pytest.approx(-7 * math.pi / 8)
    assert GECCO_ANGLES[7] == 0.0
    g = [0.0] * 8 + [GECCO_ANGLES[3]]
    assert m.sensor_angles(g).tolist() == [0.0, GECCO_ANGLES[3]]
    assert m.controllers(g).shape == (1, 4, 2)
    with pytest.raises(GenomeError, match=r"gene 8 \(sensor1_angle\)"):
        m.validate_genome([0.0] * 8 + [3.0])


def test_fov_noisy_uses_the_authors_noise():
    (s,) = PRESETS["fov-noisy"].sensors
    assert (s.kind, s.half_angle, s.range) == ("fov", 0.12, 300.0)
    assert (s.false_positive, s.false_negative) == (0.1, 0.05) and s.is_noisy


@pytest.mark.parametrize("label", list(HOMOGENEOUS_EXAMPLES))
def test_homogeneous_examples_run_on_the_homogeneous_model(label):
    m = get_model("homogeneous")
    g = m.validate_genome(HOMOGENEOUS_EXAMPLES[label])
    assert m.controllers(g).shape == (1, 2, 2)
    assert m.types(g).tolist() == [0] * 24


@pytest.mark.parametrize("name", NAMES)
def test_every_preset_round_trips_through_json_text(name):
    m = PRESETS[name]
    text = json.dumps(m.to_json(), allow_nan=False)
    back = CapabilityModel.from_json(json.loads(text))
    assert back == m and hash(back) == hash(m) and back.digest() == m.digest()


@pytest.mark.parametrize("name", NAMES)
def test_a_model_file_loads(tmp_path, name):
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(PRESETS[name].to_json()))
    assert load_model(str(path)) == PRESETS[name]
    assert load_model(path) == PRESETS[name]
    assert load_model(name) is PRESETS[name]


def test_models_are_immutable_and_hashable():
    m = PRESETS["three-types"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.n_agents = 30  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.sensors[0].range = 3.0  # type: ignore[misc]
    assert isinstance(m.splits, tuple) and isinstance(m.wheel_values, tuple)
    table = {p: name for name, p in PRESETS.items()}
    assert len(table) == len(PRESETS)  # distinct values, usable as keys
    assert table[CapabilityModel.from_json(m.to_json())] == "three-types"


def test_the_digest_ignores_the_label_only():
    m = PRESETS["paper"]
    assert dataclasses.replace(m, name="x").digest() == m.digest()
    assert dataclasses.replace(m, n_agents=24, world=499.0).digest() != m.digest()
    assert len({p.digest() for p in PRESETS.values()}) == len(PRESETS)


def test_a_model_may_be_as_large_as_the_simulator_allows():
    big = CapabilityModel(name="max", n_types=4, n_agents=MAX_AGENTS, splits=((50,) * 4,))
    assert big.counts(big.random_genomes(np.random.default_rng(0), 1)[0]).sum() == MAX_AGENTS
    one = SensorSpec(kind="fov", half_angle=math.pi, sees=0)
    assert CapabilityModel(name="s", n_types=1, n_agents=2, splits=((2,),), sensors=(one,))


@pytest.mark.parametrize("name", NAMES)
def test_batch_helpers_equal_the_single_genome_ones(name):
    m = PRESETS[name]
    g = m.random_genomes(np.random.default_rng(9), 20)
    c, a = m.controllers_batch(g), m.sensor_angles_batch(g)
    assert c.shape == (20, m.n_types, m.n_sensor_states, 2)
    assert a.shape == (20, len(m.sensors))
    for b in range(20):
        assert c[b].tobytes() == m.controllers(g[b]).tobytes()
        assert a[b].tobytes() == m.sensor_angles(g[b]).tobytes()


def test_lists_given_in_python_become_tuples():
    m = CapabilityModel(
        name="lists", n_types=2, n_agents=24, splits=[[12, 12], [8, 16]],  # type: ignore[arg-type]
        wheel_values=[-1.0, 0.0, 1.0],  # type: ignore[arg-type]
    )  # fmt: skip
    assert m.splits == ((12, 12), (8, 16)) and m.wheel_values == (-1.0, 0.0, 1.0)
    assert hash(m) == hash(CapabilityModel.from_json(m.to_json()))
