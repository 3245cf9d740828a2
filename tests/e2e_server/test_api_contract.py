"""The API contract tells the truth: schemathesis, all checks, against a real ``swarmatlas serve``.

Every operation of ``/openapi.json`` is exercised with schema-valid and schema-violating
requests (examples, coverage, fuzzing) and in stateful sequences (create a session, act on it,
save its tiles, ...); each response must match what the schema documents: its status, its body
shape, its headers (``Allow`` on 405s), and no 5xx. Fixed seeds make the runs repeatable;
several seeds with fewer examples each explore more than one seed with many (another seed
found what the first one never reached).

The coverage phase does not depend on the seed (schemathesis draws its values with a fixed
Hypothesis seed of its own: seeds 1 and 2 send the very same coverage requests, in the same
order, to a fresh server and get the same answers), so only the first seed runs it; every seed
runs the examples (a few seconds; they leave some sessions and discoveries for the fuzzer to
find) and the phases its seed steers, fuzzing and the stateful sequences. The coverage phase was
most of each run's time, and repeating it checked nothing new.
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
#: The seeds the contract runs with (comma-separated); each run makes EXAMPLES per operation.
SEEDS = os.environ.get("SWARMATLAS_CONTRACT_SEEDS", "1,2,3").split(",")
EXAMPLES = os.environ.get("SWARMATLAS_CONTRACT_EXAMPLES", "10")
#: The phases of each seed after the first: all but the seed-independent coverage phase, which
#: the first seed runs (see the module's docstring).
LATER_SEEDS_PHASES = "examples,fuzzing,stateful"


def _phases(seed: str) -> list[str]:
    """Every phase for the first seed; for each further seed, all but the coverage phase."""
    return [] if seed == SEEDS[0] else ["--phases", LATER_SEEDS_PHASES]


def _schemathesis() -> str:
    exe = shutil.which("schemathesis", path=str(Path(sys.executable).parent))
    if exe is None:  # the dev extra installs it; in CI its absence is a failure
        pytest.fail("schemathesis is not installed: pip install -e '.[dev]'")
    return exe


def _run(server: Server, tmp_path: Path, seed: str, *extra: str, timeout: int = 840) -> str:
    run = subprocess.run(
        [
            _schemathesis(),
            "--config-file",
            str(CONFIG),
            "run",
            f"{server.url}/openapi.json",  # every check is on (schemathesis.toml)
            "--seed",
            seed,
            "--max-examples",
            EXAMPLES,
            "--workers",
            "1",
            "--request-timeout",
            "120",
            "--no-color",
            *_phases(seed),
            *extra,
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    report = run.stdout[-20000:] + run.stderr[-4000:]
    assert run.returncode == 0, report
    assert "Tested: " in report and "generated" in report, report  # it did run the cases
    if seed == SEEDS[0]:  # the one run of the coverage phase did run
        assert "Coverage (in " in report, report
    return report


@pytest.mark.parametrize("seed", SEEDS)
def test_every_operation_keeps_its_documented_contract(tmp_path: Path, seed: str) -> None:
    """The single-user server (no token): every operation."""
    server = Server(tmp_path / "data", workers=2).start()
    try:
        _run(server, tmp_path, seed)
    finally:
        server.stop()


ADMIN = "contract-admin-token-0123456789"
PARTICIPANT_STUDY = {
    "name": "Contract",
    "conditions": [
        {
            "mode": mode,
            "options": {"steps": 40},
            "questionnaire": {"items": [{"kind": "likert", "id": "ease", "text": "Easy?"}]},
        }
        for mode in ("hil-rand", "swarm-chemistry")
    ],
}


@pytest.mark.parametrize("seed", SEEDS)
def test_the_study_and_login_routes_keep_their_contract_with_an_admin_token(
    tmp_path: Path, seed: str
) -> None:
    """With an admin token: the study, participant and login routes, the token sent as a
    bearer (schemathesis's ignored_auth check then also asks each of them without it, and
    with a wrong one, expecting a 401); then a participant's own routes with their token."""
    server = Server(
        tmp_path / "data", workers=1, env={"SWARMATLAS_ADMIN_TOKEN": ADMIN}, token=ADMIN
    ).start()
    try:
        _run(
            server,
            tmp_path,
            seed,
            "--header",
            f"Authorization: Bearer {ADMIN}",
            "--include-path-regex",
            "^/api/(studies|me|auth|login|logout)",
            timeout=600,
        )
        # and a participant's own routes, with a participant's token
        study = server.post("/api/studies", PARTICIPANT_STUDY)
        link = server.post(f"/api/studies/{study['id']}/participants", {"count": 1})[0]
        _run(
            server,
            tmp_path,
            seed,
            "--header",
            f"Authorization: Bearer {link['token']}",
            "--include-path-regex",
            "^/api/me",
            timeout=300,
        )
    finally:
        server.stop()
