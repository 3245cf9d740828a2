"""The frontend's generated API types match the backend's OpenAPI schema (``npm run gen:api``)."""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.e2e.support import FRONTEND, ROOT

API_DIR = FRONTEND / "src" / "api"


def _openapi_text() -> str:
    spec = importlib.util.spec_from_file_location(
        "dump_openapi", FRONTEND / "scripts" / "dump_openapi.py"
    )
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return str(module.openapi_text())


def test_committed_openapi_schema_matches_the_backend() -> None:
    committed = (API_DIR / "openapi.json").read_text(encoding="utf-8")
    assert committed == _openapi_text(), (
        "frontend/src/api/openapi.json is out of date with the backend: run `npm run gen:api`"
    )


def _generator_flags() -> list[str]:
    """The flags ``npm run gen:api`` gives openapi-typescript (package.json says them once)."""
    script = json.loads((ROOT / "package.json").read_text(encoding="utf-8"))["scripts"]["gen:api"]
    call = next(part for part in script.split("&&") if "openapi-typescript" in part).split()
    out = call.index("-o")
    return call[out + 2 :]


def test_generated_typescript_matches_the_committed_schema(tmp_path: Path) -> None:
    npx = shutil.which("npx")
    tool = ROOT / "node_modules" / ".bin" / "openapi-typescript"
    if npx is None or not tool.exists():  # scripts/test.sh installs them; in CI that is a failure
        missing = "the frontend's npm packages are not installed (npm ci)"
        if os.environ.get("CI"):
            pytest.fail(missing)
        pytest.skip(missing)
    out = tmp_path / "schema.d.ts"
    subprocess.run(
        [str(tool), str(API_DIR / "openapi.json"), "-o", str(out), *_generator_flags()],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    assert out.read_text(encoding="utf-8") == (API_DIR / "schema.d.ts").read_text(
        encoding="utf-8"
    ), "frontend/src/api/schema.d.ts is out of date: run `npm run gen:api`"
