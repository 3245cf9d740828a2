"""Adding a capability model touches only its definition: a preset added to ``PRESETS`` (here,
for the test, by monkeypatching) runs through every layer by its name, untouched elsewhere: the
CLI, a novelty search in worker processes' code path, a render with its legend colours, the API's
model list, a HIL-NS session whose tile is saved and exported naming the model.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from swarmatlas.capability import CapabilityModel, SensorSpec, presets
from swarmatlas.capability.resolve import resolve_model, type_colours
from swarmatlas.cli import main
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.workers import tasks
from tests.api.support import running_client, session_ready
from tests.support import wait_for

#: A robot no preset describes: three types of 10 agents with a 0.5 rad field of view that
#: sees type C only, and a coarser wheel domain.
NEW = CapabilityModel(
    name="sees-c",
    n_types=3,
    n_agents=30,
    splits=((10, 10, 10), (5, 10, 15), (15, 10, 5)),
    sensors=(SensorSpec(kind="fov", half_angle=0.5, range=200.0, sees=2),),
    wheel_values=tuple(i / 4 for i in range(-4, 5)),
)


@pytest.fixture
def new_preset(monkeypatch: pytest.MonkeyPatch) -> CapabilityModel:
    monkeypatch.setitem(presets.PRESETS, NEW.name, NEW)
    return NEW


def test_the_cli_runs_it_by_name(
    new_preset: CapabilityModel, capsys: pytest.CaptureFixture[str]
) -> None:
    genome = new_preset.random_genomes(np.random.default_rng(0), 1)[0]
    code = main(
        [
            "simulate",
            "--model",
            "sees-c",
            "--genome",
            ",".join(str(float(v)) for v in genome),
            "--steps",
            "60",
            "--json",
        ]
    )
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    text = json.dumps(out)
    assert "sees-c" in text


def test_a_search_and_a_render_take_it(new_preset: CapabilityModel) -> None:
    cfg = NoveltyConfig(population=6, generations=2, steps=60, model="sees-c")
    search = NoveltySearch(cfg, 3)
    while not search.done:
        g, s = search.ask()
        assert g.shape[1] == new_preset.genome_length
        assert set(np.unique(g[:, : new_preset.n_wheel_genes])) <= set(new_preset.wheel_values)
        search.tell(tasks.evaluate(g, s, cfg.representation, steps=60, threads=1, model=new_preset))
    assert len(search.archive) == 12
    pictures = tasks.render_bytes(search.archive.genomes[0], 1, None, 60, model=new_preset)
    frame = np.asarray(Image.open(io.BytesIO(pictures["png"])).convert("RGB")).reshape(-1, 3)
    present = {"#" + bytes(px.tolist()).hex() for px in np.unique(frame, axis=0)}
    assert set(type_colours(new_preset)) <= present


def test_the_app_lists_it_runs_a_session_and_exports_it(
    new_preset: CapabilityModel, tmp_path: Path
) -> None:
    with running_client(tmp_path / "data") as client:
        models = client.get("/api/models").json()
        listed = {m["name"]: m for m in models["models"]}
        assert listed["sees-c"]["n_types"] == 3 and listed["sees-c"]["genome_length"] == 3 * 4 + 2
        made = client.post(
            "/api/sessions",
            json={
                "mode": "hil-ns",
                "model": "sees-c",
                "seed": 2,
                "population": 6,
                "generations": 2,
                "steps": 60,
            },
        )
        assert made.status_code == 201, made.text
        sid = made.json()["id"]
        state = wait_for(session_ready(client, sid), timeout=240)
        tile = state["current"]["tiles"][0]
        assert len(tile["genome"]) == new_preset.genome_length
        saved = client.post(
            f"/api/taxonomies/{state['taxonomy_id']}/discoveries",
            json={"session_id": sid, "generation": 0, "tile": 0, "label": "New"},
        )
        assert saved.status_code == 201, saved.text
        export = client.get(f"/api/taxonomies/{state['taxonomy_id']}/export?format=json").json()
        assert export["models"] == ["sees-c"]
        assert resolve_model(export["discoveries"][0]["model"]) == new_preset
