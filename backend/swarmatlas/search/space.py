"""The index space novelty search breeds in, for any capability model.

A genome of a model is held as ``(L',) int64`` indices, one per *searched* gene:

    wheel indices   into ``model.wheel_values``, one per wheel gene      M*S*2 indices
    split index     into ``model.splits`` (when M > 1)                   1 index
    angle indices   into ``model.angle_values``, one per angle gene      A indices

so L' = M*S*2 + (1 if M > 1) + A. The M - 1 split genes of a genome become one index into the
model's list of splits (the paper's eta list generalised), so mutation steps along that list
and crossover never makes counts that do not add up to N. For the paper's model this is exactly
the paper's 9 indices (8 velocities, the eta index), and :mod:`swarmatlas.search.operators`'
own ``to_indices`` / ``from_indices`` are used unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import GenomeError
from swarmatlas.search import operators

_TOL = 1e-4


@dataclass(frozen=True)
class IndexSpace:
    """The searched genes of ``model`` as indices (module docs); ``sizes (L',)`` each domain's
    size, ``kinds (L',)`` ``"wheel"`` / ``"split"`` / ``"angle"``."""

    model: CapabilityModel = PAPER_MODEL

    @cached_property
    def kinds(self) -> tuple[str, ...]:
        m = self.model
        split = ("split",) if m.n_types > 1 else ()
        return ("wheel",) * m.n_wheel_genes + split + ("angle",) * len(m.angle_genes)

    @property
    def length(self) -> int:
        """L', the indices of one genome."""
        return len(self.kinds)

    @cached_property
    def sizes(self) -> np.ndarray:
        if self.model.is_paper:
            return operators.DOMAIN_SIZES
        size = {
            "wheel": len(self.model.wheel_values),
            "split": len(self.model.splits),
            "angle": len(self.model.angle_values),
        }
        return np.array([size[k] for k in self.kinds], dtype=np.int64)

    def bounds(self, wheel_bound: int, split_bound: int) -> np.ndarray:
        """``(L',) int64`` the largest mutation step of each index: ``wheel_bound`` for wheel
        and angle genes, ``split_bound`` for the split, each at most its domain's size - 1
        (and at least 1, so a domain of one value simply never moves)."""
        raw = {"wheel": wheel_bound, "split": split_bound, "angle": wheel_bound}
        b = np.array([raw[k] for k in self.kinds], dtype=np.int64)
        return np.maximum(1, np.minimum(b, self.sizes - 1))

    def to_indices(self, genomes: np.ndarray) -> np.ndarray:
        """``(B, L) float64 -> (B, L') int64``; a gene off the model's discrete domain (or a
        split not in ``model.splits``) is a GenomeError naming the genome and the gene."""
        if self.model.is_paper:
            return operators.to_indices(genomes)
        m = self.model
        g = np.asarray(genomes, dtype=np.float64)
        if g.ndim != 2 or g.shape[1] != m.genome_length:
            raise GenomeError(f"genomes must have shape (B, {m.genome_length}), got {g.shape}")
        w, names = m.n_wheel_genes, m.gene_names
        out = np.empty((g.shape[0], self.length), dtype=np.int64)
        out[:, :w] = _nearest(g[:, :w], np.asarray(m.wheel_values), names[:w], 0)
        col = w
        if m.n_types > 1:
            out[:, col] = self._split_indices(g)
            col += 1
        start = w + m.n_split_genes
        if m.angle_genes:
            angles = np.asarray(m.angle_values)
            out[:, col:] = _nearest(g[:, start:], angles, names[start:], start)
        return out

    def _split_indices(self, g: np.ndarray) -> np.ndarray:
        m = self.model
        where = {split: i for i, split in enumerate(m.splits)}
        counts = m.counts_batch(g)
        out = np.empty(g.shape[0], dtype=np.int64)
        for b, row in enumerate(counts):
            key = tuple(int(c) for c in row)
            if key not in where:
                first = m.gene_names[m.n_wheel_genes]
                raise GenomeError(
                    f"genome {b}: split genes from {first} give the counts {key}, which are not "
                    f"in the search domain of splits {[list(s) for s in m.splits]}"
                )
            out[b] = where[key]
        return out

    def from_indices(self, indices: np.ndarray) -> np.ndarray:
        """``(B, L') int64 -> (B, L) float64`` genomes of the model."""
        if self.model.is_paper:
            return operators.from_indices(indices)
        m = self.model
        idx = np.asarray(indices, dtype=np.int64).reshape(-1, self.length)
        out = np.empty((idx.shape[0], m.genome_length), dtype=np.float64)
        w = m.n_wheel_genes
        out[:, :w] = np.asarray(m.wheel_values, dtype=np.float64)[idx[:, :w]]
        col = w
        if m.n_types > 1:
            fractions = np.asarray(m.splits, dtype=np.float64)[:, :-1] / m.n_agents
            out[:, w : w + m.n_split_genes] = fractions[idx[:, col]]
            col += 1
        if m.angle_genes:
            angles = np.asarray(m.angle_values, dtype=np.float64)
            out[:, w + m.n_split_genes :] = angles[idx[:, col:]]
        return out


def _nearest(
    values: np.ndarray, domain: np.ndarray, names: tuple[str, ...], offset: int
) -> np.ndarray:
    """``(B, n)`` indices into ``domain`` of ``(B, n)`` values within 1e-4 of one of its
    values; otherwise a GenomeError naming the genome and gene ``offset + column``."""
    diff = np.abs(values[:, :, None] - domain[None, None, :])
    idx = np.argmin(diff, axis=2)
    bad = np.take_along_axis(diff, idx[:, :, None], axis=2)[:, :, 0] > _TOL
    if bad.any():
        row, col = (int(v) for v in np.argwhere(bad)[0])
        raise GenomeError(
            f"genome {row}: gene {offset + col} ({names[col]}) = {values[row, col]:g} is not in "
            f"the discrete search domain {np.round(domain, 4).tolist()}"
        )
    return idx.astype(np.int64)
