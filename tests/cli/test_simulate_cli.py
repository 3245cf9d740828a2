"""``swarmatlas simulate`` and ``swarmatlas gallery`` through the real console script."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

from swarmatlas.sim.simulate import simulate

CYCLIC = "-0.7,0.3,1.0,1.0,-0.7,0.3,1.0,1.0,0.5"


def _run(*args, check=True):
    exe = shutil.which("swarmatlas")
    cmd = [exe] if exe else [sys.executable, "-m", "swarmatlas.cli"]
    return subprocess.run([*cmd, *args], capture_output=True, text=True, check=check, timeout=300)


def test_json_output_has_the_documented_fields_in_input_order():
    out = _run(
        "simulate",
        "--genome",
        CYCLIC,
        "--genome",
        "[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 8/24]",
        "--seed",
        "0,3",
        "--steps",
        "200",
        "--json",
    )
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    assert [(r["seed"], r["counts"]) for r in rows] == [
        (0, [12, 12]),
        (3, [12, 12]),
        (0, [8, 16]),
        (3, [8, 16]),
    ]
    r = rows[1]
    assert set(r) == {"genome", "seed", "steps", "n_agents", "counts", "features", "final"}
    assert r["steps"] == 200 and r["n_agents"] == 24
    assert len(r["genome"]) == 9 and len(r["features"]["agnostic"]) == 5
    assert len(r["features"]["aware"]) == 15
    assert len(r["final"]["positions"]) == 24 and len(r["final"]["headings"]) == 24
    assert r["final"]["types"] == [0] * 12 + [1] * 12
    direct = simulate([float(x) for x in CYCLIC.split(",")], 3, steps=200)
    assert r["features"]["aware"] == direct.aware.tolist()
    np.testing.assert_array_equal(r["final"]["positions"], direct.final_positions)


def test_genomes_csv_with_a_header(tmp_path):
    f = tmp_path / "g.csv"
    f.write_text("vA_l0,vA_r0,vA_l1,vA_r1,vB_l0,vB_r0,vB_l1,vB_r1,eta\n" + CYCLIC + "\n")
    out = _run("simulate", "--genomes", str(f), "--steps", "50", "--agents", "10", "--json")
    row = json.loads(out.stdout)
    assert row["n_agents"] == 10 and row["counts"] == [5, 5]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--genome", "0.1,0.2"], "exactly 9 genes"),
        (["--genome", "0,0,0,0,0,0,0,2,0.5"], "gene 7"),
        (["--genome", "0,0,0,0,0,0,0,0,nan"], "finite"),
        (["--genome", CYCLIC, "--steps", "0"], "--steps must be in"),
        (["--genome", CYCLIC, "--agents", "1"], "--agents must be in"),
        (["--genome", CYCLIC, "--seed", "x"], "--seed takes"),
        ([], "at least one --genome"),
    ],
)
def test_bad_input_prints_one_line_and_exits_non_zero(args, message):
    out = _run("simulate", *args, check=False)
    assert out.returncode != 0
    last = out.stderr.strip().splitlines()[-1]  # argparse may print its usage above
    assert message in last
    assert out.stdout == ""
    assert "Traceback" not in out.stderr


def test_gif_and_png_are_written(tmp_path):
    gif, png = tmp_path / "run.gif", tmp_path / "run.png"
    _run("simulate", "--genome", CYCLIC, "--steps", "120", "--gif", str(gif), "--png", str(png))
    assert gif.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_long_genome_file_prints_every_run_in_order_with_the_numbers_of_one_batch(tmp_path):
    # more rows than one chunk of the printing path: the chunks must join seamlessly
    from swarmatlas.cli.simulate import CHUNK
    from swarmatlas.genome import random_genomes
    from swarmatlas.sim.simulate import simulate_batch

    genomes = random_genomes(np.random.default_rng(8), CHUNK + 7)
    f = tmp_path / "many.csv"
    f.write_text("\n".join(",".join(repr(float(v)) for v in g) for g in genomes) + "\n")
    out = _run("simulate", "--genomes", str(f), "--seed", "4,9", "--steps", "60", "--json")
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    pairs = [(g, s) for g in genomes for s in (4, 9)]
    assert [(r["genome"], r["seed"]) for r in rows] == [(g.tolist(), s) for g, s in pairs]
    direct = simulate_batch([g for g, _ in pairs], [s for _, s in pairs], steps=60)
    assert [r["features"]["aware"] for r in rows] == direct.aware.tolist()
    assert [r["final"]["positions"] for r in rows] == direct.final_positions.tolist()


@pytest.mark.parametrize("total", [0, 1, 15, 16, 17, 50, 255, 256, 257, 513, 1000, 5000])
def test_the_printing_chunks_cover_every_row_once_and_end_small(total):
    from swarmatlas.cli.simulate import CHUNK, LAST_CHUNK, chunk_bounds

    bounds = chunk_bounds(total)
    assert [i for a, b in bounds for i in range(a, b)] == list(range(total))
    assert all(0 < b - a <= CHUNK for a, b in bounds)
    if bounds:
        assert bounds[-1][1] - bounds[-1][0] <= LAST_CHUNK
