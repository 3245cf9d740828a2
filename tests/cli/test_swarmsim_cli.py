"""``swarmatlas export-swarmsim``: files as the exporter writes them; bad input exits 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from swarmatlas.cli import main
from swarmatlas.gallery import find_behaviour
from swarmatlas.swarmsim_export import dump_world, world_config

CYCLIC = "-0.7,0.3,1.0,1.0,-0.7,0.3,1.0,1.0,0.5"


def test_a_behaviour_to_stdout_and_a_genome_to_a_json_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["export-swarmsim", "--behaviour", "milling", "--seed", "5"]) == 0
    milling = find_behaviour("milling").genome
    assert capsys.readouterr().out == dump_world(world_config(milling, 5, n_agents=24, steps=1200))
    out = tmp_path / "w.json"
    args = ["export-swarmsim", "--genome", CYCLIC, "--agents", "12", "--steps", "50"]
    assert main([*args, "--out", str(out)]) == 0
    assert "wrote" in capsys.readouterr().out
    genome = [float(v) for v in CYCLIC.split(",")]
    assert json.loads(out.read_text()) == world_config(genome, 0, n_agents=12, steps=50)


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--genome", "1,2,3"], "--genome: genome must have exactly 9 genes"),
        (["--genome", CYCLIC.replace("0.5", "1.5")], "--genome: gene 8 (eta)"),
        (["--behaviour", "nope"], "--behaviour: unknown behaviour 'nope'"),
        (["--genome", CYCLIC, "--seed", "-1"], "--seed must be a non-negative integer"),
        (["--genome", CYCLIC, "--agents", "1"], "--agents must be in [2, 200]"),
        (["--genome", CYCLIC, "--format", "xml"], "--format: invalid choice"),
        (["--genome", CYCLIC, "--run"], "--run and --open need --out PATH"),
        (["--genome", CYCLIC, "--open"], "--run and --open need --out PATH"),
        (["--genome", CYCLIC, "--out", "/no/such/dir/w.yaml"], "--out: cannot write"),
        ([], "one of the arguments --genome --behaviour is required"),
    ],
)
def test_bad_input_exits_2_saying_what_is_wrong(
    args: list[str], says: str, capsys: pytest.CaptureFixture[str]
) -> None:
    try:
        code = main(["export-swarmsim", *args])
    except SystemExit as exc:  # argparse's own errors
        code = int(exc.code or 0)
    assert code == 2
    assert says in capsys.readouterr().err


def _without_swarmsim(tmp_path: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """The CLI in a fresh interpreter where ``import swarmsim`` fails (the default install)."""
    code = (
        "import sys; sys.modules['swarmsim'] = None; from swarmatlas.cli import main; "
        f"sys.exit(main({['export-swarmsim', *args]!r}))"
    )
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=tmp_path
    )


def test_exporting_needs_no_swarmsim_and_running_names_the_extra(tmp_path: Path) -> None:
    out = tmp_path / "w.yaml"
    done = _without_swarmsim(tmp_path, "--behaviour", "milling", "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert out.read_text() == dump_world(
        world_config(find_behaviour("milling").genome, 0, n_agents=24, steps=1200)
    )
    ran = _without_swarmsim(tmp_path, "--behaviour", "milling", "--out", str(out), "--run")
    assert ran.returncode == 2
    assert "pip install 'swarmatlas[swarmsim]'" in ran.stderr
