"""The 9-gene heterogeneous genome: domains, validation, parsing, eta -> agent counts.

A genome is ``[vA_l0, vA_r0, vA_l1, vA_r1, vB_l0, vB_r0, vB_l1, vB_r1, eta]``: two controllers
(one per behaviour type, each the left/right wheel velocities for sensor off then on) and the
population ratio eta, the fraction of type-A agents.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

import numpy as np

from swarmatlas.defaults import PAPER
from swarmatlas.errors import InvalidInputError

GENOME_LENGTH = 9
N_VELOCITY_GENES = 8
ETA_INDEX = 8

GENE_NAMES: tuple[str, ...] = (
    "vA_l0",
    "vA_r0",
    "vA_l1",
    "vA_r1",
    "vB_l0",
    "vB_r0",
    "vB_l1",
    "vB_r1",
    "eta",
)

#: The discrete velocity domain of the search: -1.0, -0.9, ..., 1.0 (21 values, i/10).
VELOCITY_DOMAIN: np.ndarray = np.array([i / 10 for i in range(-10, 11)], dtype=np.float64)
#: The discrete eta domain, in the order mutation steps along (spec §4.1): 12, 8, 6, 3, 1 / 24.
ETA_DOMAIN: np.ndarray = np.array([12 / 24, 8 / 24, 6 / 24, 3 / 24, 1 / 24], dtype=np.float64)

#: Mutation step bounds of the discrete domain (velocities, eta).
VELOCITY_STEP_BOUND = 4
ETA_STEP_BOUND = 2

DEFAULT_AGENTS = PAPER.n_agents
DEFAULT_STEPS = PAPER.steps
MAX_AGENTS = 200
MAX_STEPS = 20000


class GenomeError(InvalidInputError):
    """A genome that is not a valid 9-gene heterogeneous genome; the message says why."""


def validate_genome(genome: Sequence[float] | np.ndarray) -> np.ndarray:
    """Check a genome and return it as a ``(9,) float64`` array.

    Raises:
        GenomeError: wrong length, a non-number, NaN/inf, a velocity outside [-1, 1] or eta
            outside the open interval (0, 1). The message names the gene and what is allowed.
    """
    try:
        arr = np.asarray(genome, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise GenomeError(f"genome must be {GENOME_LENGTH} numbers: {exc}") from None
    if arr.ndim != 1 or arr.shape[0] != GENOME_LENGTH:
        got = arr.shape[0] if arr.ndim == 1 else f"shape {arr.shape}"
        raise GenomeError(
            f"genome must have exactly {GENOME_LENGTH} genes [{', '.join(GENE_NAMES)}], got {got}"
        )
    for i, value in enumerate(arr):
        name = GENE_NAMES[i]
        if not math.isfinite(value):
            raise GenomeError(f"gene {i} ({name}) must be a finite number, got {value}")
        if i < N_VELOCITY_GENES and not -1.0 <= value <= 1.0:
            raise GenomeError(f"gene {i} ({name}) is a wheel velocity in [-1, 1], got {value:g}")
    eta = arr[ETA_INDEX]
    if not 0.0 < eta < 1.0:
        raise GenomeError(f"gene 8 (eta) is the type-A fraction in (0, 1), got {eta:g}")
    return arr


def validate_genomes(genomes: Sequence[Sequence[float] | np.ndarray] | np.ndarray) -> np.ndarray:
    """Validate many genomes; returns ``(B, 9) float64``. Errors name the genome's index."""
    rows = list(genomes)
    out = np.empty((len(rows), GENOME_LENGTH), dtype=np.float64)
    for b, row in enumerate(rows):
        try:
            out[b] = validate_genome(row)
        except GenomeError as exc:
            raise GenomeError(f"genome {b}: {exc}") from None
    return out


def agent_counts(eta: float, n_agents: int = DEFAULT_AGENTS) -> tuple[int, int]:
    """Return ``(n_A, n_B)``: n_A = round(N * eta) clamped to [1, N - 1], n_B = N - n_A.

    The total is always N (unlike the reference, which can make N + 1).
    """
    if n_agents < 2:
        raise GenomeError(f"a heterogeneous swarm needs at least 2 agents, got {n_agents}")
    n_a = int(round(n_agents * float(eta)))
    n_a = min(max(n_a, 1), n_agents - 1)
    return n_a, n_agents - n_a


