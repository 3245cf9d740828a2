"""Bad input names its field (the JSON path) and what is allowed."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest

from swarmatlas.capability import PRESETS, CapabilityModel, SensorSpec, get_model, load_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError


def _two_sensor_json() -> dict:
    return PRESETS["two-sensor"].to_json()


def _with(path: str, value: object) -> dict:
    """The two-sensor preset's JSON with one value at ``path`` (``a.b[1].c``) replaced;
    ``value`` ``...`` deletes the key."""
    data = _two_sensor_json()
    tokens = path.replace("]", "").replace("[", ".").split(".")
    node: object = data
    for t in tokens[:-1]:
        node = node[int(t)] if t.isdigit() else node[t]  # type: ignore[index]
    last = tokens[-1]
    key: object = int(last) if last.isdigit() else last
    if value is ...:
        del node[key]  # type: ignore[attr-defined]
    else:
        node[key] = value  # type: ignore[index]
    return data


CASES = [
    ("surprise", 1, "surprise", "allowed: version, name"),
    ("name", 3, "name", "a string"),
    ("name", "", "name", "1 to 80 characters"),
    ("n_types", 0, "n_types", "1 to 4"),
    ("n_types", 5, "n_types", "1 to 4"),
    ("n_types", 1.0, "n_types", "a whole number"),
    ("n_types", True, "n_types", "a whole number"),
    ("n_agents", 1, "n_agents", "[2, 200]"),
    ("n_agents", 201, "n_agents", "[2, 200]"),
    ("n_agents", ..., "n_agents", "required"),
    ("splits", [], "splits", "at least one split"),
    ("splits", [[23]], "splits[0]", "add up to n_agents = 24"),
    ("splits", [[24], [24]], "splits[1]", "repeats"),
    ("splits", [[12, 12]], "splits[0]", "1 whole counts"),
    ("splits", [[0]], "splits[0][0]", ">= 1"),
    ("splits", [[24.0]], "splits[0][0]", "a whole number"),
    ("splits", "24", "splits", "a JSON list"),
    ("sensors", [], "sensors", "1 or 2 sensors"),
    ("sensors", [{"kind": "line-of-sight"}] * 3, "sensors", "1 or 2 sensors"),
    ("sensors[1]", 7, "sensors[1]", "a JSON object"),
    ("sensors[1].kind", "sonar", "sensors[1].kind", "line-of-sight, fov"),
    ("sensors[1].kind", ..., "sensors[1].kind", "required"),
    ("sensors[1].colour", "red", "sensors[1].colour", "allowed: kind, angle"),
    ("sensors[1].half_angle", 0.3, "sensors[1].half_angle", "null for a line-of-sight"),
    ("sensors[1].angle", 4.0, "sensors[1].angle", "[-pi, pi]"),
    ("sensors[1].angle", "up", "sensors[1].angle", "a finite number"),
    ("sensors[1].range", 0, "sensors[1].range", "> 0"),
    ("sensors[1].range", -3.0, "sensors[1].range", "> 0"),
    ("sensors[1].sees", 1, "sensors[1].sees", "[0, 0]"),
    ("sensors[1].sees", -1, "sensors[1].sees", "type index >= 0"),
    ("sensors[1].false_positive", 1.5, "sensors[1].false_positive", "[0, 1]"),
    ("sensors[0].false_negative", -0.1, "sensors[0].false_negative", "[0, 1]"),
    ("wheel_values", [0.0], "wheel_values", "at least 2"),
    ("wheel_values", [0.0, 0.5, 0.5], "wheel_values[2]", "strictly increasing"),
    ("wheel_values", [0.0, None], "wheel_values[1]", "a finite number"),
    ("world", 0, "world", "> 0"),
    ("world", "big", "world", "a finite number"),
    ("angle_genes", [2], "angle_genes[0]", "[0, 1]"),
    ("angle_genes", [1, 1], "angle_genes[1]", "distinct"),
    ("angle_genes", [], "angle_values", "empty when no sensor angle"),
    ("angle_values", [], "angle_values", "at least 1"),
    ("angle_values", [0.0, 3.5], "angle_values[1]", "[-pi, pi]"),
    ("version", 2, "version", "the only format"),
]


@pytest.mark.parametrize(("path", "value", "field", "allowed"), CASES)
def test_bad_json_names_the_field_and_what_is_allowed(path, value, field, allowed):
    data = _with(path, value)
    with pytest.raises(InvalidInputError) as err:
        CapabilityModel.from_json(data)
    assert err.value.field == field
    assert allowed in str(err.value) and field in str(err.value)


def test_every_case_changes_a_valid_model():
    assert CapabilityModel.from_json(copy.deepcopy(_two_sensor_json())) == PRESETS["two-sensor"]


def test_a_fov_sensor_needs_its_half_angle():
    data = PRESETS["fov-noisy"].to_json()
    for value, allowed in ((None, "required"), (0.0, "(0, pi]"), (4.0, "(0, pi]")):
        data["sensors"][0]["half_angle"] = value
        with pytest.raises(InvalidInputError) as err:
            CapabilityModel.from_json(data)
        assert err.value.field == "sensors[0].half_angle" and allowed in str(err.value)


def test_a_model_is_a_json_object():
    bad: object
    for bad in ([], "paper", None):
        with pytest.raises(InvalidInputError, match="a JSON object"):
            CapabilityModel.from_json(bad)


def test_constructing_a_bad_model_in_python_names_the_field():
    with pytest.raises(InvalidInputError) as err:
        CapabilityModel(name="x", n_types=3, n_agents=2, splits=((1, 1),))
    assert err.value.field == "n_agents"
    with pytest.raises(InvalidInputError) as err:
        SensorSpec(kind="fov", half_angle=0.1, false_negative=math.nan)
    assert err.value.field == "sensor.false_negative"
    bad_sees = (SensorSpec(sees=3),)
    with pytest.raises(InvalidInputError) as err:
        CapabilityModel(name="x", n_types=2, n_agents=4, splits=((2, 2),), sensors=bad_sees)
    assert err.value.field == "sensors[0].sees"


def test_an_unknown_name_lists_the_presets(tmp_path):
    for call in (get_model, load_model):
        with pytest.raises(InvalidInputError) as err:
            call("five-types")
        assert err.value.field == "model"
        assert all(name in str(err.value) for name in PRESETS)


def test_a_model_file_that_does_not_parse_names_the_file_and_the_error(tmp_path):
    path = tmp_path / "mine.json"
    path.write_text('{"name": "mine", "n_types": 2,,}')
    with pytest.raises(InvalidInputError) as err:
        load_model(str(path))
    assert err.value.field == "model"
    assert "mine.json" in str(err.value) and "line 1 column" in str(err.value)


def test_a_missing_model_file_and_a_bad_model_in_a_file(tmp_path):
    with pytest.raises(InvalidInputError, match="does not exist"):
        load_model(str(tmp_path / "nowhere.json"))
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(_with("sensors[1].range", -1)))
    with pytest.raises(InvalidInputError) as err:
        load_model(path)
    assert err.value.field == "sensors[1].range" and "bad.json" in str(err.value)


@pytest.mark.parametrize(
    ("name", "genome", "message"),
    [
        ("three-types", [0.0] * 13, r"exactly 14 genes \[t0_s0_left"),
        ("three-types", [0.0] * 12 + [0.5, 0.5], r"gene 13 \(t1_fraction\).*less than 1"),
        ("three-types", [0.0] * 12 + [0.0, 0.5], r"gene 12 \(t0_fraction\).*\(0, 1\)"),
        ("three-types", [0.0] * 11 + [1.2, 0.3, 0.3], r"gene 11 \(t2_s1_right\).*\[-1, 1\]"),
        ("four-types", [0.0] * 16 + [0.3, 0.3, math.nan], r"gene 18 \(t2_fraction\).*finite"),
        ("homogeneous", [0.0, 0.0, 0.0, 0.0, 0.5], r"exactly 4 genes"),
        ("two-sensor", [0.0] * 8 + [-3.0], r"gene 8 \(sensor1_angle\).*radians"),
    ],
)
def test_a_bad_genome_names_the_gene(name, genome, message):
    with pytest.raises(GenomeError, match=message):
        PRESETS[name].validate_genome(genome)


def test_a_split_that_does_not_add_up_is_refused():
    m = PRESETS["three-types"]
    with pytest.raises(GenomeError, match="adding up to 24"):
        m.split_genes((8, 8, 7))
    assert m.split_genes((8, 8, 8)) == pytest.approx(np.array([1 / 3, 1 / 3]))
