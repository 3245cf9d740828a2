"""The order each participant does the conditions in: fixed, or a balanced Latin square.

A balanced Latin square (Williams, 1949) of n conditions has each condition once in every
position of every row and, for even n, each condition directly followed by every other one
exactly once over the rows; for odd n the square is followed by its mirror image (2n rows),
which restores that balance. Participant k (0-based) follows row k mod the number of rows, so
any multiple of the row count is exactly counterbalanced.
"""

from __future__ import annotations


def balanced_latin_square(n: int) -> list[list[int]]:
    """The rows of a balanced Latin square of conditions 0..n-1 (n rows, 2n for odd n).

    The first row is 0, 1, n-1, 2, n-2, ...; row r adds r (mod n) to every entry.
    """
    if n < 1:
        raise ValueError(f"a Latin square needs at least one condition, got {n}")
    first = [0 if j == 0 else (j + 1) // 2 if j % 2 else n - j // 2 for j in range(n)]
    rows = [[(c + r) % n for c in first] for r in range(n)]
    if n % 2:
        rows += [list(reversed(row)) for row in rows]
    return rows


def participant_order(order: str, n_conditions: int, number: int) -> list[int]:
    """The conditions participant ``number`` does, in order."""
    if order == "fixed":
        return list(range(n_conditions))
    if order == "counterbalanced":
        rows = balanced_latin_square(n_conditions)
        return rows[number % len(rows)]
    raise ValueError(f"order must be fixed or counterbalanced, got {order!r}")