def agent_types(eta: float, n_agents: int = DEFAULT_AGENTS) -> np.ndarray:
    """``(n_agents,) int8``: 0 for type A (first n_A agents), 1 for type B."""
    n_a, _ = agent_counts(eta, n_agents)
    types = np.ones(n_agents, dtype=np.int8)
    types[:n_a] = 0
    return types


def random_genomes(rng: np.random.Generator, n: int) -> np.ndarray:
    """Draw ``n`` genomes uniformly from the discrete search domain; ``(n, 9) float64``."""
    out = np.empty((n, GENOME_LENGTH), dtype=np.float64)
    out[:, :N_VELOCITY_GENES] = VELOCITY_DOMAIN[
        rng.integers(0, VELOCITY_DOMAIN.size, size=(n, N_VELOCITY_GENES))
    ]
    out[:, ETA_INDEX] = ETA_DOMAIN[rng.integers(0, ETA_DOMAIN.size, size=n)]
    return out


def random_genome(rng: np.random.Generator) -> np.ndarray:
    """One genome drawn uniformly from the discrete search domain; ``(9,) float64``."""
    return random_genomes(rng, 1)[0]


#: One number or fraction a/b of the genome notation (a gene, or a CSV cell).
NUMBER_PATTERN = re.compile(
    r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(?:/\s*(\d+\.?\d*)\s*)?$"
)


def parse_numbers(text: str) -> list[float]:
    """``"g0,g1,..."`` / ``"[g0, g1, ...]"`` / ``"g0 g1 ..."`` -> floats, any count: the genome
    notation of every capability model. Fractions ``a/b`` are allowed (the paper writes eta as
    ``8/24``); ``nan`` / ``inf`` parse, so the genome check names them as not finite.

    Raises:
        GenomeError: a part that is not a number, naming its index.
    """
    body = text.strip()
    if body.startswith("[") and body.endswith("]"):
        body = body[1:-1]
    parts = body.split(",") if "," in body else body.split()
    values: list[float] = []
    for i, part in enumerate(parts):
        special = part.strip().lower()
        if special in ("nan", "inf", "+inf", "-inf", "infinity", "-infinity"):
            values.append(float(special))
            continue
        m = NUMBER_PATTERN.match(part)
        if not m:
            raise GenomeError(f"gene {i}: {part.strip()!r} is not a number or a fraction a/b")
        num = float(m.group(1))
        if m.group(2) is not None:
            den = float(m.group(2))
            if den == 0:
                raise GenomeError(f"gene {i}: division by zero in {part.strip()!r}")
            num /= den
        values.append(num)
    return values


def parse_genome(text: str) -> np.ndarray:
    """Parse ``"g0,...,g8"`` or the paper's notation ``[0.5, -0.7, ..., 8/24]``; validated.

    Fractions ``a/b`` are allowed for any gene (the paper writes eta as ``8/24``).
    """
    return validate_genome(parse_numbers(text))


def format_genome(genome: Sequence[float] | np.ndarray) -> str:
    """The paper's notation: velocities to 2 decimals, eta as a fraction of 24 when exact."""
    g = np.asarray(genome, dtype=np.float64)
    vel = ", ".join(f"{v:.2f}".rstrip("0").rstrip(".") if v != 0 else "0.0" for v in g[:8])
    eta = g[ETA_INDEX]
    n24 = eta * 24
    eta_text = f"{round(n24)}/24" if abs(n24 - round(n24)) < 1e-9 else f"{eta:.4g}"
    return f"[{vel}, {eta_text}]"


def domain_index(value: float, domain: np.ndarray, tol: float = 1e-4) -> int:
    """Index of ``value`` in a discrete domain (tolerance 1e-4), or -1 when it is not there."""
    hits = np.nonzero(np.abs(domain - value) <= tol)[0]
    return int(hits[0]) if hits.size else -1
