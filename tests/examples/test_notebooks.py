"""Every notebook in ``examples/`` runs from top to bottom (nbclient, a real ipykernel).

The kernel is this interpreter's (a kernelspec written for the test, first on JUPYTER_PATH),
with this checkout's ``swarmatlas`` importable, so nothing is installed and no other Python's
kernel is picked up.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest

import swarmatlas

nbclient = pytest.importorskip("nbclient", reason="the notebook extra runs the examples")
nbformat = pytest.importorskip("nbformat", reason="the notebook extra runs the examples")

pytestmark = pytest.mark.slow

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
NOTEBOOKS = sorted(EXAMPLES.glob("*.ipynb"))
CELL_TIMEOUT = 600


def _this_python_kernel(root: Path) -> None:
    spec = root / "kernels" / "python3"
    spec.mkdir(parents=True)
    argv = [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"]
    (spec / "kernel.json").write_text(
        json.dumps({"argv": argv, "display_name": "Python 3", "language": "python"})
    )


def test_the_examples_folder_holds_the_two_notebooks() -> None:
    assert [p.name for p in NOTEBOOKS] == [
        "01-reproduce-a-gallery-behaviour.ipynb",
        "02-search-cluster-look.ipynb",
    ]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_a_notebook_is_stored_without_outputs(path: Path) -> None:
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, "clear the outputs"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_every_cell_of_a_notebook_runs(
    path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _this_python_kernel(tmp_path / "jupyter")
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path / "jupyter"))
    backend = str(Path(swarmatlas.__file__).resolve().parents[1])
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([backend, os.environ.get("PYTHONPATH", "")]))
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(
        nb,
        kernel_name="python3",
        timeout=CELL_TIMEOUT,
        resources={"metadata": {"path": str(tmp_path)}},
    )
    client.execute()  # raises CellExecutionError naming the cell and its traceback
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    html = [o["data"]["text/html"] for o in outputs if "text/html" in o.get("data", {})]
    assert any('<img src="data:image/gif;base64,' in h for h in html), "no animation shown"
