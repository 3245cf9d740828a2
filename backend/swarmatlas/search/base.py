"""What every search shares: the ``Search`` protocol, its report, and the one replay path.

A search proposes genomes (``ask``), is told their behaviour vectors (``tell``) and is a pure
function of its settings, its seed and the vectors it was told. So a saved search is rebuilt by
:func:`replay`: each stored generation's genomes and seeds must be exactly what the search asks
for, then its vectors are told again (and, where a novelty was saved, the rescore must equal
it). The command line's ``--resume``, HIL-NS and Automated sessions all resume through it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.search.archive import Archive, ArchiveEntry

#: Maps archive vectors ``(n, D)`` into the space novelty is measured in.
Embed = Callable[[np.ndarray], np.ndarray]


class SearchError(InvalidInputError):
    """Misuse of a search: telling the wrong vectors, asking after the end, foreign archives."""


class ConfigError(InvalidInputError):
    """A search setting out of range; the message names the field and what is allowed."""


def check_seed(seed: object, name: str = "seed") -> int:
    """Return ``seed`` as an int, or raise ConfigError unless it is an integer >= 0."""
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ConfigError(f"{name} must be an integer >= 0, got {seed!r}", field=name)
    return int(seed)


@dataclass(frozen=True)
class GenerationReport:
    """What one told generation (a novelty generation, a block of a random archive) produced.

    Attributes:
        generation: its index, 0-based.
        novelty: ``(P,) float64`` each member's novelty, scored against the archive including
            this generation; None for searches that score nothing (random archives).
        top: ``(top,) int64`` positions in this generation (0..P-1) of the most novel members,
            most novel first (ties: lower position first); empty when nothing is scored.
        indices: ``(P,) int64`` archive indices of the members.
        entries: the P archive entries, in member order.
    """

    generation: int
    novelty: np.ndarray | None
    top: np.ndarray
    indices: np.ndarray
    entries: list[ArchiveEntry] = field(repr=False)

    @property
    def top_entries(self) -> list[ArchiveEntry]:
        return [self.entries[int(i)] for i in self.top]

    def top_json(self) -> dict[str, Any]:
        """The ``top3.jsonl`` line: ``{"generation": g, "members": [archive-form objects]}``."""
        return {"generation": self.generation, "members": [e.to_json() for e in self.top_entries]}


class Search(Protocol):
    """Ask/tell: the search never simulates; something else evaluates what it asks for."""

    archive: Archive

    @property
    def generation(self) -> int:
        """Index of the generation ``ask()`` proposes (= generations told so far)."""
        ...

    @property
    def total(self) -> int:
        """How many generations the whole search has."""
        ...

    @property
    def done(self) -> bool: ...

    def ask(self) -> tuple[np.ndarray, np.ndarray]:
        """The next generation: genomes ``(P, L) float64`` (the paper: L = 9) and seeds
        ``(P,) int64``."""
        ...

    def tell(self, vectors: np.ndarray, *, embed: Embed | None = None) -> GenerationReport:
        """Absorb the behaviour vectors ``(P, D)`` of what ``ask()`` returned, in order
        (``embed``: the space novelty is measured in, where the search scores any)."""
        ...


@dataclass(frozen=True)
class StoredGeneration:
    """One finished generation as it was saved: ``genomes (P, 9)``, ``seeds (P,)``,
    ``vectors (P, D)``, when the search scored it ``novelty (P,)``, and the ``embed`` it was
    scored in (a learned metric; None: the vectors as they are)."""

    genomes: np.ndarray
    seeds: np.ndarray
    vectors: np.ndarray
    novelty: np.ndarray | None = None
    embed: Embed | None = None

    @classmethod
    def from_json(cls, payload: dict[str, Any]) -> StoredGeneration:
        """From a record holding ``genomes``, ``seeds``, ``vectors`` and maybe ``novelty``."""
        novelty = payload.get("novelty")
        return cls(
            genomes=np.asarray(payload["genomes"], dtype=np.float64),
            seeds=np.asarray(payload["seeds"], dtype=np.int64),
            vectors=np.asarray(payload["vectors"], dtype=np.float64),
            novelty=None if novelty is None else np.asarray(novelty, dtype=np.float64),
        )


def archive_generations(archive: Archive) -> Iterator[StoredGeneration]:
    """An archive's entries grouped by their ``generation`` column, in order."""
    gens = archive.generations
    if gens.size == 0:
        return
    cuts = np.flatnonzero(np.diff(gens)) + 1
    bounds = [0, *cuts.tolist(), gens.size]
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        nov = archive.novelty[a:b]
        yield StoredGeneration(
            genomes=archive.genomes[a:b],
            seeds=archive.seeds[a:b],
            vectors=archive.vectors[a:b],
            novelty=None if np.isnan(nov).all() else nov,
        )


def replay(
    search: Search, generations: Iterable[StoredGeneration], *, drop_incomplete: bool = False
) -> int:
    """Tell ``search`` the stored generations again, checking each belongs to it.

    Args:
        drop_incomplete: a last generation with fewer members than asked for (a crash in the
            middle of one) is ignored; otherwise it is an error.

    Returns:
        How many generations were replayed.

    Raises:
        SearchError: a stored generation is not what this search proposes (another seed or
            other settings), is past the search's end, is incomplete, or its saved novelty
            differs from the rescore.
    """
    told = 0
    pending: StoredGeneration | None = None
    for stored in generations:
        if pending is not None:  # an incomplete generation followed by more: never valid
            raise SearchError(f"stored generation {told} is incomplete but not the last")
        if search.done:
            raise SearchError(
                f"the stored run holds more generations than the search's {search.total}"
            )
        genomes, seeds = search.ask()
        n = stored.genomes.shape[0]
        if n < genomes.shape[0]:
            pending = stored
            continue
        if not (
            n == genomes.shape[0]
            and np.array_equal(stored.genomes, genomes)
            and np.array_equal(stored.seeds, seeds)
        ):
            raise SearchError(
                f"stored generation {told} does not match what this search proposes with its "
                "settings and seed: it belongs to another run"
            )
        report = search.tell(stored.vectors, embed=stored.embed)
        if (
            stored.novelty is not None
            and report.novelty is not None
            and not np.isnan(stored.novelty).all()
            and not np.array_equal(stored.novelty, report.novelty)
        ):
            raise SearchError(f"stored generation {told}: saved novelty differs from a rescore")
        told += 1
    if pending is not None and not drop_incomplete:
        raise SearchError(
            f"stored generation {told} is incomplete ({pending.genomes.shape[0]} entries); "
            "pass drop_incomplete=True to ignore it"
        )
    return told
