"""How good each representation is: the figures ``benchmarks/bench_representations.py`` measured.

The benchmark writes the package data file ``data/representation_quality.json``::

    {"format": 1, "benchmark": "...", "test_set": "...", "representations": {
        "<name>": {"dim": int, "nn1_accuracy": float, "triplet_accuracy": float,
                   "behaviours": 23, "seeds": 10, "command": "...", "date": "YYYY-MM-DD",
                   "load_average_1min": float, "note": str | absent}, ...}}

:func:`quality` reads one entry, so the app can say next to a representation's name how well it
separates the paper's behaviours. Nothing is measured here.
"""

from __future__ import annotations

import json
from functools import cache
from importlib import resources
from typing import Any

QUALITY_FILE = "data/representation_quality.json"


@cache
def _table() -> dict[str, dict[str, Any]]:
    try:
        text = resources.files("swarmatlas").joinpath(QUALITY_FILE).read_text("utf-8")
    except FileNotFoundError:
        return {}
    rows = json.loads(text).get("representations", {})
    return {str(k): dict(v) for k, v in rows.items()}


def quality(name: str) -> dict[str, Any] | None:
    """The benchmark's figures for representation ``name``, or None when it was not measured.

    Returns:
        A copy of the entry: ``nn1_accuracy`` (leave-one-out 1-nearest-neighbour accuracy of
        naming the gallery behaviour, chance 1/23), ``triplet_accuracy`` (share of
        same-behaviour-other-seed vs other-behaviour triplets ranked right), ``dim``,
        ``behaviours``, ``seeds``, ``command``, ``date`` and, when set, ``note``.
    """
    row = _table().get(name)
    return None if row is None else dict(row)


def quality_table() -> dict[str, dict[str, Any]]:
    """Every measured representation's entry (copies), by name."""
    return {k: dict(v) for k, v in _table().items()}


def clear_cache() -> None:
    """Forget the file's contents (after the benchmark rewrote it in the same process)."""
    _table.cache_clear()
