"""The API contract tells the truth: schemathesis, all checks, against a real ``swarmatlas serve``.

Every operation of ``/openapi.json`` is exercised with schema-valid and schema-violating
requests (examples, coverage, fuzzing) and in stateful sequences (create a session, act on it,
save its tiles, ...); each response must match what the schema documents: its status, its body
shape, its headers (``Allow`` on 405s), and no 5xx. A fixed seed makes the run repeatable.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.e2e_server.support import Server

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]

CONFIG = Path(__file__).with_name("schemathesis.toml")
SEED = os.environ.get("SWARMATLAS_CONTRACT_SEED", "1")
EXAMPLES = os.environ.get("SWARMATLAS_CONTRACT_EXAMPLES", "30")


def _schemathesis() -> str:
    exe = shutil.which("schemathesis", path=str(Path(sys.executable).parent))
    if exe is None:  # the dev extra installs it; in CI its absence is a failure
        pytest.fail("schemathesis is not installed: pip install -e '.[dev]'")
    return exe


def test_every_operation_keeps_its_documented_contract(tmp_path: Path) -> None:
    server = Server(tmp_path / "data", workers=2).start()
    try:
        run = subprocess.run(
            [
                _schemathesis(),
                "--config-file",
                str(CONFIG),
                "run",
                f"{server.url}/openapi.json",  # every check is on (schemathesis.toml)
                "--seed",
                SEED,
                "--max-examples",
                EXAMPLES,
                "--workers",
                "1",
                "--request-timeout",
                "120",
                "--no-color",
            ],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=840,
        )
    finally:
        server.stop()
    report = run.stdout[-20000:] + run.stderr[-4000:]
    assert run.returncode == 0, report
    assert "Tested: " in report and "generated" in report, report  # it did run the cases
