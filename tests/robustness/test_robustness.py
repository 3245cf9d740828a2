"""The judge's decision, the interval, the grid's checks, and a whole report's determinism."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.errors import InvalidInputError
from swarmatlas.gallery import gallery
from swarmatlas.learning import Scale
from swarmatlas.robustness import (
    NoiseLevel,
    RobustnessRequest,
    gallery_taxonomy,
    make_judge,
    report_from_json,
    robustness,
    wilson_interval,
)
from swarmatlas.robustness.judge import gallery_gap

UNIT = Scale(mean=np.zeros(2), std=np.ones(2))
EXAMPLES = np.array([[0.0, 0.0], [0.2, 0.0], [5.0, 5.0], [5.2, 5.0]])
LABELS = ["Milling", "Milling", "Dispersal", "Dispersal"]


def test_the_classifier_keeps_the_behaviour_while_the_nearest_label_is_the_discoverys() -> None:
    judge = make_judge(
        scale=UNIT, vectors=EXAMPLES, labels=LABELS, nominal=EXAMPLES[0], label="Milling", gap=1.0
    )
    assert judge.rule == "classifier" and judge.threshold is None
    runs = np.array([[0.1, 0.1], [2.4, 2.4], [2.6, 2.6], [5.0, 4.9]])
    assert judge.same(runs).tolist() == [True, True, False, False]
    other = make_judge(
        scale=UNIT, vectors=EXAMPLES, labels=LABELS, nominal=EXAMPLES[2], label="Dispersal", gap=1.0
    )
    assert other.same(runs).tolist() == [False, False, True, True]


def test_an_unlabelled_discovery_keeps_the_label_the_model_gives_its_own_run() -> None:
    judge = make_judge(
        scale=UNIT,
        vectors=EXAMPLES,
        labels=LABELS,
        nominal=np.array([4.0, 4.0]),
        label=None,
        gap=1.0,
    )
    assert judge.label == "Dispersal" and "no label" in judge.reason


def test_with_one_label_the_report_says_so_and_falls_back_to_the_distance_rule() -> None:
    judge = make_judge(
        scale=UNIT,
        vectors=EXAMPLES[:2],
        labels=LABELS[:2],
        nominal=np.array([1.0, 1.0]),
        label="Milling",
        gap=0.5,
    )
    assert judge.rule == "distance" and judge.threshold == 0.5
    assert "1 label" in judge.reason and "needs at least 2" in judge.reason
    runs = np.array([[1.0, 1.4], [1.0, 1.6], [0.0, 0.0]])
    assert judge.same(runs).tolist() == [True, False, False]


def test_the_gallery_gap_is_half_the_median_distance_to_another_behaviour() -> None:
    v = np.array([[0.0, 0.0], [0.0, 0.1], [3.0, 0.0], [3.0, 0.1]])
    assert gallery_gap(UNIT, v, ["a", "a", "b", "b"]) == pytest.approx(1.5)


@pytest.mark.parametrize(
    ("same", "n", "low", "high"),
    [(8, 10, 0.4902, 0.9433), (0, 10, 0.0, 0.2775), (10, 10, 0.7225, 1.0), (5, 10, 0.2366, 0.7634)],
)
def test_the_wilson_interval_matches_its_published_values(same, n, low, high) -> None:
    lo, hi = wilson_interval(same, n)
    assert lo == pytest.approx(low, abs=1e-4) and hi == pytest.approx(high, abs=1e-4)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"seeds": ()}, "seeds"),
        ({"seeds": (1, 1)}, "seeds"),
        ({"sizes": (1,)}, "sizes"),
        ({"noise": (NoiseLevel(0.0, 1.2),)}, "noise"),
        ({"gain_spreads": (float("nan"),)}, "gain_spreads"),
        ({"delays": (True,)}, "delays"),
        (
            {
                "seeds": tuple(range(50)),
                "sizes": (10, 20, 30, 40, 50, 60),
                "delays": (0, 1, 2, 3, 4, 5),
                "gain_spreads": (0.0, 0.1),
            },
            "seeds",
        ),
    ],
)
def test_a_grid_beyond_the_limits_names_the_field(kwargs, field) -> None:
    with pytest.raises(InvalidInputError) as err:
        RobustnessRequest(**kwargs)
    assert err.value.field == field and field in str(err.value)


def test_the_default_grid_is_sizes_x_noise_x_gains_x_delays() -> None:
    req = RobustnessRequest()
    assert len(req.conditions) == 3 * 2 * 2 * 2 and req.runs == 240
    assert req.conditions[0].perturbation.nominal
    assert RobustnessRequest.from_json(req.to_json()) == req


def test_the_same_request_gives_the_same_report_and_it_round_trips() -> None:
    spiral = next(b for b in gallery() if b.name == "Spiral")
    req = RobustnessRequest(
        seeds=(0, 1, 2),
        sizes=(12, 24),
        noise=(NoiseLevel(0.1, 0.1),),
        gain_spreads=(0.2,),
        delays=(3,),
    )
    a = robustness(spiral.genome, gallery_taxonomy(), label="Spiral", steps=300, request=req)
    b = robustness(spiral.genome, gallery_taxonomy(), label="Spiral", steps=300, request=req)
    assert np.array_equal(a.vectors, b.vectors) and a.results == b.results
    assert a.judge["rule"] == "classifier" and len(a.judge["labels"]) == 23
    back = report_from_json(a.to_json())
    assert back.results == a.results and np.array_equal(back.vectors, a.vectors)
    assert a.to_csv().splitlines()[0].startswith("n_agents,false_positive,false_negative")


def test_the_heat_map_svg_has_a_cell_per_condition_with_its_interval_on_hover() -> None:
    import xml.etree.ElementTree as ET

    from swarmatlas.robustness import heat_map_svg

    milling = next(b for b in gallery() if b.name == "Milling")
    req = RobustnessRequest(
        seeds=(0, 1),
        sizes=(12, 24),
        noise=(NoiseLevel(), NoiseLevel(0.2)),
        gain_spreads=(0.0,),
        delays=(0,),
    )
    report = robustness(milling.genome, gallery_taxonomy(), label="Milling", steps=200, request=req)
    root = ET.fromstring(heat_map_svg(report))
    ns = "{http://www.w3.org/2000/svg}"
    titles = [t.text or "" for t in root.iter(f"{ns}title")]
    assert len(titles) == 4 and all("95 % CI" in t and "of 2 runs" in t for t in titles)
    assert titles[0].startswith("N = 12, no noise") and "noise 20 % / 0 %" in titles[2]
    shown = [int(t.text or "") for g in root.iter(f"{ns}g") for t in g.iter(f"{ns}text")]
    assert shown == [round(100 * r.share) for r in report.results]


def test_grid_fields_may_be_given_to_the_function_directly() -> None:
    milling = next(b for b in gallery() if b.name == "Milling")
    report = robustness(
        milling.genome,
        gallery_taxonomy(),
        label="Milling",
        steps=100,
        seeds=range(3),
        sizes=(12,),
        noise=[(0.1, 0.2)],
        gain_spreads=(0.0,),
        delays=(1,),
    )
    (only,) = report.results
    assert (only.condition.false_positive, only.condition.false_negative) == (0.1, 0.2)
    assert only.condition.delay == 1 and only.runs == 3
    with pytest.raises(InvalidInputError, match="colour"):
        robustness(milling.genome, gallery_taxonomy(), steps=100, colour="red")
