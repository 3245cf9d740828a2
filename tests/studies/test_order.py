"""The order of conditions: fixed, or rows of a balanced Latin square (Williams)."""

from __future__ import annotations

import itertools

import pytest

from swarmatlas.studies.order import balanced_latin_square, participant_order


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 7])
def test_each_condition_comes_once_in_every_row_and_equally_often_in_every_position(n: int) -> None:
    rows = balanced_latin_square(n)
    assert len(rows) == (n if n % 2 == 0 else 2 * n)
    for row in rows:
        assert sorted(row) == list(range(n))
    for position in range(n):
        counts = [sum(1 for row in rows if row[position] == c) for c in range(n)]
        assert len(set(counts)) == 1, (position, counts)


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_every_condition_directly_follows_every_other_equally_often(n: int) -> None:
    rows = balanced_latin_square(n)
    pairs = [(row[i], row[i + 1]) for row in rows for i in range(n - 1)]
    counts = {p: pairs.count(p) for p in itertools.permutations(range(n), 2)}
    assert len(set(counts.values())) == 1, counts


def test_participants_take_the_rows_in_turn() -> None:
    assert [participant_order("counterbalanced", 2, k) for k in range(4)] == [
        [0, 1],
        [1, 0],
        [0, 1],
        [1, 0],
    ]
    assert participant_order("counterbalanced", 4, 0) == [0, 1, 3, 2]
    assert participant_order("fixed", 3, 7) == [0, 1, 2]
    with pytest.raises(ValueError, match="fixed or counterbalanced"):
        participant_order("random", 2, 0)
    with pytest.raises(ValueError, match="at least one"):
        balanced_latin_square(0)
