"""The sweep's plan: the paper's grid, its validation and its folder layout."""

from __future__ import annotations

from pathlib import Path

import pytest

from swarmatlas.experiments.plan import REPRESENTATIONS, PlanError, SweepConfig, family, is_aware


def test_the_default_sweep_is_the_papers_grid() -> None:
    cfg = SweepConfig()
    assert cfg.representations == REPRESENTATIONS and len(REPRESENTATIONS) == 6
    runs = cfg.runs()
    assert len(runs) == 6 * 2 * 3
    assert {cfg.run_size(r.source) for r in runs} == {5000}
    assert len({r.key(m) for r in runs for m in cfg.methods}) == 108
    assert cfg.k == 20 and (cfg.population, cfg.generations) == (100, 50)
    assert cfg.methods == ("kmedoids", "hierarchical", "spectral")  # guided only when asked
    assert SweepConfig(methods=("kmedoids", "guided")).methods == ("kmedoids", "guided")
    quick = SweepConfig.quick()
    assert (quick.population, quick.generations, quick.samples, quick.steps) == (20, 5, 500, 300)
    assert SweepConfig.from_dict(quick.to_dict()) == quick


def test_folders_and_keys_are_stable() -> None:
    run = SweepConfig().runs()[0]
    assert run.folder(Path("R")) == Path("R/runs/handcrafted/novelty-s0")
    assert run.taxonomy_path(Path("R"), "spectral") == Path(
        "R/taxonomies/handcrafted/novelty-s0/spectral.json"
    )
    assert run.key("kmedoids") == "handcrafted/novelty/kmedoids/s0"
    assert (family("learned-aware"), is_aware("learned-aware"), is_aware("resnet")) == (
        "learned",
        True,
        False,
    )


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"representations": ("handcrafted", "nope")}, "representations must be distinct values"),
        ({"methods": ("kmeans",)}, "methods must be distinct values from kmedoids"),
        ({"sources": ()}, "sources must be distinct"),
        ({"seeds": (-1,)}, "seeds must be integers >= 0"),
        ({"population": 0}, "population must be an integer >= 1"),
        ({"k": 1}, "k must be an integer in \\[2, 5000\\]"),
        ({"samples": 10, "k": 20}, "k must be an integer in \\[2, 10\\]"),
    ],
)
def test_bad_settings_name_the_field(overrides: dict, message: str) -> None:
    with pytest.raises(PlanError, match=message):
        SweepConfig(**overrides)
