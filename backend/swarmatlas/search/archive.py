"""The archive: every evaluation of a search, in evaluation order, with a JSON-lines file format.

File format (``archive.jsonl``, UTF-8): one JSON object per evaluation, in evaluation order::

    {"generation": int, "genome": [9 floats], "seed": int, "vector": [D floats],
     "novelty": float or null}

Keys appear in exactly that order; floats are written with Python's shortest round-trip repr,
so save -> load -> save gives the same bytes and the same float64 values. ``novelty`` is the
score the entry got in its own generation (null for random archives). All vectors of one archive
have the same length D.

An archive of a capability model other than the paper's holds that model's genomes (L genes)
and its file begins with one header line naming the model, ``{"model": <model_ref>}`` (the
preset's name, or the model's JSON), so a loaded archive knows its model. The paper's archives
have no header: their bytes are as before, and a file without one is the paper's.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GENOME_LENGTH, GenomeError, validate_genomes

_KEYS = ("generation", "genome", "seed", "vector", "novelty")


class ArchiveError(ValueError):
    """A malformed archive entry or file; the message names the line/field and what is allowed."""


@dataclass(frozen=True)
class ArchiveEntry:
    """One evaluation: ``genome (9,)``, its simulation ``seed``, ``vector (D,)``, novelty."""

    index: int
    generation: int
    genome: np.ndarray
    seed: int
    vector: np.ndarray
    novelty: float | None

    def to_json(self) -> dict[str, Any]:
        """The archive-form JSON object (see module docstring); no ``index``."""
        return {
            "generation": self.generation,
            "genome": [float(x) for x in self.genome],
            "seed": self.seed,
            "vector": [float(x) for x in self.vector],
            "novelty": self.novelty,
        }


class Archive:
    """A growing, column-stored archive of evaluations under one capability model.

    Columns: ``genomes (n, L) float64`` (L = ``model.genome_length``, the paper's 9),
    ``seeds (n,) int64``, ``vectors (n, D) float64``, ``generations (n,) int64``,
    ``novelty (n,) float64`` (NaN where there is none).
    """

    def __init__(self, dim: int | None = None, *, model: CapabilityModel = PAPER_MODEL) -> None:
        self.model = model
        self._dim = dim
        self._n = 0
        cap = 16
        self._genomes = np.empty((cap, model.genome_length))
        self._seeds = np.empty(cap, dtype=np.int64)
        self._vectors = np.empty((cap, dim or 0))
        self._generations = np.empty(cap, dtype=np.int64)
        self._novelty = np.empty(cap)

    # -- size and columns -------------------------------------------------------------------
    def __len__(self) -> int:
        return self._n

    @property
    def dim(self) -> int | None:
        """Vector length D, or None while the archive is empty and no dim was given."""
        return self._dim

    @property
    def genomes(self) -> np.ndarray:
        return self._genomes[: self._n]

    @property
    def seeds(self) -> np.ndarray:
        return self._seeds[: self._n]

    @property
    def vectors(self) -> np.ndarray:
        return self._vectors[: self._n]

    @property
    def generations(self) -> np.ndarray:
        return self._generations[: self._n]

    @property
    def novelty(self) -> np.ndarray:
        return self._novelty[: self._n]

    def generation_indices(self, generation: int) -> np.ndarray:
        """Archive indices of one generation's entries, ``(m,) int64`` in evaluation order."""
        return np.nonzero(self.generations == generation)[0]

    # -- entries ----------------------------------------------------------------------------
    def entry(self, index: int) -> ArchiveEntry:
        if not -self._n <= index < self._n:
            raise IndexError(f"archive index {index} out of range for {self._n} entries")
        i = index % self._n
        nov = self._novelty[i]
        return ArchiveEntry(
            index=i,
            generation=int(self._generations[i]),
            genome=self._genomes[i].copy(),
            seed=int(self._seeds[i]),
            vector=self._vectors[i].copy(),
            novelty=None if np.isnan(nov) else float(nov),
        )

    def __getitem__(self, index: int) -> ArchiveEntry:
        return self.entry(index)

    def entries(self, start: int = 0, stop: int | None = None) -> list[ArchiveEntry]:
        stop = self._n if stop is None else min(stop, self._n)
        return [self.entry(i) for i in range(start, stop)]

    def __iter__(self) -> Iterator[ArchiveEntry]:
        return iter(self.entries())

    # -- growth -----------------------------------------------------------------------------
    def _reserve(self, extra: int) -> None:
        need = self._n + extra
        cap = self._seeds.shape[0]
        if need <= cap:
            return
        while cap < need:
            cap *= 2
        for name in ("_genomes", "_seeds", "_vectors", "_generations", "_novelty"):
            old = getattr(self, name)
            new = np.empty((cap, *old.shape[1:]), dtype=old.dtype)
            new[: self._n] = old[: self._n]
            setattr(self, name, new)

    def append(
        self,
        *,
        genomes: np.ndarray,
        seeds: np.ndarray,
        vectors: np.ndarray,
        generation: int | np.ndarray,
        novelty: np.ndarray | None = None,
    ) -> np.ndarray:
        """Append B evaluations; returns their archive indices ``(B,) int64``.

        Args:
            genomes: ``(B, L)`` of the archive's model (the paper: L = 9).
            seeds: ``(B,)`` non-negative ints; vectors: ``(B, D)`` finite;
            generation: one int for all, or ``(B,)``; novelty: ``(B,)`` or None (NaN = none).

        Raises:
            ArchiveError: wrong shapes, an invalid genome, a D different from the archive's,
                non-finite vectors, negative seeds or generations.
        """
        g = np.asarray(genomes, dtype=np.float64)
        v = np.asarray(vectors, dtype=np.float64)
        s = np.asarray(seeds)
        length = self.model.genome_length
        if g.ndim != 2 or g.shape[1] != length:
            raise ArchiveError(
                f"genomes must have shape (B, {length}) (model {self.model.name!r}), got {g.shape}"
            )
        try:
            validate_genomes(g) if self.model.is_paper else self.model.validate_genomes(g)
        except GenomeError as exc:
            raise ArchiveError(str(exc)) from None
        b = g.shape[0]
        if s.shape != (b,) or (b and not np.issubdtype(s.dtype, np.integer)):
            raise ArchiveError(f"seeds must be {b} integers, got shape {s.shape} {s.dtype}")
        if v.ndim != 2 or v.shape[0] != b:
            raise ArchiveError(f"vectors must have shape ({b}, D), got {v.shape}")
        if self._dim is None:
            self._dim = int(v.shape[1])
            self._vectors = np.empty((self._seeds.shape[0], self._dim))
        if v.shape[1] != self._dim:
            raise ArchiveError(f"vectors have length {v.shape[1]}, the archive holds {self._dim}")
        if not np.all(np.isfinite(v)):
            raise ArchiveError("vectors must be finite (no NaN or inf)")
        if b and s.min() < 0:
            raise ArchiveError("seeds must be non-negative")
        gen = np.broadcast_to(np.asarray(generation, dtype=np.int64), (b,))
        if b and gen.min() < 0:
            raise ArchiveError("generation must be >= 0")
        nov = np.full(b, np.nan) if novelty is None else np.asarray(novelty, dtype=np.float64)
        if nov.shape != (b,):
            raise ArchiveError(f"novelty must have shape ({b},), got {nov.shape}")
        self._reserve(b)
        sl = slice(self._n, self._n + b)
        self._genomes[sl], self._seeds[sl], self._vectors[sl] = g, s, v
        self._generations[sl], self._novelty[sl] = gen, nov
        self._n += b
        return np.arange(sl.start, sl.stop, dtype=np.int64)

    def set_novelty(self, indices: np.ndarray, values: np.ndarray) -> None:
        """Store the novelty ``(m,)`` of the entries at ``indices`` ``(m,)``."""
        vals = np.asarray(values, dtype=np.float64)
        if not np.all(np.isfinite(vals)):
            raise ArchiveError("novelty must be finite")
        self._novelty[: self._n][np.asarray(indices, dtype=np.int64)] = vals

    def truncate(self, n: int) -> None:
        """Keep only the first ``n`` entries."""
        if not 0 <= n <= self._n:
            raise ArchiveError(f"cannot truncate an archive of {self._n} entries to {n}")
        self._n = n

    def copy(self) -> Archive:
        out = Archive(self._dim, model=self.model)
        if self._n:
            out.append(
                genomes=self.genomes,
                seeds=self.seeds,
                vectors=self.vectors,
                generation=self.generations,
                novelty=self.novelty,
            )
        return out

    # -- JSON lines -------------------------------------------------------------------------
    def header_line(self) -> str | None:
        """The file's first line naming the model, ``{"model": ref}``; None for the paper's."""
        if self.model.is_paper:
            return None
        return json.dumps({"model": model_ref(self.model)}, allow_nan=False, sort_keys=True)

    def json_lines(self, start: int = 0, stop: int | None = None) -> Iterator[str]:
        """The archive file's entry lines (without newline) for entries ``start:stop`` (the
        header line, if any, is :meth:`header_line`)."""
        for e in self.entries(start, stop):
            yield json.dumps(e.to_json(), allow_nan=False)

    def write_jsonl(self, fh: IO[str], start: int = 0, stop: int | None = None) -> None:
        """Write entries ``start:stop`` to an open text file, one line each."""
        for line in self.json_lines(start, stop):
            fh.write(line + "\n")

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the whole archive to ``path`` atomically (temp file + rename)."""
        path = Path(path)
        tmp = path.with_name(path.name + ".tmp")
        header = self.header_line()
        with open(tmp, "w", encoding="utf-8", newline="\n") as fh:
            if header is not None:
                fh.write(header + "\n")
            self.write_jsonl(fh)
        os.replace(tmp, path)

    def append_to_file(self, path: str | os.PathLike[str], start: int) -> None:
        """Append entries ``start:`` to an existing (or new) archive file (a new or empty file
        gets the header line first, when the model has one)."""
        header = self.header_line()
        fresh = not os.path.exists(path) or os.path.getsize(path) == 0
        with open(path, "a", encoding="utf-8", newline="\n") as fh:
            if header is not None and fresh:
                fh.write(header + "\n")
            self.write_jsonl(fh, start)

    @classmethod
    def from_json_lines(
        cls,
        lines: Iterable[str],
        *,
        source: str = "archive",
        model: CapabilityModel | None = None,
    ) -> Archive:
        """Parse archive-form lines (blank lines are skipped). A first line ``{"model": ...}``
        names the archive's model (none: the paper's); ``model``, when given, is the model the
        caller expects, and an archive of another model is an ArchiveError."""
        rows: list[dict[str, Any]] = []
        found: CapabilityModel | None = None
        for lineno, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            if not rows and found is None:  # only the first line may be the header
                found = _header_model(line, f"{source} line {lineno}")
                if found is not None:
                    continue
            rows.append(_parse_line(line, f"{source} line {lineno}", _length(found)))
        found = PAPER_MODEL if found is None else found
        if model is not None and model.digest() != found.digest():
            raise ArchiveError(
                f"{source} holds genomes of the model {found.name!r}, not of {model.name!r}"
            )
        archive = cls(model=found if model is None else model)
        if rows:
            dims = {len(r["vector"]) for r in rows}
            if len(dims) > 1:
                raise ArchiveError(f"{source}: vectors of different lengths {sorted(dims)}")
            archive.append(
                genomes=np.array([r["genome"] for r in rows], dtype=np.float64),
                seeds=np.array([r["seed"] for r in rows], dtype=np.int64),
                vectors=np.array([r["vector"] for r in rows], dtype=np.float64),
                generation=np.array([r["generation"] for r in rows], dtype=np.int64),
                novelty=np.array([np.nan if r["novelty"] is None else r["novelty"] for r in rows]),
            )
        return archive

    @classmethod
    def load(cls, path: str | os.PathLike[str], *, model: CapabilityModel | None = None) -> Archive:
        """Read an ``archive.jsonl`` file (``model``: as :meth:`from_json_lines`).

        Raises:
            ArchiveError: a line is not an archive-form object; the message names the line.
        """
        with open(path, encoding="utf-8") as fh:
            return cls.from_json_lines(fh, source=str(path), model=model)


def _length(model: CapabilityModel | None) -> int:
    return GENOME_LENGTH if model is None else model.genome_length


def _header_model(line: str, where: str) -> CapabilityModel | None:
    """The model a header line ``{"model": ref}`` names, or None when ``line`` is an entry."""
    try:
        obj = json.loads(line)
    except json.JSONDecodeError:
        return None  # _parse_line reports it
    if not isinstance(obj, dict) or set(obj) != {"model"}:
        return None
    try:
        return resolve_model(obj["model"])
    except InvalidInputError as exc:
        raise ArchiveError(f"{where}: the archive's model is not valid: {exc}") from None


def _parse_line(line: str, where: str, length: int = GENOME_LENGTH) -> dict[str, Any]:
    try:
        obj = json.loads(line)
    except json.JSONDecodeError as exc:
        raise ArchiveError(f"{where}: not JSON ({exc.msg})") from None
    if not isinstance(obj, dict):
        raise ArchiveError(f"{where}: expected a JSON object with keys {list(_KEYS)}")
    missing = [k for k in _KEYS if k not in obj]
    if missing:
        raise ArchiveError(f"{where}: missing field(s) {missing}; required {list(_KEYS)}")
    if not _is_int(obj["generation"]) or obj["generation"] < 0:
        raise ArchiveError(f"{where}: 'generation' must be an integer >= 0")
    if not _is_int(obj["seed"]) or obj["seed"] < 0:
        raise ArchiveError(f"{where}: 'seed' must be an integer >= 0")
    genome = obj["genome"]
    if not _is_numbers(genome) or len(genome) != length:
        raise ArchiveError(f"{where}: 'genome' must be a list of {length} numbers")
    if not _is_numbers(obj["vector"]) or not obj["vector"]:
        raise ArchiveError(f"{where}: 'vector' must be a non-empty list of numbers")
    nov = obj["novelty"]
    if nov is not None and not (_is_number(nov) and np.isfinite(nov)):
        raise ArchiveError(f"{where}: 'novelty' must be a finite number or null")
    return obj


def _is_int(x: object) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def _is_number(x: object) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool)


def _is_numbers(x: object) -> bool:
    return isinstance(x, list) and all(_is_number(v) for v in x)
