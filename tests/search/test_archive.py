"""Archive columns, JSON-lines format, round trips and clear errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from swarmatlas.genome import random_genomes
from swarmatlas.search.archive import Archive, ArchiveError


def _filled(n: int = 30, dim: int = 4) -> Archive:
    rng = np.random.default_rng(0)
    a = Archive()
    a.append(
        genomes=random_genomes(rng, n),
        seeds=np.arange(n) * 7,
        vectors=rng.normal(size=(n, dim)) / 3.0,
        generation=np.arange(n) // 10,
        novelty=np.where(np.arange(n) % 2 == 0, rng.random(n), np.nan),
    )
    return a


def test_append_grows_columns_and_returns_indices() -> None:
    a = Archive()
    for g in range(5):  # past the initial capacity
        idx = a.append(
            genomes=random_genomes(np.random.default_rng(g), 7),
            seeds=np.arange(7),
            vectors=np.full((7, 3), float(g)),
            generation=g,
        )
        assert idx.tolist() == list(range(7 * g, 7 * g + 7))
    assert len(a) == 35 and a.dim == 3 and a.vectors.shape == (35, 3)
    assert a.generation_indices(2).tolist() == list(range(14, 21))
    assert np.all(a.vectors[14:21] == 2.0)
    assert a[3].novelty is None and a[-1].index == 34


def test_file_format_keys_in_order_and_exact_round_trip(tmp_path) -> None:
    a = _filled()
    a.save(tmp_path / "archive.jsonl")
    text = (tmp_path / "archive.jsonl").read_text()
    lines = text.splitlines()
    assert len(lines) == 30
    first = json.loads(lines[1])
    assert list(first) == ["generation", "genome", "seed", "vector", "novelty"]
    assert first["novelty"] is None and isinstance(first["seed"], int)
    b = Archive.load(tmp_path / "archive.jsonl")
    for col in ("genomes", "seeds", "vectors", "generations"):
        assert np.array_equal(getattr(a, col), getattr(b, col))
    assert np.array_equal(a.novelty, b.novelty, equal_nan=True)
    b.save(tmp_path / "again.jsonl")
    assert (tmp_path / "again.jsonl").read_text() == text


def test_append_to_file_equals_save(tmp_path) -> None:
    a = _filled()
    a.append_to_file(tmp_path / "inc.jsonl", 0)
    a.append(genomes=a.genomes[:3], seeds=a.seeds[:3], vectors=a.vectors[:3], generation=9)
    a.append_to_file(tmp_path / "inc.jsonl", 30)
    a.save(tmp_path / "full.jsonl")
    assert (tmp_path / "inc.jsonl").read_bytes() == (tmp_path / "full.jsonl").read_bytes()


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("{not json", "line 2: not JSON"),
        ('{"generation": 0}', "missing field"),
        (
            '{"generation": -1, "genome": [], "seed": 0, "vector": [1], "novelty": null}',
            "'generation' must be an integer >= 0",
        ),
        (
            '{"generation": 0, "genome": [0.1, 0.2], "seed": 0, "vector": [1], "novelty": null}',
            "'genome' must be a list of 9 numbers",
        ),
        (
            '{"generation": 0, "genome": [0,0,0,0,0,0,0,0,0.5], "seed": 1.5, "vector": [1], '
            '"novelty": null}',
            "'seed' must be an integer",
        ),
        (
            '{"generation": 0, "genome": [0,0,0,0,0,0,0,0,0.5], "seed": 1, "vector": [], '
            '"novelty": null}',
            "'vector' must be a non-empty list",
        ),
        (
            '{"generation": 0, "genome": [2,0,0,0,0,0,0,0,0.5], "seed": 1, "vector": [1], '
            '"novelty": null}',
            r"gene 0 \(vA_l0\)",
        ),
    ],
)
def test_bad_lines_are_reported_with_their_line_number(line: str, message: str) -> None:
    good = next(_filled(1, 1).json_lines())
    with pytest.raises(ArchiveError, match=message):
        Archive.from_json_lines([good, line])


def test_mixed_vector_lengths_and_bad_appends_are_refused() -> None:
    a = _filled(3, 4)
    with pytest.raises(ArchiveError, match="length 5, the archive holds 4"):
        a.append(genomes=a.genomes, seeds=a.seeds, vectors=np.zeros((3, 5)), generation=0)
    with pytest.raises(ArchiveError, match="finite"):
        a.append(genomes=a.genomes, seeds=a.seeds, vectors=np.full((3, 4), np.nan), generation=0)
    with pytest.raises(ArchiveError, match="seeds must be 3 integers"):
        a.append(genomes=a.genomes, seeds=np.zeros(3), vectors=np.zeros((3, 4)), generation=0)
    lines = list(_filled(2, 3).json_lines()) + list(_filled(1, 2).json_lines())
    with pytest.raises(ArchiveError, match="different lengths"):
        Archive.from_json_lines(lines)
