"""Real Dask processes for the tests: ``dask scheduler`` and ``dask worker`` on 127.0.0.1.

The command-line entry points the ``dask`` extra installs, run as subprocesses with this
interpreter's environment (``PYTHONPATH`` included, so the workers import this SwarmAtlas).
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path
from typing import Any

from tests.support import children, wait_for

# the `dask` console script the extra installs beside this interpreter (else the same CLI
# through `python -m dask`)
_SCRIPT = Path(sys.executable).with_name("dask")
DASK = [str(_SCRIPT)] if _SCRIPT.exists() else [sys.executable, "-m", "dask"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def subprocess_env() -> dict[str, str]:
    backend = str(Path(__file__).resolve().parents[1] / "backend")
    path = os.environ.get("PYTHONPATH", "")
    return {
        **os.environ,
        "PYTHONPATH": backend + (os.pathsep + path if path else ""),
        # one task per worker at a time, as the docker-compose scheduler runs
        "DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION": "1.0",
    }


class DaskProcesses:
    """One ``dask scheduler`` and ``n_workers`` single-threaded ``dask worker`` processes."""

    def __init__(self, log_dir: Path, n_workers: int = 2, *, port: int | None = None) -> None:
        self.log_dir = log_dir
        self.n_workers = n_workers
        self.port = port or free_port()
        self.scheduler: subprocess.Popen[bytes] | None = None
        self.workers: list[subprocess.Popen[bytes]] = []

    @property
    def address(self) -> str:
        return f"tcp://127.0.0.1:{self.port}"

    def _spawn(self, args: list[str], name: str) -> subprocess.Popen[bytes]:
        self.log_dir.mkdir(parents=True, exist_ok=True)
        with open(self.log_dir / f"{name}.log", "ab") as log:
            return subprocess.Popen(
                [*DASK, *args], stdout=log, stderr=subprocess.STDOUT, env=subprocess_env()
            )

    def start_scheduler(self) -> None:
        args = ["scheduler", "--host", "127.0.0.1", "--port", str(self.port), "--no-dashboard"]
        scheduler = self._spawn(args, f"scheduler-{self.port}")
        self.scheduler = scheduler

        def listening() -> bool:
            if scheduler.poll() is not None:
                raise AssertionError(f"dask scheduler exited: see {self.log_dir}")
            with (
                contextlib.suppress(OSError),
                socket.create_connection(("127.0.0.1", self.port), timeout=0.5),
            ):
                return True
            return False

        wait_for(listening, timeout=60, what="the dask scheduler listens")

    def start_worker(self) -> subprocess.Popen[bytes]:
        i = len(self.workers)
        args = [
            "worker",
            self.address,
            "--nthreads",
            "1",
            "--nworkers",
            "1",
            "--host",
            "127.0.0.1",
            "--no-dashboard",
            "--name",
            f"w{self.port}-{i}",
            "--local-directory",
            str(self.log_dir / f"worker-{i}"),
        ]
        proc = self._spawn(args, f"worker-{self.port}-{i}")
        self.workers.append(proc)
        return proc

    def start(self) -> DaskProcesses:
        self.start_scheduler()
        for _ in range(self.n_workers):
            self.start_worker()
        self.wait_for_workers(self.n_workers)
        return self

    def wait_for_workers(self, n: int, timeout: float = 120.0) -> None:
        import distributed

        with distributed.Client(self.address, timeout=30, set_as_default=False) as client:
            client.wait_for_workers(n, timeout=timeout)

    def worker_processes(self) -> list[int]:
        """Every process of the workers: each ``dask worker`` (its nanny) and its children."""
        pids = [p.pid for p in self.workers if p.poll() is None]
        return pids + [c for p in pids for c in children(p)]

    def kill_scheduler(self) -> None:
        if self.scheduler is not None and self.scheduler.poll() is None:
            self.scheduler.send_signal(signal.SIGKILL)
            self.scheduler.wait(timeout=30)

    def stop(self) -> None:
        for proc in [*self.workers, self.scheduler]:
            if proc is not None and proc.poll() is None:
                proc.terminate()
        for proc in [*self.workers, self.scheduler]:
            if proc is None:
                continue
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=10)
        self.workers = []

    def __enter__(self) -> DaskProcesses:
        return self.start()

    def __exit__(self, *exc: Any) -> None:
        self.stop()


def kill_one_worker(pool: Any) -> int:
    """SIGKILL the process of one worker of ``pool``'s cluster (its nanny starts a new one)."""
    pid = sorted(pool.worker_pids().values())[0]
    os.kill(pid, signal.SIGKILL)
    return pid
