"""Run a real ``swarmatlas serve`` process on a free port and talk to it over HTTP."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path
from typing import Any

import httpx

from tests.support import children, process_state, wait_for

# The real command line, ``swarmatlas serve``, run with this interpreter.
SERVE = [sys.executable, "-m", "swarmatlas.cli", "serve"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Server:
    """One server process; ``start()`` waits for /api/health, ``kill()`` sends SIGKILL."""

    def __init__(
        self,
        data_dir: Path,
        *,
        workers: int = 1,
        env: dict[str, str] | None = None,
        args: list[str] | None = None,
        token: str | None = None,
    ):
        self.data_dir = data_dir
        self.workers = workers
        self.args = list(args or [])
        self.token = token  # sent as Authorization: Bearer by get() and post()
        self.port = free_port()
        self.env = {
            **os.environ,
            "SWARMATLAS_RENDER_SIZE": "64",
            "SWARMATLAS_RENDER_FRAME_EVERY": "20",
            **(env or {}),
        }
        self.proc: subprocess.Popen[bytes] | None = None
        self.log = data_dir.parent / f"server-{self.port}.log"

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    @property
    def ws_url(self) -> str:
        return f"ws://127.0.0.1:{self.port}"

    def start(self, timeout: float = 120.0) -> Server:
        self.data_dir.mkdir(parents=True, exist_ok=True)
        with open(self.log, "ab") as log:
            self.proc = subprocess.Popen(
                [
                    *SERVE,
                    "--port",
                    str(self.port),
                    "--data-dir",
                    str(self.data_dir),
                    "--workers",
                    str(self.workers),
                    "--log-level",
                    "warning",
                    *self.args,
                ],
                stdout=log,
                stderr=subprocess.STDOUT,
                env=self.env,
            )
        proc = self.proc

        def answers() -> bool:
            if proc.poll() is not None:
                raise AssertionError(f"server exited: {self.log.read_text()[-2000:]}")
            try:
                return httpx.get(f"{self.url}/api/health", timeout=1).status_code == 200
            except httpx.HTTPError:
                return False

        wait_for(answers, timeout=timeout, what="the server answers /api/health")
        return self

    def kill(self) -> list[int]:
        """SIGKILL the server; returns the pids of its pool workers, which must exit by
        themselves (``workers.tasks.init_pool_worker``); see :func:`wait_gone`."""
        assert self.proc is not None
        workers = self.worker_pids()
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(timeout=30)
        return workers

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            kids = self.children()
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=30)
            for pid in kids:
                with contextlib.suppress(ProcessLookupError):
                    os.kill(pid, signal.SIGKILL)

    def children(self) -> list[int]:
        """Process ids whose parent is the server (pool workers, resource tracker)."""
        assert self.proc is not None
        return children(self.proc.pid)

    def worker_pids(self) -> list[int]:
        pids = []
        for pid in self.children():
            try:
                cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
            except OSError:
                continue
            if b"spawn_main" in cmd:
                pids.append(pid)
        return pids

    @property
    def headers(self) -> dict[str, str]:
        return {} if self.token is None else {"Authorization": f"Bearer {self.token}"}

    def get(self, path: str) -> Any:
        r = httpx.get(self.url + path, timeout=60, headers=self.headers)
        assert r.status_code == 200, r.text
        return r.json()

    def fetch(self, path: str) -> bytes:
        """The body of a GET (a render file)."""
        r = httpx.get(self.url + path, timeout=120, headers=self.headers)
        assert r.status_code == 200, r.text
        return r.content

    def post(self, path: str, body: Any = None, status: int | None = None) -> Any:
        r = httpx.post(self.url + path, json=body, timeout=60, headers=self.headers)
        assert r.status_code == (status or r.status_code) and r.status_code < 400, r.text
        return r.json()


def serve_refuses(data_dir: Path, *args: str, env: dict[str, str] | None = None) -> str:
    """Run ``swarmatlas serve ARGS`` expecting it to refuse to start (exit code 2); its output."""
    run = subprocess.run(
        [*SERVE, "--data-dir", str(data_dir), "--port", str(free_port()), *args],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, **(env or {})},
    )
    assert run.returncode == 2, (run.returncode, run.stdout, run.stderr)
    return run.stdout + run.stderr


def alive(pid: int) -> bool:
    """Whether process ``pid`` exists and is not a zombie."""
    return process_state(pid) not in (None, "Z")


def wait_gone(pids: list[int], timeout: float = 20.0) -> list[int]:
    """Wait until none of ``pids`` runs; SIGKILL and return those still running at ``timeout``
    (so a failing test leaves no process behind)."""
    with contextlib.suppress(AssertionError):
        wait_for(lambda: not any(alive(p) for p in pids), timeout=timeout, what="processes end")
    left = [p for p in pids if alive(p)]
    for pid in left:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    return left
