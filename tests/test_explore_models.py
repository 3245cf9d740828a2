"""scripts/explore_models.py: the search behind docs/beyond-two-types.md reproduces from a seed."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType

import numpy as np

from swarmatlas.capability import get_model
from swarmatlas.gallery import gallery

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "explore_models.py"


def load() -> ModuleType:
    spec = importlib.util.spec_from_file_location("explore_models", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_paper_parts_recombine_the_papers_type_controllers_under_the_model() -> None:
    explore = load()
    model = get_model("three-types")
    genomes = explore.paper_parts(model, np.random.default_rng(3), 50)
    model.validate_genomes(genomes)
    parts = {tuple(b.genome[i : i + 4]) for b in gallery() for i in (0, 4)}
    for g in genomes:
        assert all(tuple(g[4 * t : 4 * t + 4]) in parts for t in range(3))
        assert tuple(int(c) for c in model.counts(g)) in model.splits


def test_the_same_arguments_give_the_same_files(tmp_path: Path) -> None:
    explore = load()
    args = ["--model", "two-sensor", "--samples", "60", "--k", "3", "--seed", "4", "--structured"]
    for run in ("a", "b"):
        explore.main([*args, "--out", str(tmp_path / run)])
    for name in ("archive.npz", "medoids.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    rows = json.loads((tmp_path / "a" / "medoids.json").read_text())
    archive = np.load(tmp_path / "a" / "archive.npz")
    assert len(rows) == 3 and sum(r["size"] for r in rows) <= 60
    for r in rows:  # each medoid names its row of the (unfiltered) archive
        np.testing.assert_array_equal(archive["genomes"][r["index"]], r["genome"])
        assert r["seed"] == 4_000_000 + r["index"]
