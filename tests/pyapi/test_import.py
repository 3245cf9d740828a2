"""``import swarmatlas`` stays cheap: the API's names load on first use, never at import."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import swarmatlas
from swarmatlas import pyapi

HEAVY = ("numpy", "numba", "torch", "pandas", "sqlmodel", "PIL", "swarmatlas.pyapi")


def _loaded_after(code: str) -> list[str]:
    out = subprocess.run(
        [sys.executable, "-c", f"{code}\nimport sys, json\nprint(json.dumps(sorted(sys.modules)))"],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ},
        timeout=300,
    )
    return json.loads(out.stdout.splitlines()[-1])


def test_importing_swarmatlas_loads_nothing_heavy() -> None:
    loaded = set(_loaded_after("import swarmatlas"))
    assert not loaded & set(HEAVY), sorted(loaded & set(HEAVY))


def test_a_name_loads_its_module_on_first_use() -> None:
    loaded = set(_loaded_after("import swarmatlas as sa\nsa.behaviours"))
    assert "swarmatlas.pyapi.inputs" in loaded and "numba" not in loaded


def test_every_name_is_the_pyapi_object() -> None:
    assert set(swarmatlas.__all__) - {"__version__"} == set(pyapi.__all__)
    for name in pyapi.__all__:
        assert getattr(swarmatlas, name) is getattr(pyapi, name)
