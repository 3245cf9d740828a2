"""The named capability models, and choosing a model by name or from a JSON file.

Every number's source is in docs/capability-models.md. Adding a model is one entry in
:data:`PRESETS` (and its tests).
"""

from __future__ import annotations

import itertools
import json
import math
import os
from pathlib import Path

from swarmatlas.capability.model import PAPER_MODEL, PAPER_SPLITS, CapabilityModel
from swarmatlas.capability.sensors import FOV, LINE_OF_SIGHT, SensorSpec
from swarmatlas.errors import InvalidInputError

DEFAULT_MODEL = "paper"


def multiple_splits(n_agents: int, n_types: int, step: int) -> tuple[tuple[int, ...], ...]:
    """Every split of ``n_agents`` into ``n_types`` positive multiples of ``step``, in
    descending lexicographic order (so neighbours in the list differ by one ``step`` move)."""
    parts = range(step, n_agents, step)
    found = [c for c in itertools.product(parts, repeat=n_types) if sum(c) == n_agents]
    return tuple(sorted(found, reverse=True))


#: GECCO 2023 two-sensor model: the second sensor's angle k*pi/8, k = -7..7 (anchors).
GECCO_ANGLES: tuple[float, ...] = tuple(k * math.pi / 8 for k in range(-7, 8))
#: The authors' field-of-view sensor: HeRo's half-angle 0.12 rad and range 300 (AAMAS'25, SBD
#: SimCLR-NS.py) with GenomeFOVSensor's default noise fp 0.1, fn 0.05 (RSS sensors/).
NOISY_FOV = SensorSpec(
    kind=FOV, half_angle=0.12, range=300.0, false_positive=0.1, false_negative=0.05
)

PRESETS: dict[str, CapabilityModel] = {
    "paper": PAPER_MODEL,
    "homogeneous": CapabilityModel(name="homogeneous", n_types=1, n_agents=24, splits=((24,),)),
    "three-types": CapabilityModel(
        name="three-types", n_types=3, n_agents=24, splits=multiple_splits(24, 3, 4)
    ),
    "four-types": CapabilityModel(
        name="four-types", n_types=4, n_agents=24, splits=multiple_splits(24, 4, 4)
    ),
    "two-sensor": CapabilityModel(
        name="two-sensor",
        n_types=1,
        n_agents=24,
        splits=((24,),),
        sensors=(SensorSpec(kind=LINE_OF_SIGHT), SensorSpec(kind=LINE_OF_SIGHT)),
        angle_genes=(1,),
        angle_values=GECCO_ANGLES,
    ),
    "fov-noisy": CapabilityModel(
        name="fov-noisy", n_types=2, n_agents=24, splits=PAPER_SPLITS, sensors=(NOISY_FOV,)
    ),
    "large": CapabilityModel(
        name="large",
        n_types=2,
        n_agents=96,
        splits=tuple((4 * a, 4 * b) for a, b in PAPER_SPLITS),  # the paper's eta list at N = 96
    ),
}

#: Homogeneous controllers [v_l0, v_r0, v_l1, v_r1] labelled by behaviour: the canonical examples
#: of the authors' simulator (SIM demo/simulation/*.py, reference-spec.md §12.3). They run on the
#: ``homogeneous`` model as they are (one type, no split gene).
HOMOGENEOUS_EXAMPLES: dict[str, tuple[float, float, float, float]] = {
    "aggregation": (-0.7, -1.0, 1.0, -1.0),
    "cyclic pursuit": (-0.7, 0.3, 1.0, 1.0),
    "dispersal": (0.2, 0.7, -0.5, -0.1),
    "milling": (0.65, 1.0, 0.4, 0.5),
    "wall-following": (1.0, 0.98, 1.0, 1.0),
    "random": (-0.83, -0.75, 0.27, -0.57),
}
HOMOGENEOUS_SOURCE = "RobotSwarmSimulator demo/simulation/*.py (reference-spec.md §12.3)"


def model_names() -> tuple[str, ...]:
    """The preset names, the default first."""
    return tuple(PRESETS)


def get_model(name: str) -> CapabilityModel:
    """The preset called ``name``; :class:`InvalidInputError` (field ``model``) lists the names."""
    try:
        return PRESETS[name]
    except (KeyError, TypeError):
        raise InvalidInputError(
            f"model {name!r} is not a capability model; the presets are "
            f"{', '.join(PRESETS)} (or give a JSON file)",
            field="model",
        ) from None


def load_model(text_or_path: str | os.PathLike[str]) -> CapabilityModel:
    """A preset name, or the path of a JSON file holding :meth:`CapabilityModel.to_json`'s form.

    Raises:
        InvalidInputError: an unknown name, a missing or unreadable file, a file that does not
            parse (naming the file and the JSON error), or a model not allowed (``field`` the
            JSON path, prefixed by the file's name in the message).
    """
    if isinstance(text_or_path, str) and text_or_path in PRESETS:
        return PRESETS[text_or_path]
    path = Path(text_or_path)
    looks_like_file = path.suffix.lower() == ".json" or os.sep in str(text_or_path)
    if not path.is_file():
        if looks_like_file:
            raise InvalidInputError(f"model file {str(path)!r} does not exist", field="model")
        return get_model(str(text_or_path))
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise InvalidInputError(
            f"model file {str(path)!r} cannot be read: {exc}", field="model"
        ) from None
    except json.JSONDecodeError as exc:
        raise InvalidInputError(
            f"model file {str(path)!r} is not JSON: {exc.msg} at line {exc.lineno} column "
            f"{exc.colno}",
            field="model",
        ) from None
    try:
        return CapabilityModel.from_json(data)
    except InvalidInputError as exc:
        raise InvalidInputError(f"model file {str(path)!r}: {exc}", field=exc.field) from None
