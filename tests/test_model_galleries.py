"""The galleries of the three-types and two-sensor models (docs/beyond-two-types.md): each
entry is valid under its model and re-simulating it gives the stored features."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from swarmatlas.capability import get_model
from swarmatlas.gallery import gallery, gallery_models, model_gallery
from swarmatlas.genome import GenomeError
from swarmatlas.sim.models import simulate_model

NEW = ("three-types", "two-sensor")
DOCS = Path(__file__).resolve().parents[1] / "docs"


def test_the_paper_gallery_stays_first_and_unchanged() -> None:
    assert gallery_models() == ("paper", *NEW)
    assert len(gallery()) == 23 and gallery()[0].slug == "nested-cycles"
    with pytest.raises(KeyError, match="three-types, two-sensor"):
        model_gallery("paper")
    with pytest.raises(KeyError, match="has no gallery"):
        model_gallery("four-types")


@pytest.mark.parametrize("name", NEW)
def test_entries_validate_under_their_model(name: str) -> None:
    model = get_model(name)
    entries = model_gallery(name)
    assert 3 <= len(entries) <= 8
    assert len({b.slug for b in entries}) == len(entries)
    paper_names = {b.name.lower() for b in gallery()}
    for b in entries:
        assert b.model == name and b.name.lower() not in paper_names
        model.validate_genome(b.genome)  # raises, naming the gene, if it is not the model's
        assert len(b.features) == 5 * (model.n_types + 1)
        assert b.other_seeds and b.seed not in b.other_seeds and b.robustness


@pytest.mark.parametrize("name", NEW)
def test_re_simulating_each_entry_gives_its_stored_features(name: str) -> None:
    entries = model_gallery(name)
    runs = simulate_model(
        np.array([b.genome for b in entries]), [b.seed for b in entries], model=get_model(name)
    )
    stored = np.array([b.features for b in entries])
    np.testing.assert_array_equal(runs.features, stored)


def test_a_genome_means_nothing_under_another_model() -> None:
    b = model_gallery("two-sensor")[0]
    with pytest.raises((GenomeError, ValueError)):
        get_model("three-types").validate_genome(b.genome)


@pytest.mark.parametrize("name", NEW)
def test_the_docs_show_every_entry_with_the_gif_the_app_serves(name: str) -> None:
    """docs/beyond-two-types.md shows each entry; its GIF has the bytes the API renders."""
    from swarmatlas.api.routes.gallery import behaviour_gif

    page = (DOCS / "beyond-two-types.md").read_text(encoding="utf-8")
    for b in model_gallery(name):
        path = DOCS / "images" / "beyond" / name / f"{b.slug}.gif"
        assert f"images/beyond/{name}/{b.slug}.gif" in page and b.name in page
        assert path.read_bytes() == behaviour_gif(b), f"{path} is not what the app renders"
