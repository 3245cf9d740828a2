"""A capability model as JSON: strict parsing with the JSON path of whatever is wrong.

The format (``version`` 1) is the model's fields by name, sensors as objects; an unlimited
``range`` is ``null`` (JSON has no infinity). ``wheel_values``, ``world``, ``angle_genes``,
``angle_values`` and every sensor field but ``kind`` may be left out (the paper's values).
An unknown key, a wrong type or a value out of range raises :class:`InvalidInputError` whose
``field`` is the path, e.g. ``sensors[1].half_angle``.
"""

from __future__ import annotations

import math
from typing import Any

from swarmatlas.capability.model import PAPER_WHEEL_VALUES, PAPER_WORLD, CapabilityModel
from swarmatlas.capability.sensors import SENSOR_KINDS, SensorSpec
from swarmatlas.errors import InvalidInputError

VERSION = 1
_MODEL_KEYS = {
    "version": False,
    "name": True,
    "n_types": True,
    "n_agents": True,
    "splits": True,
    "sensors": True,
    "wheel_values": False,
    "world": False,
    "angle_genes": False,
    "angle_values": False,
}
_SENSOR_KEYS = {
    "kind": True,
    "angle": False,
    "half_angle": False,
    "range": False,
    "sees": False,
    "false_positive": False,
    "false_negative": False,
}


def to_json(model: CapabilityModel) -> dict[str, Any]:
    """The model as plain JSON values (lists, numbers, strings, null)."""
    return {
        "version": VERSION,
        "name": model.name,
        "n_types": model.n_types,
        "n_agents": model.n_agents,
        "splits": [list(split) for split in model.splits],
        "sensors": [_sensor_json(spec) for spec in model.sensors],
        "wheel_values": list(model.wheel_values),
        "world": model.world,
        "angle_genes": list(model.angle_genes),
        "angle_values": list(model.angle_values),
    }


def _sensor_json(spec: SensorSpec) -> dict[str, Any]:
    return {
        "kind": spec.kind,
        "angle": spec.angle,
        "half_angle": spec.half_angle,
        "range": None if math.isinf(spec.range) else spec.range,
        "sees": spec.sees,
        "false_positive": spec.false_positive,
        "false_negative": spec.false_negative,
    }


def _bad(where: str, allowed: str, got: Any) -> InvalidInputError:
    return InvalidInputError(f"{where} must be {allowed}, got {got!r}", field=where)


def _check_keys(data: Any, keys: dict[str, bool], where: str) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise _bad(where or "model", "a JSON object", data)
    prefix = f"{where}." if where else ""
    for key in data:
        if key not in keys:
            raise InvalidInputError(
                f"{prefix}{key} is not a field of a capability model"
                f"{' sensor' if where else ''}; allowed: {', '.join(keys)}",
                field=f"{prefix}{key}",
            )
    for key, required in keys.items():
        if required and key not in data:
            raise InvalidInputError(f"{prefix}{key} is required", field=f"{prefix}{key}")
    return data


def _int(value: Any, where: str) -> int:
    if not isinstance(value, int) or isinstance(value, bool):
        raise _bad(where, "a whole number", value)
    return value


def _float(value: Any, where: str) -> float:
    if not isinstance(value, int | float) or isinstance(value, bool) or not math.isfinite(value):
        raise _bad(where, "a finite number", value)
    return float(value)


def _list(value: Any, where: str) -> list[Any]:
    if not isinstance(value, list):
        raise _bad(where, "a JSON list", value)
    return value


def _sensor(data: Any, where: str) -> SensorSpec:
    d = _check_keys(data, _SENSOR_KEYS, where)
    kind = d["kind"]
    if kind not in SENSOR_KINDS:
        raise _bad(f"{where}.kind", f"one of {', '.join(SENSOR_KINDS)}", kind)
    half = d.get("half_angle")
    rng = d.get("range")
    sees = d.get("sees")
    spec_args: dict[str, Any] = {
        "kind": kind,
        "angle": _float(d.get("angle", 0.0), f"{where}.angle"),
        "half_angle": None if half is None else _float(half, f"{where}.half_angle"),
        "range": math.inf if rng is None else _float(rng, f"{where}.range"),
        "sees": None if sees is None else _int(sees, f"{where}.sees"),
        "false_positive": _float(d.get("false_positive", 0.0), f"{where}.false_positive"),
        "false_negative": _float(d.get("false_negative", 0.0), f"{where}.false_negative"),
    }
    try:
        return SensorSpec(**spec_args)
    except InvalidInputError as exc:  # the spec names "sensor.x"; give the JSON path instead
        leaf = (exc.field or "sensor").removeprefix("sensor")
        message = str(exc).replace("sensor.", f"{where}.", 1)
        raise InvalidInputError(message, field=f"{where}{leaf}") from None


def from_json(data: Any) -> CapabilityModel:
    """Parse :func:`to_json`'s form strictly (see the module docs); returns an equal model."""
    d = _check_keys(data, _MODEL_KEYS, "")
    if "version" in d and (_int(d["version"], "version") != VERSION):
        raise _bad("version", f"{VERSION} (the only format there is)", d["version"])
    if not isinstance(d["name"], str):
        raise _bad("name", "a string", d["name"])
    splits = tuple(
        tuple(_int(c, f"splits[{i}][{t}]") for t, c in enumerate(_list(s, f"splits[{i}]")))
        for i, s in enumerate(_list(d["splits"], "splits"))
    )
    sensors = tuple(
        _sensor(s, f"sensors[{k}]") for k, s in enumerate(_list(d["sensors"], "sensors"))
    )
    wheel = d.get("wheel_values", list(PAPER_WHEEL_VALUES))
    angle_values = d.get("angle_values", [])
    return CapabilityModel(
        name=d["name"],
        n_types=_int(d["n_types"], "n_types"),
        n_agents=_int(d["n_agents"], "n_agents"),
        splits=splits,
        sensors=sensors,
        wheel_values=tuple(
            _float(v, f"wheel_values[{i}]") for i, v in enumerate(_list(wheel, "wheel_values"))
        ),
        world=_float(d.get("world", PAPER_WORLD), "world"),
        angle_genes=tuple(
            _int(k, f"angle_genes[{i}]")
            for i, k in enumerate(_list(d.get("angle_genes", []), "angle_genes"))
        ),
        angle_values=tuple(
            _float(v, f"angle_values[{i}]")
            for i, v in enumerate(_list(angle_values, "angle_values"))
        ),
    )
