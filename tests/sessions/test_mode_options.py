"""Each mode's options, typed once in the session layer: the sessions read them, the create
requests and the study conditions are made of them, and a stored value that is not allowed is
an error naming the field, never a silent default."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from sqlmodel import Session

from swarmatlas.api.schemas import CREATE_MODELS
from swarmatlas.api.study_schemas import ChemistryOptions as StudyChemistry
from swarmatlas.api.study_schemas import HilNsOptions as StudyHilNs
from swarmatlas.api.study_schemas import HilRandOptions as StudyHilRand
from swarmatlas.errors import ConflictError
from swarmatlas.sessions.mode_options import MODE_OPTIONS, HilNsOptions, stored_options
from swarmatlas.sessions.vocabulary import Mode
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies
from swarmatlas.store.db import init_db, make_engine
from tests.api.support import running_client


def _fields(model: Any) -> dict[str, Any]:
    return {name: info.default for name, info in model.model_fields.items()}


@pytest.mark.parametrize("mode", list(Mode))
def test_a_create_request_is_its_modes_options_plus_mode_seed_and_taxonomy(mode: Mode) -> None:
    create = _fields(CREATE_MODELS[mode])
    assert {k: v for k, v in create.items() if k not in {"mode", "seed", "taxonomy_id"}} == (
        _fields(MODE_OPTIONS[mode])
    )
    assert set(create) - set(_fields(MODE_OPTIONS[mode])) == {"mode", "seed", "taxonomy_id"}


@pytest.mark.parametrize(
    ("mode", "study"),
    [
        (Mode.HIL_NS, StudyHilNs),
        (Mode.SWARM_CHEMISTRY, StudyChemistry),
        (Mode.HIL_RAND, StudyHilRand),
    ],
)
def test_a_study_conditions_options_are_the_modes_without_suggestions(
    mode: Mode, study: Any
) -> None:
    own = {k: v for k, v in _fields(MODE_OPTIONS[mode]).items() if k != "suggestions"}
    assert _fields(study) == {"seed": 0, **own}


def test_stored_params_of_an_older_row_take_the_defaults_and_keep_other_keys_out() -> None:
    old = {"population": 10, "generations": 4, "representation": "handcrafted", "steps": 80}
    options = stored_options("hil-ns", {**old, "n_agents": 24, "sweep": {"key": "x"}})
    assert isinstance(options, HilNsOptions)
    assert (options.top, options.show, options.suggestions, options.learn_from_labels) == (
        3,
        "most-novel",
        "prior",
        False,
    )
    assert options.population == 10 and options.space == "handcrafted"


@pytest.mark.parametrize(
    ("params", "field"),
    [({"suggestions": "bogus"}, "suggestions"), ({"top": 0}, "top"), ({"show": "x"}, "show")],
)
def test_a_stored_value_that_is_not_allowed_is_an_error_naming_the_field(
    params: dict[str, Any], field: str
) -> None:
    value = next(iter(params.values()))
    with pytest.raises(
        ConflictError, match=f"stored option {field} of a hil-ns session is {value!r}"
    ):
        stored_options("hil-ns", {"population": 10, "generations": 4, **params})


def test_a_session_stored_with_an_unknown_suggestions_mode_is_not_read_as_prior(
    tmp_path: Path,
) -> None:
    data = tmp_path / "data"
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    init_db(engine)
    with Session(engine) as db:  # a row no request could make: a typo in a stored option
        tax = taxonomies.ensure_default_taxonomy(db)
        assert tax.id is not None
        params = {"n_agents": 24, "steps": 60, "suggestions": "everything", "samples": 16}
        row = session_rows.create_session_row(
            db, mode="hil-rand", seed=1, taxonomy_id=tax.id, params={**params, "page_size": 8}
        )
    engine.dispose()
    with running_client(data) as client:
        r = client.get(f"/api/sessions/{row.id}")
        assert r.status_code == 409, r.text
        assert "suggestions" in r.json()["detail"] and "everything" in r.json()["detail"]
        assert client.get("/api/health").status_code == 200  # the server serves the rest
