"""``swarmatlas search --scheduler``: the same run folders, byte for byte, on a Dask cluster, and
faults that cost a retry (a worker killed) or a ``--resume`` (the scheduler gone), never a
finished generation."""

from __future__ import annotations

import subprocess
import sys
import threading
from pathlib import Path

import pytest
from tests.dask_support import DaskProcesses, kill_one_worker, subprocess_env
from tests.search.test_cli_search import run_cli
from tests.support import wait_for

NOVELTY = ["search", "novelty", "--population", "20", "--generations", "4", "--k", "5"]
NOVELTY += ["--steps", "200", "--seed", "3", "--no-progress"]
RANDOM = ["search", "random", "--samples", "250", "--steps", "200", "--seed", "4"]
RANDOM += ["--representation", "handcrafted", "--no-progress"]


def _files(run: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(run.iterdir())}


@pytest.fixture(scope="module")
def local_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, dict[str, bytes]]:
    """The same runs in this process (the default, ``--workers 0``)."""
    root = tmp_path_factory.mktemp("local")
    assert run_cli([*NOVELTY, "--out", str(root / "novelty")]) == 0
    assert run_cli([*RANDOM, "--out", str(root / "random")]) == 0
    return {"novelty": _files(root / "novelty"), "random": _files(root / "random")}


@pytest.mark.parametrize("where", ["tcp", "local:2"])
def test_runs_on_dask_write_the_bytes_of_a_local_run(
    where: str,
    local_runs: dict[str, dict[str, bytes]],
    request: pytest.FixtureRequest,
    tmp_path: Path,
) -> None:
    scheduler = request.getfixturevalue("dask_cluster").address if where == "tcp" else where
    for name, argv in (("novelty", NOVELTY), ("random", RANDOM)):
        out = tmp_path / name
        assert run_cli([*argv, "--out", str(out), "--scheduler", scheduler]) == 0
        assert _files(out) == local_runs[name]


def test_the_environment_variable_chooses_the_scheduler_and_workers_overrides_it(
    local_runs: dict[str, dict[str, bytes]], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setenv("SWARMATLAS_DASK_SCHEDULER", "nowhere")
    assert run_cli([*RANDOM, "--out", str(tmp_path / "bad")]) == 2  # named, nothing written
    assert not (tmp_path / "bad").exists()
    assert run_cli([*RANDOM, "--workers", "1", "--out", str(tmp_path / "w")]) == 0
    assert _files(tmp_path / "w") == local_runs["random"]
    monkeypatch.setenv("SWARMATLAS_DASK_SCHEDULER", "local:1")
    assert run_cli([*RANDOM, "--out", str(tmp_path / "env")]) == 0
    assert _files(tmp_path / "env") == local_runs["random"]
    both = [*RANDOM, "--workers", "2", "--scheduler", "local:1", "--out", str(tmp_path / "x")]
    assert run_cli(both) == 2


def _wait_for_lines(path: Path, n: int, timeout: float = 120.0) -> None:
    wait_for(
        lambda: path.exists() and path.read_bytes().count(b"\n") >= n,
        timeout=timeout,
        what=f"{path} reaches {n} lines",
    )


SLOW = ["search", "novelty", "--population", "10", "--generations", "5", "--k", "4"]
SLOW += ["--steps", "20000", "--seed", "8", "--no-progress"]  # ~0.4 s of work a generation


@pytest.fixture(scope="module")
def slow_local(tmp_path_factory: pytest.TempPathFactory) -> dict[str, bytes]:
    out = tmp_path_factory.mktemp("slow") / "run"
    assert run_cli([*SLOW, "--out", str(out)]) == 0
    return _files(out)


@pytest.mark.slow
def test_a_worker_killed_mid_search_costs_a_retry_not_the_search(
    dask_cluster: DaskProcesses, slow_local: dict[str, bytes], tmp_path: Path
) -> None:
    from swarmatlas.workers.dask_pool import DaskPool

    out = tmp_path / "run"
    codes: list[int] = []
    argv = [*SLOW, "--out", str(out), "--scheduler", dask_cluster.address]
    thread = threading.Thread(target=lambda: codes.append(run_cli(argv)))
    thread.start()
    _wait_for_lines(out / "archive.jsonl", 10)  # generation 0 is written, 1 is running
    with DaskPool(dask_cluster.address) as watcher:
        kill_one_worker(watcher)
    thread.join(timeout=300)
    assert codes == [0]
    assert _files(out) == slow_local
    dask_cluster.wait_for_workers(2)


@pytest.mark.slow
def test_the_scheduler_going_away_loses_no_generation_and_resume_finishes_the_bytes(
    slow_local: dict[str, bytes], tmp_path: Path
) -> None:
    out = tmp_path / "run"
    with DaskProcesses(tmp_path / "first", n_workers=1) as first:
        argv = [*SLOW, "--out", str(out), "--scheduler", first.address]
        proc = subprocess.Popen(
            [sys.executable, "-m", "swarmatlas.cli", *argv],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=subprocess_env(),
        )
        _wait_for_lines(out / "archive.jsonl", 20)
        first.kill_scheduler()
        _, err = proc.communicate(timeout=120)
    assert proc.returncode == 1, err
    assert "lost the connection to the Dask scheduler" in err and "--resume" in err
    kept = (out / "archive.jsonl").read_bytes()
    assert kept.count(b"\n") % 10 == 0 and kept.count(b"\n") >= 20  # whole generations only
    assert slow_local["archive.jsonl"].startswith(kept)
    with DaskProcesses(tmp_path / "second", n_workers=1) as second:
        again = [*SLOW, "--out", str(out), "--scheduler", second.address, "--resume"]
        assert run_cli(again) == 0
    assert _files(out) == slow_local
