"""Which representations a capability model can use, and embedding runs of other models."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.capability import PAPER_MODEL, PRESETS, CapabilityModel
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import random_genomes
from swarmatlas.render.motion import density_slices
from swarmatlas.representations import get_representation, representation_names
from swarmatlas.representations.models import (
    check_usable,
    representation_for,
    usable_representations,
)
from swarmatlas.representations.typed_motion import typed_density_slices
from swarmatlas.representations.weights import WeightFiles
from swarmatlas.sim.models import simulate_model_batch
from swarmatlas.sim.simulate import simulate_batch

COLOUR = {"learned-aware", "resnet-aware"}


def fitting(model: CapabilityModel, weights: WeightFiles | None = None) -> set[str]:
    rows = usable_representations(model, weights or WeightFiles())
    return {r.name for r in rows if r.fits}


def test_every_registered_representation_is_listed_for_every_preset() -> None:
    for model in PRESETS.values():
        rows = usable_representations(model)
        assert sorted(r.name for r in rows) == representation_names()
        assert rows[0].name == "handcrafted-aware"  # the default first
        assert all(r.reason for r in rows)


def test_the_paper_can_use_every_representation() -> None:
    assert fitting(PAPER_MODEL) == set(representation_names())


def test_three_types_cannot_use_the_two_colour_captures_nor_the_shipped_ssl_aware() -> None:
    three = PRESETS["three-types"]
    assert fitting(three) == set(representation_names()) - COLOUR - {"ssl-aware"}
    rows = {r.name: r for r in usable_representations(three)}
    assert rows["handcrafted-aware"].dim == 20 and rows["handcrafted-aware"].available
    assert "3 types" in rows["learned-aware"].reason and not rows["learned-aware"].available
    assert "retrain" in rows["ssl-aware"].reason


def test_models_of_two_types_keep_the_colour_captures() -> None:
    for name in ("fov-noisy", "large"):
        assert COLOUR | {"ssl-aware"} <= fitting(PRESETS[name])
    large = {r.name: r for r in usable_representations(PRESETS["large"])}
    assert "96 agents" in large["learned"].reason  # the honest caveat, still usable


def test_a_world_other_than_the_papers_has_no_picture_representation() -> None:
    big = CapabilityModel(name="big world", n_types=2, n_agents=24, splits=((12, 12),), world=800.0)
    assert fitting(big) == {"handcrafted", "handcrafted-aware"}


def test_check_usable_names_the_field_and_what_the_model_can_use() -> None:
    with pytest.raises(InvalidInputError) as err:
        check_usable("learned-aware", PRESETS["three-types"])
    assert err.value.field == "representation"
    assert "this model can use: handcrafted, handcrafted-aware, learned" in str(err.value).lower()
    with pytest.raises(InvalidInputError) as err:
        check_usable("no-such", PAPER_MODEL)
    assert err.value.field == "representation"
    check_usable("learned-aware", PAPER_MODEL)  # fits: no error


def test_the_paper_gets_the_registered_objects() -> None:
    for name in ("handcrafted", "handcrafted-aware", "learned", "ssl-aware"):
        assert representation_for(name, PAPER_MODEL) is get_representation(name)
        assert get_representation(name, model=PAPER_MODEL) is get_representation(name)


def _runs(model: CapabilityModel, b: int = 3, steps: int = 200, trajectory: bool = True):
    genomes = model.random_genomes(np.random.default_rng(5), 3)[:b]
    return simulate_model_batch(
        genomes, np.arange(b), model=model, steps=steps, trajectory=trajectory
    )


@pytest.mark.parametrize("preset", ["three-types", "four-types", "two-sensor", "homogeneous"])
def test_handcrafted_reads_features_of_any_width(preset: str) -> None:
    model = PRESETS[preset]
    batch = _runs(model, trajectory=False)
    aware = get_representation("handcrafted-aware", model=model).embed(batch)
    assert aware.shape == (3, 5 * (model.n_types + 1))
    np.testing.assert_array_equal(aware, batch.aware)
    agnostic = get_representation("handcrafted", model=model).embed(batch)
    np.testing.assert_array_equal(agnostic, batch.aware[:, -5:])


def test_the_papers_width_refuses_a_wider_batch_with_a_hint() -> None:
    batch = _runs(PRESETS["three-types"], trajectory=False)
    with pytest.raises(ValueError, match="model="):
        get_representation("handcrafted-aware").embed(batch)


@pytest.mark.parametrize("preset", ["three-types", "two-sensor"])
@pytest.mark.parametrize("name", ["learned", "ssl"])
def test_image_representations_embed_runs_of_other_models(preset: str, name: str) -> None:
    model = PRESETS[preset]
    batch = _runs(model)
    rep = get_representation(name, model=model)
    vectors = rep.embed(batch)
    assert vectors.shape == (3, rep.dim) and np.isfinite(vectors).all()
    alone = rep.embed(_runs(model, b=1))  # row 0 depends only on run 0
    np.testing.assert_array_equal(alone[0], vectors[0])


def test_a_colour_representation_is_refused_for_three_types() -> None:
    with pytest.raises(InvalidInputError) as err:
        get_representation("learned-aware", model=PRESETS["three-types"])
    assert err.value.field == "representation"


def test_the_typed_kernel_is_the_papers_for_two_types() -> None:
    batch = simulate_batch(random_genomes(np.random.default_rng(1), 2), [3, 4], steps=120,
                           trajectory=True)  # fmt: skip
    assert batch.trajectories is not None
    for t in batch.trajectories:
        pos = np.ascontiguousarray(t.positions[-80:])
        want = np.zeros((16, 25, 25), np.float32)
        got = np.zeros((16, 25, 25), np.float32)
        density_slices(pos, t.types, True, 8, 25, want)
        typed_density_slices(pos, t.types.astype(np.int64), 2, 8, 25, got)
        np.testing.assert_array_equal(got, want)


def _ssl_file(tmp_path: Path, n_types: int) -> Path:
    """A weights file whose type-aware network reads ``n_types`` channel sets (random)."""
    rng = np.random.default_rng(0)
    params: dict[str, np.ndarray] = {}
    for prefix, channels, aware in (("agnostic.", 8, False), ("aware.", 8 * n_types, True)):
        shapes = {"conv1.weight": (4, channels, 3, 3), "conv1.bias": (4,),
                  "fc1.weight": (6, 8), "fc1.bias": (6,)}  # fmt: skip
        for key, shape in shapes.items():
            params[prefix + key] = rng.normal(0, 0.3, shape).astype(np.float32)
        meta = {"strides": [2], "grid": 25, "slices": 8, "normalise": True, "aware": aware}
        params[prefix + "meta"] = np.array(json.dumps(meta))
    path = tmp_path / f"ssl{n_types}.npz"
    np.savez(path, **params)  # type: ignore[arg-type]
    return path


def test_an_ssl_aware_network_retrained_for_three_types_fits_three_types_only(
    tmp_path: Path,
) -> None:
    weights = WeightFiles.of(ssl=_ssl_file(tmp_path, 3))
    three = PRESETS["three-types"]
    assert "ssl-aware" in fitting(three, weights)
    assert "ssl-aware" not in fitting(PAPER_MODEL, weights)
    rep = get_representation("ssl-aware", weights, model=three)
    vectors = rep.embed(_runs(three))
    assert vectors.shape == (3, 6) and np.isfinite(vectors).all()
    with pytest.raises(ValueError, match="trained for 3 types"):
        rep.embed(_runs(PRESETS["four-types"]))


def test_resnet_embeds_a_three_types_run_from_its_grey_capture(weight_files: WeightFiles) -> None:
    pytest.importorskip("torch")
    three = PRESETS["three-types"]
    rep = get_representation("resnet", weight_files, model=three)
    vectors = rep.embed(_runs(three, b=2))
    assert vectors.shape == (2, 512) and np.isfinite(vectors).all()
    with pytest.raises(InvalidInputError):
        get_representation("resnet-aware", weight_files, model=three)


def test_ssl_aware_is_checked_against_the_weights_it_is_built_from() -> None:
    three = PRESETS["three-types"]
    check_usable("ssl-aware", three)  # files not known yet: a retrained file may fit
    with pytest.raises(InvalidInputError) as err:
        check_usable("ssl-aware", three, WeightFiles())  # the shipped network reads 2 types
    assert err.value.field == "representation" and "retrain" in str(err.value)
    with pytest.raises(InvalidInputError):
        get_representation("ssl-aware", WeightFiles(), model=three)
