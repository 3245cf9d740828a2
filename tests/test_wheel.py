"""``pip install swarmatlas`` gives the whole app without Node: the wheel carries the built
frontend, and ``swarmatlas serve`` from a fresh virtual environment serves it and the API.

The wheel is built from this checkout by pip (the build backend ``scripts/wheel_backend.py``),
installed with its dependencies into a new ``python -m venv``, and run from a folder outside the
checkout with ``PYTHONPATH`` unset, so nothing of the checkout can stand in for the wheel.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from types import ModuleType

import httpx
import pytest

from tests.e2e_server.support import free_port
from tests.support import wait_for

ROOT = Path(__file__).resolve().parents[1]
STATIC = ROOT / "backend" / "swarmatlas" / "static"


def _backend() -> ModuleType:
    spec = importlib.util.spec_from_file_location(
        "wheel_backend", ROOT / "scripts/wheel_backend.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _clean_env() -> dict[str, str]:
    """This environment without anything that would import the checkout instead of the wheel."""
    return {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}


def _pip(*args: str, cwd: Path, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "pip", *args],
        cwd=cwd,
        env=_clean_env(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def test_a_frontend_build_that_is_missing_or_stale_is_refused(tmp_path: Path) -> None:
    backend = _backend()
    with pytest.raises(backend.FrontendMissingError, match="npm run build"):
        backend.check_frontend(tmp_path)
    (tmp_path / "assets").mkdir()
    (tmp_path / "index.html").write_text(
        '<script type="module" src="/assets/index-new.js"></script>'
        '<link rel="stylesheet" href="/assets/index-new.css">'
    )
    (tmp_path / "assets" / "index-new.css").write_text("body{}")
    with pytest.raises(backend.FrontendMissingError, match="assets/index-new.js"):
        backend.check_frontend(tmp_path)
    (tmp_path / "assets" / "index-new.js").write_text("1")
    assert backend.check_frontend(tmp_path) == ["assets/index-new.js", "assets/index-new.css"]


@pytest.mark.slow
def test_building_a_wheel_without_the_frontend_fails_and_names_the_command(tmp_path: Path) -> None:
    tree = tmp_path / "tree"
    tree.mkdir()
    for name in ("pyproject.toml", "README.md", "MANIFEST.in"):
        shutil.copy(ROOT / name, tree / name)
    (tree / "scripts").mkdir()
    shutil.copy(ROOT / "scripts" / "wheel_backend.py", tree / "scripts")
    ignore = shutil.ignore_patterns("static", "__pycache__", "*.egg-info")
    shutil.copytree(ROOT / "backend", tree / "backend", ignore=ignore)
    run = _pip("wheel", "--no-deps", ".", "-w", str(tmp_path / "dist"), cwd=tree)
    assert run.returncode != 0
    assert "the built frontend is missing" in run.stdout + run.stderr
    assert "npm run build" in run.stdout + run.stderr
    assert not list(tmp_path.glob("dist/*.whl"))


def _build_wheel(out: Path) -> Path:
    run = _pip("wheel", "--no-deps", str(ROOT), "-w", str(out), cwd=out.parent)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    (wheel,) = out.glob("swarmatlas-*.whl")
    return wheel


def _install(wheel: Path, venv: Path) -> Path:
    """A fresh venv holding the wheel and its dependencies at the versions this run tests with
    (so pip takes them from its cache or the local index instead of resolving anew); its
    ``swarmatlas`` script."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    freeze = _pip("freeze", "--exclude-editable", cwd=venv.parent).stdout.splitlines()
    pins = [line for line in freeze if "==" in line and not line.startswith("swarmatlas")]
    constraints = venv.parent / "constraints.txt"
    constraints.write_text("\n".join(pins) + "\n")
    python = venv / "bin" / "python"
    # --no-compile: byte-compiling numpy, scipy and numba's files would double the install time
    args = ("--python", str(python), "install", "--no-compile", "-c", str(constraints), str(wheel))
    run = _pip(*args, cwd=venv.parent, timeout=900)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return venv / "bin" / "swarmatlas"


@pytest.mark.slow
def test_the_wheel_installed_in_a_fresh_venv_serves_the_app_and_its_api(tmp_path: Path) -> None:
    if not (STATIC / "index.html").is_file():
        pytest.fail("build the frontend first (npm run build): the wheel must carry it")
    wheel = _build_wheel(tmp_path / "dist")
    with zipfile.ZipFile(wheel) as zf:
        names = set(zf.namelist())
    built = {p.relative_to(STATIC.parents[1]).as_posix() for p in STATIC.rglob("*") if p.is_file()}
    assert built and built <= names  # every file of the frontend build

    script = _install(wheel, tmp_path / "venv")
    where = subprocess.run(
        [str(tmp_path / "venv/bin/python"), "-c", "import swarmatlas; print(swarmatlas.__file__)"],
        cwd=tmp_path,
        env=_clean_env(),
        capture_output=True,
        text=True,
        check=True,
    )
    assert where.stdout.startswith(str(tmp_path / "venv")), where.stdout  # the wheel, not ROOT

    port, log = free_port(), tmp_path / "serve.log"
    with open(log, "wb") as out:
        proc = subprocess.Popen(
            [
                str(script),
                "serve",
                "--port",
                str(port),
                "--data-dir",
                str(tmp_path / "data"),
                "--workers",
                "1",
                "--log-level",
                "warning",
            ],
            cwd=tmp_path,
            env=_clean_env(),
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    url = f"http://127.0.0.1:{port}"
    try:

        def health() -> httpx.Response | None:
            if proc.poll() is not None:
                raise AssertionError(f"serve exited: {log.read_text()[-3000:]}")
            try:
                return httpx.get(f"{url}/api/health", timeout=2)
            except httpx.HTTPError:
                return None

        assert wait_for(health, timeout=180, what="the installed server answers").status_code == 200
        page = httpx.get(f"{url}/", timeout=30)
        assert page.status_code == 200 and "text/html" in page.headers["content-type"]
        assert "has not been built" not in page.text
        scripts = re.findall(r'src="(/assets/[^"]+\.js)"', page.text)
        assert scripts, page.text
        js = httpx.get(url + scripts[0], timeout=30)
        assert js.status_code == 200 and "javascript" in js.headers["content-type"]
        assert js.content == (STATIC / scripts[0].lstrip("/")).read_bytes()
        options = httpx.get(f"{url}/api/options", timeout=60)
        assert options.status_code == 200, options.text
        assert "hil-ns" in options.json()["modes"]
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=30)
