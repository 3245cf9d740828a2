"""The automated sweep under another capability model: settings, the CLI's --model, a tiny run."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from swarmatlas.capability import PRESETS
from swarmatlas.cli.experiment import add_experiment_parser
from swarmatlas.errors import InvalidInputError
from swarmatlas.experiments.plan import REPRESENTATIONS, SweepConfig
from swarmatlas.search.runs import read_archive

TINY = ["experiment", "automated", "--quick", "--population", "6", "--generations", "2"]
TINY += ["--samples", "12", "--k", "3", "--steps", "60", "--seeds", "0", "--no-progress"]


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser()
    add_experiment_parser(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return int(args.func(args))


def test_a_models_sweep_uses_the_representations_that_fit_and_its_own_n() -> None:
    config = SweepConfig(model="three-types")
    assert config.model is PRESETS["three-types"]
    assert config.representations == ("handcrafted", "handcrafted-aware", "learned", "resnet")
    assert config.to_dict()["model"] == "three-types"
    assert SweepConfig.from_dict(config.to_dict()) == config
    assert SweepConfig(model="large").n_agents == 96
    assert SweepConfig(model="fov-noisy").representations == REPRESENTATIONS


def test_the_papers_sweep_settings_name_no_model() -> None:
    assert "model" not in SweepConfig().to_dict()
    assert SweepConfig(model="paper") == SweepConfig()


def test_bad_model_settings_name_the_field() -> None:
    with pytest.raises(InvalidInputError) as err:
        SweepConfig(model="three-types", representations=("resnet-aware",))
    assert err.value.field == "representation" and "can use" in str(err.value)
    with pytest.raises(InvalidInputError) as err:
        SweepConfig(model="three-types", n_agents=30)
    assert err.value.field == "n_agents"
    with pytest.raises(InvalidInputError) as err:
        SweepConfig(model="no-such-model")
    assert err.value.field == "model"


def test_the_cli_refuses_a_bad_model_with_exit_2(tmp_path: Path, capsys) -> None:
    assert _run([*TINY, "--out", str(tmp_path / "a"), "--model", "no-such-model"]) == 2
    assert "no-such-model" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "x", "n_types": 9}')
    assert _run([*TINY, "--out", str(tmp_path / "b"), "--model", str(bad)]) == 2
    assert "bad.json" in capsys.readouterr().err
    argv = [*TINY, "--out", str(tmp_path / "c"), "--model", "three-types"]
    assert _run([*argv, "--representations", "learned-aware"]) == 2
    assert "representation 'learned-aware' cannot be used" in capsys.readouterr().err
    assert not (tmp_path / "c").exists()  # nothing started


@pytest.mark.parametrize("preset", ["three-types", "two-sensor"])
def test_a_tiny_sweep_runs_under_the_model(tmp_path: Path, preset: str) -> None:
    out = tmp_path / "results"
    argv = [*TINY, "--out", str(out), "--model", preset, "--no-renders"]
    assert _run([*argv, "--representations", "handcrafted-aware"]) == 0
    model = PRESETS[preset]
    assert json.loads((out / "sweep.json").read_text())["config"]["model"] == preset
    for source, size in (("novelty", 12), ("random", 12)):
        archive = read_archive(out / "runs" / "handcrafted-aware" / f"{source}-s0")
        assert len(archive) == size and archive.model == model
        assert archive.genomes.shape[1] == model.genome_length
        assert archive.vectors.shape[1] == 5 * (model.n_types + 1)
    taxonomy = json.loads(
        (out / "taxonomies" / "handcrafted-aware" / "random-s0" / "kmedoids.json").read_text()
    )
    assert len(taxonomy["representatives"]) == 3
    assert all(len(m["genome"]) == model.genome_length for m in taxonomy["representatives"])


def test_a_models_sweep_makes_sessions_of_that_model_with_their_renders(tmp_path: Path) -> None:
    from tests.api.support import running_client

    out, data = tmp_path / "results", tmp_path / "data"
    argv = [*TINY, "--out", str(out), "--data-dir", str(data), "--model", "three-types"]
    argv += ["--representations", "handcrafted-aware", "--render-size", "64"]
    assert _run([*argv, "--frame-every", "30"]) == 0
    sessions = json.loads((out / "sessions.json").read_text())["sessions"]
    sid = sessions["handcrafted-aware/random/kmedoids/s0"]
    with running_client(data) as client:
        body = client.get(f"/api/sessions/{sid}").json()
        assert body["status"] == "ready" and body["model"]["name"] == "three-types"
        tiles = body["current"]["tiles"]
        assert len(tiles) == 3 and all(len(t["genome"]) == 14 for t in tiles)
        key = tiles[0]["gif_url"].rsplit("/", 1)[1]
        assert (data / "renders" / key).is_file()  # rendered by the sweep under its key
        assert client.get(tiles[0]["gif_url"]).status_code == 200
