"""Capability models: which robots a swarm is made of (types, agents, sensors, gene domain).

A :class:`CapabilityModel` is one immutable value; a genome is valid only together with one.
The paper's model (:data:`PAPER_MODEL`, preset ``paper``) is the default.

Genome layout (L = M*S*2 + (M - 1) + A genes, M types, K sensors, S = 2**K states, A angle genes)::

    wheel genes   for t in 0..M-1, for s in 0..S-1: (left, right) wheel speed   M*S*2 genes
    split genes   f_t = n_t / N for t in 0..M-2 (the last type takes the rest)   M-1 genes
    angle genes   the mounting angle of each sensor in ``angle_genes``          A genes

Sensor state s = sum_k bit_k << k (sensor 0 is bit 0); wheel gene index = (t*S + s)*2 + side
(side 0 left, 1 right). For the paper (M = 2, K = 1, A = 0) this is exactly genome.py's 9 genes
``[vA_l0, vA_r0, vA_l1, vA_r1, vB_l0, vB_r0, vB_l1, vB_r1, eta]``. For M = 1 there is no split
gene; GECCO 2023's two-sensor model (M = 1, K = 2, A = 1) has 8 wheel genes and the angle.

Counts from split genes, type by type for t = 0..M-2: n_t = round(N f_t) (half to even, as
Python's ``round``) clamped to [1, N - (n_0 + ... + n_{t-1}) - (M - 1 - t)], so every later type
keeps at least one agent; the last type takes the rest. The counts are whole, each >= 1, and add
up to N; for M = 2 this is genome.agent_counts (n_A = round(N eta) clamped to [1, N - 1]).
Agent types are ordered type 0 first, then 1, ... (the paper's order).
"""

from swarmatlas.capability.model import (
    MAX_SENSORS,
    MAX_TYPES,
    PAPER_MODEL,
    PAPER_SPLITS,
    PAPER_WHEEL_VALUES,
    PAPER_WORLD,
    CapabilityModel,
)
from swarmatlas.capability.presets import (
    DEFAULT_MODEL,
    GECCO_ANGLES,
    HOMOGENEOUS_EXAMPLES,
    HOMOGENEOUS_SOURCE,
    PRESETS,
    get_model,
    load_model,
    model_names,
)
from swarmatlas.capability.sensors import FOV, LINE_OF_SIGHT, SENSOR_KINDS, SensorSpec

__all__ = [
    "DEFAULT_MODEL",
    "FOV",
    "GECCO_ANGLES",
    "HOMOGENEOUS_EXAMPLES",
    "HOMOGENEOUS_SOURCE",
    "LINE_OF_SIGHT",
    "MAX_SENSORS",
    "MAX_TYPES",
    "PAPER_MODEL",
    "PAPER_SPLITS",
    "PAPER_WHEEL_VALUES",
    "PAPER_WORLD",
    "PRESETS",
    "SENSOR_KINDS",
    "CapabilityModel",
    "SensorSpec",
    "get_model",
    "load_model",
    "model_names",
]
