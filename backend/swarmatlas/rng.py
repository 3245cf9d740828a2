"""Every purpose code of SwarmAtlas's random streams, in one enum that cannot repeat a value.

A random draw is ``np.random.default_rng([seed, step, purpose])`` (or ``[seed, purpose]``): the
run's seed, the step it belongs to (a generation, a block, a tree node) and what it is for. Two
modules that picked the same code would draw the same numbers for different things; ``@unique``
makes that an import-time error, and a test checks that no module writes a purpose code
outside this enum. Changing a value changes every result that depends on it: never renumber.
"""

from __future__ import annotations

from enum import IntEnum, unique

import numpy as np

#: Evaluation seeds are drawn from [0, SEED_BOUND): safe as JSON numbers in every language.
SEED_BOUND = 2**31


@unique
class Purpose(IntEnum):
    """What a random stream is for."""

    NOVELTY_INIT = 0
    NOVELTY_SEEDS = 1
    NOVELTY_BREED = 2
    RANDOM_GENOMES = 10
    RANDOM_SEEDS = 11
    HIL_RAND_GENOMES = 20
    HIL_RAND_SEEDS = 21
    CHEMISTRY_BREED = 30
    CHEMISTRY_SEEDS = 31
    CLUSTER_CLARA = 40
    CLUSTER_LANCZOS = 41
    CLUSTER_PROBE_DATA = 42
    GUIDED_DENSITY_REFERENCE = 55
    GUIDED_COVERAGE = 56
    SIM_SENSOR_NOISE = 60
    SIM_WHEEL_GAINS = 61
    TRAINING_DATASET = 9100
    TRAINING_TRIPLETS = 9200
    TRAINING_SSL_DATASET = 9300
    TRAINING_SSL = 9400


def derive_rng(seed: int, *keys: int) -> np.random.Generator:
    """The generator of one purpose of one step: ``default_rng([seed, *keys])``."""
    return np.random.default_rng([int(seed), *(int(k) for k in keys)])


def derive_seeds(seed: int, *keys: int, n: int) -> np.ndarray:
    """``(n,) int64`` evaluation seeds in [0, SEED_BOUND) derived from (seed, *keys)."""
    return derive_rng(seed, *keys).integers(0, SEED_BOUND, size=n, dtype=np.int64)
