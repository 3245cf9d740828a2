"""The study layer's pure parts: stored conditions, session options (the budget applied, the
suggestions hook), answers, statistics, agreement, what counts as a decision."""

from __future__ import annotations

import math
from typing import Any

import pytest

from swarmatlas.errors import InvalidInputError
from swarmatlas.store.models import DecisionEvent, Participant, Study
from swarmatlas.studies.definition import condition_record, suggestion_mode
from swarmatlas.studies.progress import check_answers
from swarmatlas.studies.results import behaviours, is_decision, jaccard, stat
from swarmatlas.studies.service import session_options

HIL_NS = {
    "seed": 5,
    "n_agents": 24,
    "steps": 1200,
    "representation": "handcrafted-aware",
    "population": 100,
    "generations": 50,
    "novelty_k": None,
    "top": 3,
}


def test_a_condition_is_stored_with_a_title_every_budget_key_and_named_items() -> None:
    rec = condition_record(
        0,
        {
            "mode": "hil-ns",
            "options": HIL_NS,
            "budget": {"minutes": 3},
            "questionnaire": {
                "items": [{"kind": "likert", "id": None}, {"kind": "free-text", "id": "why"}]
            },
        },
    )
    assert rec["title"] == "HIL-NS" and rec["budget"] == {
        "generations": None,
        "pages": None,
        "minutes": 3,
    }
    assert [i["id"] for i in rec["questionnaire"]["items"]] == ["q1", "why"]
    with pytest.raises(InvalidInputError) as info:
        condition_record(
            2,
            {
                "mode": "hil-rand",
                "questionnaire": {
                    "items": [{"kind": "likert", "id": "a"}, {"kind": "likert", "id": "a"}]
                },
            },
        )
    assert info.value.field == "conditions[2].questionnaire.items[1].id"


def _session(
    mode: str,
    options: dict[str, Any],
    budget: dict[str, Any],
    *,
    vary: bool = False,
    number: int = 3,
) -> tuple[int, dict[str, Any]]:
    cond = condition_record(
        0, {"mode": mode, "options": options, "budget": budget, "vary_seed": vary}
    )
    study = Study(name="s", conditions=[cond], own_suggestions=True)
    person = Participant(study_id=1, number=number, code="X", token_hash="h", taxonomy_id=1)
    seed, typed = session_options(study, cond, person)
    return seed, typed.model_dump()  # the params the session row stores


def test_session_options_apply_the_budgets_the_session_can_keep() -> None:
    seed, params = _session("hil-ns", HIL_NS, {"generations": 10})
    assert seed == 5 and params["generations"] == 10 and "seed" not in params
    assert _session("hil-ns", HIL_NS, {"generations": 80})[1]["generations"] == 50
    rand = {"seed": 0, "n_agents": 24, "steps": 1200, "samples": 150, "page_size": 8}
    assert _session("hil-rand", rand, {"pages": 4})[1]["samples"] == 32
    assert _session("hil-rand", rand, {"pages": 40})[1]["samples"] == 150
    assert _session("hil-rand", rand, {}, vary=True, number=3)[0] == 3
    assert _session("hil-rand", {**rand, "seed": 2**32 - 1}, {}, vary=True, number=1)[0] == 0


@pytest.mark.parametrize(
    ("own", "gallery", "mode"),
    [(False, False, "off"), (False, True, "off"), (True, False, "own"), (True, True, "prior")],
)
def test_the_study_sets_every_sessions_suggestions(own: bool, gallery: bool, mode: str) -> None:
    cond = condition_record(0, {"mode": "hil-ns", "options": HIL_NS, "budget": {}})
    study = Study(name="s", conditions=[cond], own_suggestions=own, show_gallery=gallery)
    person = Participant(study_id=1, number=0, code="X", token_hash="h", taxonomy_id=1)
    assert suggestion_mode(study) == mode
    assert session_options(study, cond, person)[1].suggestions == mode


ITEMS = [
    {
        "kind": "likert",
        "id": "ease",
        "text": "?",
        "scale": 5,
        "low": "",
        "high": "",
        "required": True,
    },
    {"kind": "free-text", "id": "why", "text": "?", "required": False, "max_length": 4},
]


@pytest.mark.parametrize(
    ("answers", "field"),
    [
        ({}, "answers.ease"),
        ({"ease": 0}, "answers.ease"),
        ({"ease": 6}, "answers.ease"),
        ({"ease": True}, "answers.ease"),
        ({"ease": "3"}, "answers.ease"),
        ({"ease": 3, "why": "toolong"}, "answers.why"),
        ({"ease": 3, "other": 1}, "answers.other"),
    ],
)
def test_answers_must_fit_the_questionnaire(answers: dict[str, Any], field: str) -> None:
    with pytest.raises(InvalidInputError) as info:
        check_answers(ITEMS, answers)
    assert info.value.field == field


def test_fitting_answers_are_kept_and_empty_optional_ones_left_out() -> None:
    assert check_answers(ITEMS, {"ease": 5, "why": ""}) == {"ease": 5}
    assert check_answers(ITEMS, {"ease": 1, "why": "ok"}) == {"ease": 1, "why": "ok"}


def test_mean_and_standard_error() -> None:
    assert stat([]).model_dump() == {"n": 0, "mean": None, "se": None}
    assert stat([4]).model_dump() == {"n": 1, "mean": 4.0, "se": 0.0}
    s = stat([1, 2, 3, 6])
    assert s.mean == 3.0 and s.se == pytest.approx(math.sqrt(14 / 3 / 4))


def test_behaviours_are_labels_compared_without_case_and_without_random() -> None:
    assert behaviours(["Snake", "snake ", "Random", "  Milling   Disp.", "milling disp."]) == {
        "snake": "Snake",
        "milling disp.": "  Milling   Disp.",
    }
    assert jaccard({"a", "b"}, {"b", "c"}) == pytest.approx(1 / 3)
    assert jaccard(set(), set()) is None and jaccard({"a"}, set()) == 0.0


def test_a_decision_is_what_the_person_did() -> None:
    def event(kind: str, **detail: Any) -> DecisionEvent:
        return DecisionEvent(kind=kind, detail=detail)

    assert not is_decision(event("shown"))
    assert not is_decision(event("labelled"))  # logged with the save it belongs to
    assert is_decision(event("labelled", **{"from": ""}))  # a label given later
    assert all(is_decision(event(k)) for k in ("saved", "selected", "advanced", "relabelled"))
