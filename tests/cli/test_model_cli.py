"""``simulate --model``, ``gallery --model`` and ``swarmatlas models`` (capability models)."""

from __future__ import annotations

import dataclasses
import io
import json
import types
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import swarmatlas.gallery as galleries
from swarmatlas.capability import get_model
from swarmatlas.capability.resolve import OKABE_ITO
from swarmatlas.cli import main
from swarmatlas.sim.models import simulate_model

THREE = get_model("three-types")
G3 = "0.5,-0.5,1,0.2,-0.3,0.4,0.9,-1,0.5,0.5,-1,1,1/3,1/3"


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def _colour_pixels(path: Path, hex_colour: str) -> int:
    rgb = np.array([int(hex_colour[i : i + 2], 16) for i in (1, 3, 5)], dtype=np.uint8)
    with Image.open(path) as im:
        return int(np.all(np.asarray(im.convert("RGB")) == rgb, axis=-1).sum())


def test_simulate_three_types_prints_its_counts_and_20_features(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = ["simulate", "--model", "three-types", "--genome", G3, "--steps", "120"]
    code, out, _ = _run([*argv, "--seed", "0,1", "--json"], capsys)
    assert code == 0
    rows = [json.loads(line) for line in out.splitlines()]
    assert [r["seed"] for r in rows] == [0, 1]
    genome = THREE.validate_genome(
        [0.5, -0.5, 1, 0.2, -0.3, 0.4, 0.9, -1, 0.5, 0.5, -1, 1, 1 / 3, 1 / 3]
    )
    want = simulate_model([genome, genome], [0, 1], model=THREE, steps=120)
    for b, row in enumerate(rows):
        assert row["model"] == "three-types" and row["n_agents"] == 24
        assert row["counts"] == [8, 8, 8]
        assert len(row["feature_names"]) == 20 and row["feature_names"][-1] == "all.group_rotation"
        np.testing.assert_array_equal(row["features"]["aware"], want.features[b])
        assert row["features"]["agnostic"] == row["features"]["aware"][-5:]
        assert len(row["final"]["positions"]) == 24 and sorted(set(row["final"]["types"])) == [
            0,
            1,
            2,
        ]
    code, text, _ = _run(argv, capsys)
    assert code == 0 and "model=three-types counts=8+8+8" in text


def test_counts_set_the_split_genes(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    png = tmp_path / "three.png"
    gif = tmp_path / "three.gif"
    argv = ["simulate", "--model", "three-types", "--genome", G3, "--steps", "60", "--json"]
    code, out, _ = _run([*argv, "--counts", "4,16,4", "--png", str(png), "--gif", str(gif)], capsys)
    assert code == 0 and json.loads(out)["counts"] == [4, 16, 4]
    for colour in OKABE_ITO[:3]:  # every type drawn in its own colour (the legend's swatches too)
        assert _colour_pixels(png, colour) >= 25
    assert gif.read_bytes()[:6] == b"GIF89a"


@pytest.mark.parametrize("name", ["homogeneous", "two-sensor", "fov-noisy", "large", "four-types"])
def test_every_preset_simulates(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    model = get_model(name)
    genome = model.random_genomes(np.random.default_rng(2), 1)[0]
    text = ",".join(repr(float(v)) for v in genome)
    code, out, err = _run(
        ["simulate", "--model", name, "--genome", text, "--steps", "30", "--json"], capsys
    )
    assert code == 0, err
    row = json.loads(out)
    assert len(row["final"]["types"]) == model.n_agents and sum(row["counts"]) == model.n_agents
    assert len(row["features"]["aware"]) == 5 * (model.n_types + 1)


def test_a_model_file_runs_and_is_named_in_the_output(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    mine = dataclasses.replace(THREE, name="my three", n_agents=12, splits=((4, 4, 4),))
    path = tmp_path / "mine.json"
    path.write_text(json.dumps(mine.to_json()))
    argv = ["simulate", "--model", str(path), "--genome", G3, "--steps", "20", "--json"]
    code, out, err = _run(argv, capsys)
    assert code == 0, err
    row = json.loads(out)
    assert row["model"]["name"] == "my three" and row["counts"] == [4, 4, 4]


def test_the_paper_model_named_is_the_paper_path(capsys: pytest.CaptureFixture[str]) -> None:
    g = "0.5,-0.5,1,0.2,-0.3,0.4,0.9,-1,8/24"
    plain = _run(["simulate", "--genome", g, "--steps", "40", "--json"], capsys)
    named = _run(["simulate", "--model", "paper", "--genome", g, "--steps", "40", "--json"], capsys)
    assert plain == named and plain[0] == 0
    assert "model" not in json.loads(plain[1])  # the paper's output keeps its form


def _bad_file(tmp_path: Path, text: str) -> str:
    path = tmp_path / f"model-{len(list(tmp_path.iterdir()))}.json"
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (["--genome", "0.1,0.2"], ["--genome", "14 genes", "got 2"]),
        (["--genome", G3 + ",0.1"], ["--genome", "got 15"]),
        (["--genome", "2" + G3[3:]], ["--genome", "t0_s0_left", "[-1, 1]"]),
        (["--genome", G3.replace("1/3,1/3", "0.7,0.5")], ["t1_fraction", "add up"]),
        (["--genome", G3, "--counts", "8,8,9"], ["--counts", "adding up", "N = 24"]),
        (["--genome", G3, "--counts", "8,x"], ["--counts", "whole agent counts"]),
        (["--genome", G3, "--agents", "30"], ["--agents", "N = 24"]),
        (["--genome", G3, "--representation", "handcrafted"], ["--representation"]),
        ([], ["--genome"]),
    ],
)
def test_bad_input_exits_2_naming_the_option(
    extra: list[str], words: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = _run(["simulate", "--model", "three-types", "--steps", "5", *extra], capsys)
    assert code == 2 and out == ""
    for word in words:
        assert word in err, (word, err)


def test_bad_models_exit_2_naming_the_field(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    uneven = {**THREE.to_json(), "splits": [[8, 8, 9]]}
    cases = [
        ("nosuch", ["--model", "three-types, four-types"]),
        (str(tmp_path / "missing.json"), ["--model", "does not exist"]),
        (_bad_file(tmp_path, '{"name": '), ["--model", "is not JSON", "line"]),
        (_bad_file(tmp_path, json.dumps(uneven)), ["--model", "splits[0]", "add up to n_agents"]),
    ]
    for model, words in cases:
        code, _, err = _run(["simulate", "--model", model, "--genome", G3], capsys)
        assert code == 2
        for word in words:
            assert word in err, (word, err)
    code, _, err = _run(["simulate", "--genome", G3[:40], "--counts", "12,12"], capsys)
    assert code == 2 and "--counts" in err


def test_models_lists_every_preset_and_shows_one(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    from swarmatlas.capability import PRESETS

    code, out, _ = _run(["models"], capsys)
    lines = out.splitlines()
    assert code == 0 and [line.split()[0] for line in lines] == list(PRESETS)
    assert "14 genes" in lines[list(PRESETS).index("three-types")]
    code, out, _ = _run(["models", "show", "three-types"], capsys)
    body, rest = out.split("\n}\n", 1)
    assert code == 0 and get_model("three-types").from_json(json.loads(body + "}")) == THREE
    for i, name in enumerate(THREE.gene_names):
        assert f"{i:>2}  {name}" in rest
    path = tmp_path / "two.json"
    path.write_text(json.dumps(get_model("two-sensor").to_json()))
    code, out, _ = _run(["models", "show", str(path)], capsys)
    assert code == 0 and "sensor1_angle" in out
    assert _run(["models", "show"], capsys)[0] == 2
    code, _, err = _run(["models", "show", _bad_file(tmp_path, "[1")], capsys)
    assert code == 2 and "is not JSON" in err


def test_gallery_of_a_model_without_one_says_so(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def none(name: str) -> tuple:
        raise KeyError(f"model {name!r} has no gallery of its own; these do: three-types")

    monkeypatch.setattr(galleries, "model_gallery", none, raising=False)
    code, _, err = _run(["gallery", "--model", "four-types", "--out", str(tmp_path / "g")], capsys)
    assert code == 2 and "'four-types' has no gallery" in err
    assert not (tmp_path / "g").exists()  # nothing written
    monkeypatch.delattr(galleries, "model_gallery")
    code, _, err = _run(["gallery", "--model", "four-types", "--out", str(tmp_path / "g")], capsys)
    assert code == 2 and "no gallery" in err
    code, _, err = _run(["gallery", "--model", "nosuch", "--out", str(tmp_path / "g")], capsys)
    assert code == 2 and "--model" in err


def test_gallery_of_a_model_renders_its_behaviours_with_the_legend(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    genomes = THREE.random_genomes(np.random.default_rng(4), 2)
    found = tuple(
        types.SimpleNamespace(
            slug=f"b{i}",
            name=f"Behaviour {i}",
            description="seen <here>",
            genome=tuple(g),
            seed=5 + i,
        )
        for i, g in enumerate(genomes)
    )
    monkeypatch.setattr(
        galleries,
        "model_gallery",
        lambda name: found if name == "three-types" else (),
        raising=False,
    )
    out_dir = tmp_path / "g"
    argv = ["gallery", "--model", "three-types", "--out", str(out_dir), "--steps", "40"]
    code, out, err = _run(argv, capsys)
    assert code == 0, err
    entries = json.loads((out_dir / "gallery.json").read_text())
    assert [(e["slug"], e["seed"]) for e in entries] == [("b0", 5), ("b1", 6)]
    want = simulate_model(genomes, [5, 6], model=THREE, steps=40)
    for e, counts, features in zip(entries, want.types, want.features, strict=True):
        assert e["model"] == "three-types" and e["counts"] == np.bincount(counts).tolist()
        assert e["aware"] == [round(float(x), 5) for x in features]
        assert (out_dir / e["gif"]).read_bytes()[:6] == b"GIF89a"
        with Image.open(io.BytesIO((out_dir / e["png"]).read_bytes())) as im:
            assert im.size == (300, 300)
    html = (out_dir / "index.html").read_text()
    assert "three-types" in html and "seen &lt;here&gt;" in html and OKABE_ITO[2] in html
    code, _, _ = _run([*argv, "--seed", "1"], capsys)
    assert code == 0 and [
        e["seed"] for e in json.loads((out_dir / "gallery.json").read_text())
    ] == [1, 1]
