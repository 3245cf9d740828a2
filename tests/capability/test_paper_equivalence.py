"""The paper preset is today's genome.py, function by function and byte by byte."""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarmatlas import genome as today
from swarmatlas.capability import PAPER_MODEL, PRESETS, CapabilityModel, get_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError

PAPER = get_model("paper")


def _outcome(fn, g):
    try:
        return ("ok", fn(g).tobytes())
    except GenomeError as exc:
        return ("error", str(exc))


def _candidate_genomes() -> list[object]:
    """Good genomes, and every way validate_genome rejects one."""
    rng = np.random.default_rng(7)
    good = [list(row) for row in today.random_genomes(rng, 40)]
    cont = [list(row) for row in rng.uniform(-1, 1, size=(40, 9))]
    for row in cont:
        row[8] = abs(row[8]) % 1 or 0.5
    bad: list[object] = [
        [0.0] * 8,
        [0.0] * 10,
        [[0.0] * 9],
        "not numbers",
        [0.0] * 8 + [0.0],
        [0.0] * 8 + [1.0],
        [0.0] * 8 + [-0.2],
        [0.0] * 8 + [math.nan],
        [math.inf] + [0.0] * 7 + [0.5],
        [0.0, 1.01] + [0.0] * 6 + [0.5],
        [0.0] * 7 + [-1.5, 0.5],
        [1.0, -1.0] * 4 + [1 / 24],
        [1.0, -1.0] * 4 + [23 / 24],
        [0.0] * 8 + [0.999999],
        [0.0] * 8 + [1e-9],
        [0.0] * 8 + [0.5 / 24],  # rounds to 0 agents: clamped to 1
        [0.0] * 8 + [12.5 / 24],  # half: rounds to even
        [0.0] * 8 + [13.5 / 24],
    ]
    return good + cont + bad


def test_gene_names_and_length_are_todays():
    assert PAPER.gene_names == today.GENE_NAMES
    assert PAPER.genome_length == today.GENOME_LENGTH == 9
    assert PAPER.n_wheel_genes == today.N_VELOCITY_GENES


def test_domains_are_todays():
    assert np.array(PAPER.wheel_values).tobytes() == today.VELOCITY_DOMAIN.tobytes()
    fractions = np.array([s[0] for s in PAPER.splits], dtype=np.float64) / PAPER.n_agents
    assert fractions.tobytes() == today.ETA_DOMAIN.tobytes()
    assert PAPER.n_agents == today.DEFAULT_AGENTS and PAPER.world == 500.0


def test_validate_accepts_and_rejects_exactly_as_today():
    for g in _candidate_genomes():
        assert _outcome(PAPER.validate_genome, g) == _outcome(today.validate_genome, g), g


def test_validate_many_names_the_genome_as_today():
    rows = [[0.0] * 8 + [0.5], [0.0] * 8 + [1.5]]
    with pytest.raises(GenomeError) as new:
        PAPER.validate_genomes(rows)
    with pytest.raises(GenomeError) as old:
        today.validate_genomes(rows)
    assert str(new.value) == str(old.value)
    assert "genome 1" in str(new.value) and "eta" in str(new.value)


def test_counts_and_types_are_todays_for_every_eta():
    for g in _candidate_genomes():
        try:
            valid = today.validate_genome(g)  # type: ignore[arg-type]
        except GenomeError:
            continue
        for n in (2, 3, 24, 25, 96, 200):
            model = (
                PAPER
                if n == 24
                else CapabilityModel(name="p", n_types=2, n_agents=n, splits=((1, n - 1),))
            )
            assert tuple(model.counts(valid)) == today.agent_counts(valid[8], n)
            assert model.types(valid).tobytes() == today.agent_types(valid[8], n).tobytes()
            assert model.types(valid).dtype == np.int8


def test_controllers_are_the_kernels_layout():
    g = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.5])
    c = PAPER.controllers(g)
    assert c.shape == (2, 2, 2) and c.dtype == np.float64
    # today the simulator reshapes genes 0..7 into (2 types, 4) = (l0, r0, l1, r1) per type
    assert c.reshape(2, 4).tobytes() == g[:8].reshape(2, 4).tobytes()
    assert c[1, 1, 0] == 0.7  # type B, sensor on, left wheel


@pytest.mark.parametrize("seed", [0, 1, 42, 2026])
@pytest.mark.parametrize("n", [0, 1, 7, 100])
def test_random_genomes_are_byte_identical(seed, n):
    new = PAPER.random_genomes(np.random.default_rng(seed), n)
    old = today.random_genomes(np.random.default_rng(seed), n)
    assert new.shape == old.shape == (n, 9)
    assert new.tobytes() == old.tobytes()


def test_the_generator_is_left_where_today_leaves_it():
    a, b = np.random.default_rng(3), np.random.default_rng(3)
    PAPER.random_genomes(a, 5)
    today.random_genomes(b, 5)
    assert a.integers(0, 2**62) == b.integers(0, 2**62)


def test_only_the_papers_model_is_the_paper():
    assert PAPER is PAPER_MODEL and PAPER.is_paper
    assert [name for name, m in PRESETS.items() if m.is_paper] == ["paper"]
    renamed = PAPER_MODEL.from_json({**PAPER_MODEL.to_json(), "name": "mine"})
    assert renamed.is_paper  # the label is not the physics
    changed = PAPER_MODEL.from_json({**PAPER_MODEL.to_json(), "world": 400.0})
    assert not changed.is_paper


def test_genome_error_is_an_invalid_input():
    with pytest.raises(InvalidInputError):
        PAPER.validate_genome([0.0] * 9)
