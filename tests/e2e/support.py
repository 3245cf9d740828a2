"""Helpers of the browser tests: a real ``swarmatlas serve`` process, the built frontend,
Debian's Chromium driven by Playwright, screenshots for people to look at."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from tests.support import wait_for

ROOT = Path(__file__).resolve().parents[2]
STATIC = ROOT / "backend" / "swarmatlas" / "static"
FRONTEND = ROOT / "frontend"
SCREENSHOTS = ROOT / "test-artifacts" / "screenshots"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 1280, "height": 800}


def chromium_path() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _newest_source() -> float:
    files = [p for p in (FRONTEND / "src").rglob("*") if p.is_file()]
    files += [FRONTEND / "index.html", FRONTEND / "vite.config.ts"]
    return max(p.stat().st_mtime for p in files if p.exists())


def ensure_frontend_built() -> None:
    """Build the app with ``npm run build`` unless static/ is newer than every source file."""
    index = STATIC / "index.html"
    if index.is_file() and index.stat().st_mtime >= _newest_source():
        return
    npm = shutil.which("npm")
    if npm is None:
        raise RuntimeError("npm is needed to build the frontend for the browser tests")
    subprocess.run(
        [npm, "run", "--silent", "build"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL
    )


def get_json(url: str, timeout: float = 10.0) -> Any:
    with urllib.request.urlopen(url, timeout=timeout) as res:
        return json.loads(res.read().decode())


@contextmanager
def running_server(
    data_dir: Path, *, workers: int = 1, log: Path | None = None, env: dict[str, str] | None = None
) -> Iterator[str]:
    """Start ``swarmatlas serve`` on a free port (``env`` added to its environment); yields its
    base URL; stops it afterwards."""
    port = free_port()
    cmd = [
        sys.executable,
        "-m",
        "swarmatlas.cli",
        "serve",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--data-dir",
        str(data_dir),
        "--workers",
        str(workers),
        "--log-level",
        "warning",
    ]
    out = open(log, "wb") if log else subprocess.DEVNULL  # noqa: SIM115
    proc = subprocess.Popen(
        cmd,
        cwd=ROOT,
        stdout=out,
        stderr=subprocess.STDOUT,
        env={**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})},
        start_new_session=True,
    )
    base = f"http://127.0.0.1:{port}"
    try:

        def answers() -> bool:
            if proc.poll() is not None:
                raise RuntimeError(f"swarmatlas serve exited with {proc.returncode}; see {log}")
            try:
                return bool(get_json(f"{base}/api/health", timeout=2)["status"] == "ok")
            except OSError:
                return False

        wait_for(answers, timeout=60, what="swarmatlas serve answers /api/health")
        yield base
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(timeout=10)
        if log:
            out.close()  # type: ignore[union-attr]


def launch_chromium(playwright: Any) -> Any:
    path = chromium_path()
    if path is None:
        raise RuntimeError("Debian's chromium is needed: apt-get install chromium")
    return playwright.chromium.launch(executable_path=path, args=CHROMIUM_ARGS)


def screenshot(page: Any, name: str) -> Path:
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    path = SCREENSHOTS / f"{name}.png"
    page.screenshot(path=str(path))
    return path


# JavaScript predicates the tests wait on -------------------------------------------------

#: Every <img class="gif"> inside the element has loaded and has a size (animations shown).
GIFS_SHOWN = """([sel, n]) => {
  const root = document.querySelector(sel);
  if (!root || root.dataset.ready !== 'true') return false;
  const imgs = [...root.querySelectorAll('img.gif')];
  return imgs.length === n && imgs.every(i => i.complete && i.naturalWidth > 0);
}"""
