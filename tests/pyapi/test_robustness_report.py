"""``sa.robustness_report``: the Python API's way to the robustness grid."""

from __future__ import annotations

import pytest

import swarmatlas as sa
from swarmatlas.errors import InvalidInputError

GRID = {"seeds": range(2), "sizes": (12, 24), "gain_spreads": (0.0,), "delays": (0,)}


def test_a_gallery_name_is_judged_by_the_gallery_under_its_own_label() -> None:
    report = sa.robustness_report("Snake", **GRID)
    assert report.judge["label"] == "Snake"
    assert [r.condition.n_agents for r in report.results][:2] == [12, 24]
    assert all(0.0 <= r.share <= 1.0 for r in report.results)
    html = report._repr_html_()
    assert "<svg" in html and "Snake" in html


def test_a_run_gives_the_report_of_its_genome_and_seed() -> None:
    by_name = sa.robustness_report("Snake", **GRID)
    by_run = sa.robustness_report(sa.simulate("Snake", seed=0), label="Snake", **GRID)
    assert by_run.to_csv() == by_name.to_csv()


def test_bad_conditions_name_the_field() -> None:
    with pytest.raises(InvalidInputError, match="sizes"):
        sa.robustness_report("Snake", sizes=(1,))
