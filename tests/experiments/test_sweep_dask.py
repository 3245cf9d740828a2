"""The automated sweep on every kind of pool: all runs at once, the same bytes, resumable.

One small sweep (two representations, both sources, one seed: four runs, twelve taxonomies) is
made once in this process, one run after another (the default, ``--workers 0``); the same sweep
through local worker processes, a ``LocalCluster`` and real ``dask scheduler`` + ``dask worker``
processes must write the same files, byte for byte, and a sweep that stops half-way (a run
failing, the scheduler killed) must resume to them.
"""

from __future__ import annotations

import subprocess
import sys
import threading
from collections.abc import Hashable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from swarmatlas.experiments.driver import run_sweep
from swarmatlas.experiments.plan import SweepConfig
from swarmatlas.workers import ThreadedPool, WorkerError
from tests.dask_support import DaskProcesses, subprocess_env
from tests.experiments.test_sweep import _run
from tests.support import wait_for

CONFIG = {
    "representations": "handcrafted,learned",
    "seeds": "0",
    "population": "10",
    "generations": "3",
    "samples": "400",
    "steps": "1000",
    "k": "5",
    "render-size": "48",
    "frame-every": "50",
}
ARGS = ["experiment", "automated", "--no-progress"]
for _name, _value in CONFIG.items():
    ARGS += [f"--{_name}", _value]
SWEEP = SweepConfig(
    representations=("handcrafted", "learned"),
    seeds=(0,),
    population=10,
    generations=3,
    samples=400,
    steps=1000,
    k=5,
    render_size=48,
    render_frame_every=50,
)


def _tree(root: Path) -> dict[str, bytes]:
    """Every file of a results folder but the timings, by relative path."""
    return {
        str(p.relative_to(root)): p.read_bytes()
        for p in sorted(root.rglob("*"))
        if p.is_file() and p.name != "times.json"
    }


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> dict[str, bytes]:
    out = tmp_path_factory.mktemp("reference") / "results"
    assert _run([*ARGS, "--out", str(out)]) == 0
    tree = _tree(out)
    assert len([k for k in tree if k.startswith("taxonomies/")]) == 12
    assert len([k for k in tree if k.endswith(".gif")]) > 20
    return tree


@pytest.mark.parametrize("where", ["workers", "local:2", "tcp"])
def test_the_sweep_on_any_pool_writes_the_same_bytes(
    where: str, reference: dict[str, bytes], request: pytest.FixtureRequest, tmp_path: Path
) -> None:
    pool = {
        "workers": ["--workers", "2"],
        "local:2": ["--scheduler", "local:2"],
        "tcp": ["--scheduler", request.getfixturevalue("dask_cluster").address]
        if where == "tcp"
        else [],
    }[where]
    out = tmp_path / "results"
    assert _run([*ARGS, *pool, "--out", str(out)]) == 0
    assert _tree(out) == reference


class _Gate(ThreadedPool):
    """A pool whose first evaluation of each run waits until every run has asked for one, and
    which can make one run fail at a given evaluation."""

    def __init__(
        self, runs: int, *, fail: tuple[str, int] | None = None, timeout: float = 60.0
    ) -> None:
        super().__init__(steps=SWEEP.steps)
        self.barrier = threading.Barrier(runs, timeout=timeout)
        self.fail = fail
        self.calls: dict[Hashable, int] = {}
        self.lock = threading.Lock()

    def evaluate(self, genomes: np.ndarray, seeds: np.ndarray, rep: str, **kw: Any) -> Any:
        group = kw.get("group")
        with self.lock:
            n = self.calls[group] = self.calls.get(group, 0) + 1
        if n == 1:
            self.barrier.wait()  # breaks (fails the sweep) unless the runs are all in flight
        if self.fail is not None and self.fail == (group, n):
            raise WorkerError("lost the connection to the Dask scheduler (a test stand-in)")
        return super().evaluate(genomes, seeds, rep, **kw)


def test_every_run_is_in_flight_at_once(reference: dict[str, bytes], tmp_path: Path) -> None:
    with _Gate(len(SWEEP.runs())) as pool:
        run_sweep(tmp_path / "r", SWEEP, pool)
    assert _tree(tmp_path / "r") == reference
    gate = _Gate(len(SWEEP.runs()), timeout=2.0)
    with gate as pool, pytest.raises(threading.BrokenBarrierError):
        run_sweep(tmp_path / "one-by-one", SWEEP, pool, runs_at_once=1)


def test_a_failing_run_stops_the_sweep_and_a_rerun_finishes_the_same_bytes(
    reference: dict[str, bytes], tmp_path: Path
) -> None:
    out = tmp_path / "r"
    gate = _Gate(len(SWEEP.runs()), fail=("learned/random-s0", 3))
    with gate as pool, pytest.raises(WorkerError, match="a test stand-in"):
        run_sweep(out, SWEEP, pool)
    lines = (out / "runs/learned/random-s0/archive.jsonl").read_bytes().count(b"\n")
    assert lines == 200  # its two finished blocks are kept
    assert not (out / "taxonomies/learned/random-s0").exists()
    with ThreadedPool(steps=SWEEP.steps) as pool:
        run_sweep(out, SWEEP, pool)
    assert _tree(out) == reference


def _wait_for(path: Path, lines: int, timeout: float = 120.0) -> None:
    wait_for(
        lambda: path.exists() and path.read_bytes().count(b"\n") >= lines,
        timeout=timeout,
        what=f"{path} reaches {lines} lines",
    )


@pytest.mark.slow
def test_a_sweep_whose_scheduler_went_away_continues_to_the_same_bytes(
    reference: dict[str, bytes], tmp_path: Path
) -> None:
    out = tmp_path / "results"
    with DaskProcesses(tmp_path / "first", n_workers=1) as first:
        proc = subprocess.Popen(
            [sys.executable, "-m", "swarmatlas.cli", *ARGS, "--out", str(out)]
            + ["--scheduler", first.address],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=subprocess_env(),
        )
        _wait_for(out / "runs/handcrafted/random-s0/archive.jsonl", 100)
        first.kill_scheduler()
        _, err = proc.communicate(timeout=120)
    assert proc.returncode == 1, err
    assert "lost the connection to the Dask scheduler" in err
    assert "run the same command again" in err
    with DaskProcesses(tmp_path / "second", n_workers=1) as second:
        assert _run([*ARGS, "--out", str(out), "--scheduler", second.address]) == 0
    assert _tree(out) == reference
