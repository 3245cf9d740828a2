"""``/api/discoveries/{id}/robustness``: computed once and stored (a second request and a
restart read it), judged by the taxonomy's label model, limits refused naming the field."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from swarmatlas.gallery import gallery
from swarmatlas.store.db import make_engine
from swarmatlas.store.robustness import latest_robustness
from tests.api.support import running_client

SPIRAL = next(b for b in gallery() if b.name == "Spiral")
MILLING = next(b for b in gallery() if b.name == "Milling")
SMALL = {
    "seeds": [0, 1],
    "sizes": [12, 24],
    "noise": [{"false_positive": 0.0, "false_negative": 0.0}],
    "gain_spreads": [0.0],
    "delays": [0, 1],
}


def _save(client: TestClient, genome: tuple[float, ...], label: str, seed: int = 0) -> int:
    tax = client.get("/api/taxonomies").json()[0]["id"]
    r = client.post(
        f"/api/taxonomies/{tax}/discoveries",
        json={"genome": list(genome), "seed": seed, "steps": 300, "label": label},
    )
    assert r.status_code == 201, r.text
    return int(r.json()["id"])


def test_a_report_is_computed_once_and_survives_a_restart(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        spiral = _save(client, SPIRAL.genome, "Spiral")
        _save(client, MILLING.genome, "Milling")
        assert client.get(f"/api/discoveries/{spiral}/robustness").status_code == 404
        r = client.post(f"/api/discoveries/{spiral}/robustness", json=SMALL)
        assert r.status_code == 200, r.text
        first = r.json()
        assert first["judge"]["rule"] == "classifier" and first["judge"]["label"] == "Spiral"
        assert sorted(first["judge"]["labels"]) == ["Milling", "Spiral"]
        assert [(c["n_agents"], c["delay"]) for c in first["conditions"]] == [
            (12, 0),
            (24, 0),
            (12, 1),
            (24, 1),
        ]
        assert all(
            c["runs"] == 2 and 0 <= c["low"] <= c["share"] <= c["high"] <= 1
            for c in first["conditions"]
        )
        again = client.post(f"/api/discoveries/{spiral}/robustness", json=SMALL).json()
        assert again["id"] == first["id"]  # read, not computed again
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    from sqlmodel import Session

    with Session(engine) as db:
        row = latest_robustness(db, spiral)
        assert row is not None and row.id == first["id"]
    engine.dispose()
    with running_client(data) as client:
        assert client.get(f"/api/discoveries/{spiral}/robustness").json()["id"] == first["id"]
        after = client.post(f"/api/discoveries/{spiral}/robustness", json=SMALL).json()
        assert after == first
        text = client.get(f"/api/discoveries/{spiral}/robustness/export?format=csv").text
        rows = list(csv.DictReader(io.StringIO(text)))
        assert len(rows) == 4 and rows[0]["rule"] == "classifier"
        doc = client.get(f"/api/discoveries/{spiral}/robustness/export").json()
        assert doc["format"] == "swarmatlas-robustness" and len(doc["vectors"]) == 4


def test_a_changed_taxonomy_judges_the_stored_runs_again(client: TestClient) -> None:
    spiral = _save(client, SPIRAL.genome, "Spiral")
    one = client.post(f"/api/discoveries/{spiral}/robustness", json=SMALL).json()
    assert one["judge"]["rule"] == "distance"  # one label: the model cannot tell apart
    assert "1 label" in one["judge"]["reason"] and one["judge"]["threshold"] > 0
    _save(client, MILLING.genome, "Milling")
    two = client.post(f"/api/discoveries/{spiral}/robustness", json=SMALL).json()
    assert two["id"] != one["id"] and two["judge"]["rule"] == "classifier"
    assert [c["n_agents"] for c in two["conditions"]] == [c["n_agents"] for c in one["conditions"]]


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"seeds": list(range(51))}, "seeds"),
        ({"seeds": [0, 0]}, "seeds"),
        ({"sizes": [1, 24]}, "sizes[0]"),
        ({"sizes": []}, "sizes"),
        ({"sizes": [12, 24, 36, 48, 60, 72, 84]}, "sizes"),
        ({"noise": [{"false_positive": 1.5, "false_negative": 0.0}]}, "noise[0].false_positive"),
        ({"gain_spreads": [0.7]}, "gain_spreads[0]"),
        ({"delays": [101]}, "delays[0]"),
        ({"delays": [0.5]}, "delays[0]"),
        (
            {
                "seeds": list(range(50)),
                "sizes": [12, 16, 20, 24, 36, 48],
                "delays": [0, 1, 2, 3, 4, 5],
                "gain_spreads": [0.0, 0.1],
            },
            "seeds",
        ),  # 3600 runs
        (
            {"seeds": list(range(50)), "sizes": [190, 200], "delays": [0, 1, 2, 3]},
            "sizes",
        ),  # 800 runs of 78,000 agents in all
        ({"representation": "no-such-representation"}, "representation"),
        ({"colour": "red"}, "colour"),
    ],
)
def test_a_request_beyond_the_limits_is_a_422_naming_the_field(
    client: TestClient, change: dict, field: str
) -> None:
    spiral = _save(client, SPIRAL.genome, "Spiral")
    r = client.post(f"/api/discoveries/{spiral}/robustness", json={**SMALL, **change})
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field, r.json()
    assert field.split("[")[0].split(".")[0] in r.json()["detail"]


def test_options_state_the_limits_and_a_missing_discovery_is_a_404(client: TestClient) -> None:
    limits = client.get("/api/options").json()["robustness"]
    assert limits["seeds"] == 50 and limits["delay"] == [0, 100] and limits["runs"] == 3000
    assert limits["agent_runs"] == 72_000
    assert limits["default"]["sizes"] == [12, 24, 48]
    assert client.post("/api/discoveries/999/robustness", json=SMALL).status_code == 404
    assert client.get("/api/discoveries/999/robustness/export").status_code == 404


def test_a_taxonomy_report_carries_the_robustness_computed_for_its_discoveries(
    client: TestClient,
) -> None:
    import json
    import zipfile

    spiral = _save(client, SPIRAL.genome, "Spiral")
    milling = _save(client, MILLING.genome, "Milling")
    computed = client.post(f"/api/discoveries/{spiral}/robustness", json=SMALL).json()
    tax = client.get("/api/taxonomies").json()[0]
    r = client.get(f"/api/taxonomies/{tax['id']}/report")
    assert r.status_code == 200, r.text
    zf = zipfile.ZipFile(io.BytesIO(r.content))
    names = zf.namelist()
    here = [n for n in names if f"/robustness/discovery-{spiral}/" in n]
    assert sorted(n.rsplit("/", 1)[1] for n in here) == [
        "robustness.csv",
        "robustness.json",
        "robustness.svg",
    ]
    assert not [n for n in names if f"/robustness/discovery-{milling}/" in n]  # never computed
    doc = json.loads(zf.read(next(n for n in here if n.endswith(".json"))))
    assert doc["conditions"] == computed["conditions"]
    assert zf.read(next(n for n in here if n.endswith(".svg"))).startswith(b"<svg")
    page = zf.read(next(n for n in names if n.endswith("/index.html"))).decode()
    assert f"robustness/discovery-{spiral}/robustness.svg" in page


def test_a_representation_this_server_cannot_run_is_a_documented_409(client: TestClient) -> None:
    spiral = _save(client, SPIRAL.genome, "Spiral")
    r = client.post(
        f"/api/discoveries/{spiral}/robustness", json={**SMALL, "representation": "resnet-aware"}
    )
    assert r.status_code == 409 and "resnet" in r.json()["detail"], r.text
    documented = client.get("/openapi.json").json()["paths"][
        "/api/discoveries/{discovery_id}/robustness"
    ]["post"]["responses"]
    assert "409" in documented
