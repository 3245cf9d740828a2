"""The genome: domains, validation, parsing the paper's notation, agent counts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarmatlas.genome import (
    ETA_DOMAIN,
    VELOCITY_DOMAIN,
    GenomeError,
    agent_counts,
    agent_types,
    domain_index,
    format_genome,
    parse_genome,
    random_genomes,
    validate_genome,
)


def test_domains_are_the_papers():
    assert VELOCITY_DOMAIN.size == 21
    assert VELOCITY_DOMAIN[0] == -1.0 and VELOCITY_DOMAIN[-1] == 1.0
    assert VELOCITY_DOMAIN[10] == 0.0 and VELOCITY_DOMAIN[11] == 0.1
    assert list(ETA_DOMAIN * 24) == [12, 8, 6, 3, 1]  # the order mutation steps along


@pytest.mark.parametrize(
    ("eta", "expected"),
    [
        (12 / 24, (12, 12)),
        (8 / 24, (8, 16)),
        (6 / 24, (6, 18)),
        (3 / 24, (3, 21)),
        (1 / 24, (1, 23)),
        (4 / 24, (4, 20)),
        (0.01, (1, 23)),
        (0.99, (23, 1)),
        (0.7, (17, 7)),
    ],
)
def test_agent_counts_always_sum_to_n_with_at_least_one_of_each(eta, expected):
    assert agent_counts(eta, 24) == expected
    for n in (2, 3, 24, 30, 31):
        a, b = agent_counts(eta, n)
        assert a + b == n and a >= 1 and b >= 1


def test_agent_types_put_type_a_first():
    t = agent_types(8 / 24, 24)
    assert t.tolist() == [0] * 8 + [1] * 16


@pytest.mark.parametrize(
    ("genome", "message"),
    [
        ([0.1] * 8, "exactly 9 genes"),
        ([0.1] * 10, "exactly 9 genes"),
        ([0, 0, math.nan, 0, 0, 0, 0, 0, 0.5], r"gene 2 \(vA_l1\) must be a finite"),
        ([0, 0, 0, 0, 0, math.inf, 0, 0, 0.5], r"gene 5 \(vB_r0\) must be a finite"),
        ([0, 0, 0, 0, 0, 0, 0, -1.01, 0.5], r"gene 7 \(vB_r1\) is a wheel velocity in \[-1, 1\]"),
        ([0, 0, 0, 0, 0, 0, 0, 0, 0.0], r"eta\) is the type-A fraction in \(0, 1\)"),
        ([0, 0, 0, 0, 0, 0, 0, 0, 1.0], r"\(0, 1\)"),
        (["a"] * 9, "must be 9 numbers"),
    ],
)
def test_invalid_genomes_are_refused_naming_the_gene(genome, message):
    with pytest.raises(GenomeError, match=message):
        validate_genome(genome)


def test_parse_accepts_the_papers_notation_and_plain_lists():
    g = parse_genome("[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 8/24]")
    assert g.tolist()[:8] == [0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5]
    assert g[8] == 8 / 24
    assert parse_genome("0,0.5,0.6,-0.1,0.3,0.7,0.6,0,0.25").tolist()[-1] == 0.25
    assert parse_genome("-0.9 -0.8 -0.8 -1. -0.6 -1. 0.9 -0.7 6/24")[3] == -1.0
    with pytest.raises(GenomeError, match="not a number"):
        parse_genome("[0.5, x, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 8/24]")
    with pytest.raises(GenomeError, match="division by zero"):
        parse_genome("0,0,0,0,0,0,0,0,1/0")


def test_format_round_trips_through_parse():
    g = [0.0, 0.5, 0.6, -0.1, 0.3, 0.7, 0.6, 0.0, 8 / 24]
    text = format_genome(g)
    assert text == "[0.0, 0.5, 0.6, -0.1, 0.3, 0.7, 0.6, 0.0, 8/24]"
    np.testing.assert_allclose(parse_genome(text), g)


def test_random_genomes_come_from_the_discrete_domain_and_follow_the_seed():
    a = random_genomes(np.random.default_rng(5), 200)
    b = random_genomes(np.random.default_rng(5), 200)
    assert np.array_equal(a, b)
    for row in a:
        assert all(domain_index(v, VELOCITY_DOMAIN) >= 0 for v in row[:8])
        assert domain_index(row[8], ETA_DOMAIN) >= 0
    # all 21 velocity values and all 5 etas appear
    assert len(np.unique(a[:, :8])) == 21 and len(np.unique(a[:, 8])) == 5
