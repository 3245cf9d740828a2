"""Retraining the ssl embeddings for a capability model with one command (tiny sizes)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.capability import PAPER_MODEL, PRESETS
from swarmatlas.cli import main
from swarmatlas.representations import get_representation
from swarmatlas.representations.models import usable_representations
from swarmatlas.representations.weights import WeightFiles
from swarmatlas.search.novelty import NoveltyConfig
from swarmatlas.sim.models import simulate_model_batch
from swarmatlas.training.ssl_dataset import build_ssl_dataset, load_ssl_dataset
from swarmatlas.training.ssl_model import Architecture
from swarmatlas.workers.tasks import evaluate

TINY = ["--genomes", "6", "--dataset-seeds", "2", "--ticks", "330", "--steps", "2"]
TINY += ["--aware-steps", "2", "--batch-size", "4", "--holdout", "2", "--threads", "1"]


def _fits(model, weights: WeightFiles) -> set[str]:
    return {r.name for r in usable_representations(model, weights) if r.fits}


def test_train_ssl_for_three_types_gives_weights_three_types_can_use(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    data, out = tmp_path / "ds", tmp_path / "three.npz"
    argv = ["train", "ssl", "--model", "three-types", "--data", str(data), "--out", str(out)]
    assert main([*argv, *TINY, "--no-progress"]) == 0
    card = json.loads(out.with_suffix(".json").read_text())
    assert card["dataset"]["model"] == "three-types" and "--model three-types" in card["command"]
    weights = WeightFiles.of(ssl=out)
    three = PRESETS["three-types"]
    assert "ssl-aware" in _fits(three, weights)
    assert "ssl-aware" not in _fits(PAPER_MODEL, weights)  # 3 channel sets, not the paper's 2
    genomes = three.random_genomes(np.random.default_rng(0), 2)
    batch = simulate_model_batch(genomes, [1, 2], model=three, steps=200, trajectory=True)
    vectors = get_representation("ssl-aware", weights, model=three).embed(batch)
    assert vectors.shape == (2, 32) and np.allclose(np.linalg.norm(vectors, axis=1), 1.0)
    # what a search's worker does with these files: a novelty search under three-types can
    # now use ssl-aware
    config = NoveltyConfig(population=4, generations=1, representation="ssl-aware", model=three)
    found = evaluate(genomes, np.array([1, 2]), config.representation, steps=200,
                     weights=weights, model=three)  # fmt: skip
    np.testing.assert_allclose(found, vectors, rtol=1e-6)


def test_a_dataset_of_another_model_is_refused_by_name(tmp_path: Path, capsys) -> None:
    data = tmp_path / "ds"
    build_ssl_dataset(data, size=4, seed=0, steps=100, model=PRESETS["two-sensor"])
    argv = ["train", "ssl", "--model", "three-types", "--data", str(data)]
    assert main([*argv, "--out", str(tmp_path / "w.npz")]) == 2
    assert "two-sensor" in capsys.readouterr().err
    assert main(["train", "ssl", "--model", "nope", "--data", str(data), "--out", "x.npz"]) == 2
    assert "--model" in capsys.readouterr().err


def test_a_models_dataset_records_the_model_and_the_papers_does_not(tmp_path: Path) -> None:
    ds = load_ssl_dataset(build_ssl_dataset(tmp_path / "m", size=3, steps=100,
                                            model=PRESETS["four-types"]))  # fmt: skip
    assert ds.meta["model"] == "four-types" and ds.model is PRESETS["four-types"]
    assert ds.genomes.shape == (3, PRESETS["four-types"].genome_length)
    assert set(np.unique(ds.types)) <= {0, 1, 2, 3}
    paper = load_ssl_dataset(build_ssl_dataset(tmp_path / "p", size=3, steps=100))
    assert "model" not in paper.meta and paper.model is PAPER_MODEL


def test_the_papers_architecture_meta_is_unchanged() -> None:
    assert "n_types" not in Architecture(aware=True).meta()
    assert Architecture(aware=True).in_channels == 16
    assert Architecture(aware=True, n_types=3).in_channels == 24
