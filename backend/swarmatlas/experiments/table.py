"""The paper's Table I from the labels people gave the sweep's sessions.

Rows: (NS | Random) x (agnostic | aware); columns: representation family (hand-crafted,
learned, ResNet18) x clustering method (the paper's three, then ``guided`` when the sweep ran
it). Each cell is the number of distinct labels saved from
that cell's sessions, as mean and standard error over the seeds (SE = sample std / sqrt(n);
0 with one seed). A session with no saved label yet is "unlabelled" and left out of its cell
(``n`` says how many seeds a cell has; ``unlabelled_sessions`` lists the sessions left to label).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from sqlalchemy.engine import Engine
from sqlmodel import Session

from swarmatlas.clustering import METHODS
from swarmatlas.clustering.exemplars import EXTRA_METHODS
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies

#: The paper's columns; a family beyond them (``ssl``) gets its columns when the sweep ran it.
FAMILIES: tuple[str, ...] = ("handcrafted", "learned", "resnet")
FAMILY_TITLES = {
    "handcrafted": "Hand-crafted",
    "learned": "Learned",
    "resnet": "ResNet18",
    "ssl": "Self-supervised",
}
ROWS: tuple[tuple[str, bool], ...] = (
    ("novelty", False),
    ("novelty", True),
    ("random", False),
    ("random", True),
)
ROW_TITLES = {"novelty": "NS", "random": "Random"}


@dataclass(frozen=True)
class Cell:
    """Distinct-behaviour counts of one cell over its labelled seeds."""

    counts: tuple[int, ...]
    sessions: tuple[int, ...]
    unlabelled: int
    pending: tuple[int, ...] = ()  # the unlabelled sessions' ids

    @property
    def n(self) -> int:
        return len(self.counts)

    @property
    def mean(self) -> float | None:
        return sum(self.counts) / self.n if self.n else None

    @property
    def se(self) -> float | None:
        if not self.n:
            return None
        if self.n == 1:
            return 0.0
        m = sum(self.counts) / self.n
        var = sum((c - m) ** 2 for c in self.counts) / (self.n - 1)
        return math.sqrt(var / self.n)

    def to_json(self) -> dict[str, Any]:
        return {
            "counts": list(self.counts),
            "sessions": list(self.sessions),
            "n": self.n,
            "mean": self.mean,
            "se": self.se,
            "unlabelled": self.unlabelled,
            "unlabelled_sessions": list(self.pending),
        }


def sweep_table(engine: Engine) -> dict[str, Any]:
    """The table as JSON: ``{"rows": [...], "columns": [...], "cells": {row: {col: cell}}}``."""
    found: dict[tuple[str, bool, str, str], tuple[list[int], list[int], list[int]]] = {}
    with Session(engine) as db:
        for row in session_rows.list_session_rows(db):
            sweep = (row.params or {}).get("sweep")
            if row.mode != "automated" or not isinstance(sweep, dict) or row.id is None:
                continue
            key = (sweep["source"], bool(sweep["aware"]), sweep["family"], sweep["method"])
            counts, ids, pending = found.setdefault(key, ([], [], []))
            labels = taxonomies.distinct_labels(db, session_id=row.id)
            if labels:  # labelled at all, even if only "Random"
                counts.append(taxonomies.discovery_count(labels))
                ids.append(row.id)
            else:
                pending.append(row.id)
    extra = sorted({fam for _, _, fam, _ in found} - set(FAMILIES))
    ran = {m for _, _, _, m in found}
    methods = (*METHODS, *(m for m in EXTRA_METHODS if m in ran))
    columns = [
        (f, m, f"{FAMILY_TITLES.get(f, f)} {m}") for f in (*FAMILIES, *extra) for m in methods
    ]
    rows = [(s, a, f"{ROW_TITLES[s]} {'aware' if a else 'agnostic'}") for s, a in ROWS]
    cells: dict[str, dict[str, Any]] = {}
    for source, aware, rtitle in rows:
        cells[rtitle] = {}
        for fam, method, ctitle in columns:
            counts, ids, pending = found.get((source, aware, fam, method), ([], [], []))
            cell = Cell(tuple(counts), tuple(ids), len(pending), tuple(pending))
            cells[rtitle][ctitle] = cell.to_json()
    return {
        "rows": [{"source": s, "aware": a, "title": t} for s, a, t in rows],
        "columns": [{"family": f, "method": m, "title": t} for f, m, t in columns],
        "cells": cells,
    }


def format_table(table: dict[str, Any]) -> str:
    """A Markdown rendering: ``mean ± se (n)`` per cell, ``-`` when nothing is labelled."""
    cols = [c["title"] for c in table["columns"]]
    lines = ["| | " + " | ".join(cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for r in table["rows"]:
        cells = []
        for c in cols:
            cell = table["cells"][r["title"]][c]
            if cell["n"]:
                cells.append(f"{cell['mean']:.2f} ± {cell['se']:.2f} ({cell['n']})")
            else:
                cells.append("-")
        lines.append(f"| {r['title']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
