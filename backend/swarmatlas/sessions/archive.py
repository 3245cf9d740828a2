"""A session's archive for the behaviour map: entries built from session records, sampling.

An entry is the JSON object ``{"generation", "genome" (9,), "seed", "vector" (D,), "novelty",
"cluster", "gif_url"?}``. Entries are built once per record and kept by the session
(records never change once written), so a map refresh costs one query for the new records only.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

Entry = dict[str, Any]


def payload_entries(
    payload: dict[str, Any],
    *,
    generation: int,
    novelty: Sequence[float | None] | None = None,
) -> list[Entry]:
    """Entries of one record holding ``genomes (P, 9)``, ``seeds (P,)``, ``vectors (P, D)``.

    ``novelty`` overrides ``payload["novelty"]`` (None everywhere when neither is there).
    """
    genomes = payload["genomes"]
    seeds = payload["seeds"]
    vectors = payload["vectors"]
    scores = payload.get("novelty") if novelty is None else novelty
    if not len(genomes) == len(seeds) == len(vectors):
        raise ValueError(
            f"generation {generation}: {len(genomes)} genomes, {len(seeds)} seeds and "
            f"{len(vectors)} vectors must be as many"
        )
    out = []
    for i, (g, s, v) in enumerate(zip(genomes, seeds, vectors, strict=True)):
        raw = None if scores is None else scores[i]
        score = None if raw is None else float(raw)
        out.append(
            {
                "generation": generation,
                "genome": g,
                "seed": int(s),
                "vector": v,
                "novelty": score,
                "cluster": None,
            }
        )
    return out


def sample_indices(total: int, max_entries: int | None, keep: Iterable[int] = ()) -> np.ndarray:
    """Which of ``total`` entries to return when at most ``max_entries`` are wanted.

    The ``keep`` entries (the shown tiles: what a person saved is among them) come first, then
    entries evenly spaced over the rest, so every generation stays represented. Deterministic;
    returns sorted indices ``(min(total, max_entries),) int64``.
    """
    if max_entries is None or total <= max_entries:
        return np.arange(total, dtype=np.int64)
    kept = sorted({int(i) for i in keep if 0 <= int(i) < total})[:max_entries]
    budget = max_entries - len(kept)
    mask = np.ones(total, dtype=bool)
    mask[kept] = False
    rest = np.flatnonzero(mask)
    chosen = rest[np.unique(np.linspace(0, rest.size - 1, budget).round().astype(np.int64))]
    return np.sort(np.concatenate([np.asarray(kept, dtype=np.int64), chosen]))


class ArchiveBuffer:
    """Entries of a session's archive, extended record by record (records are immutable).

    ``keep`` holds the indices of entries that were shown as tiles (they carry a ``gif_url``).
    """

    def __init__(self) -> None:
        self.entries: list[Entry] = []
        self.keep: list[int] = []
        self.records = 0  # how many records (HIL-NS generations, Automated blocks) are in entries

    def add(self, entries: list[Entry], *, shown: Sequence[int] = ()) -> None:
        """Append one record's entries; ``shown`` are indices within them that were tiles."""
        start = len(self.entries)
        self.entries.extend(entries)
        self.keep.extend(start + int(i) for i in shown)
        self.records += 1

    def view(
        self, max_entries: int | None, *, clusters: Sequence[int] | None = None
    ) -> list[Entry]:
        """The (sampled) entries; with ``clusters`` (one label per entry) as fresh dicts."""
        idx = sample_indices(len(self.entries), max_entries, self.keep).tolist()
        if clusters is None:
            return [self.entries[i] for i in idx]
        if len(clusters) != len(self.entries):
            raise ValueError(f"{len(clusters)} cluster labels for {len(self.entries)} entries")
        return [{**self.entries[i], "cluster": int(clusters[i])} for i in idx]
