"""docker-compose.yml and the Dockerfile, read as files (no Docker engine on these machines):
the scheduler and workers are the image's own `dask` commands, the app points at them, and the
worker service can be scaled."""

from __future__ import annotations

import tomllib
from pathlib import Path

import yaml

from swarmatlas.config import check_scheduler

ROOT = Path(__file__).resolve().parents[1]


def test_compose_runs_a_scheduler_scalable_workers_and_the_app_pointed_at_them() -> None:
    services = yaml.safe_load((ROOT / "docker-compose.yml").read_text())["services"]
    assert set(services) == {"scheduler", "worker", "swarmatlas"}
    images = {s["image"] for s in services.values()}
    assert images == {"swarmatlas:latest"}  # one image: the same SwarmAtlas everywhere
    scheduler = services["scheduler"]["command"]
    assert scheduler[:2] == ["dask", "scheduler"]
    port = scheduler[scheduler.index("--port") + 1]
    address = f"tcp://scheduler:{port}"
    worker = services["worker"]
    assert worker["command"][:3] == ["dask", "worker", address]
    assert worker["command"][worker["command"].index("--nthreads") + 1] == "1"
    # `--scale worker=N` needs workers without a fixed name or host port
    assert "container_name" not in worker and "ports" not in worker
    app = services["swarmatlas"]["environment"]
    assert check_scheduler(app["SWARMATLAS_DASK_SCHEDULER"]) == address
    assert int(app["SWARMATLAS_WORKERS"]) >= 1  # renders and the playground stay local
    saturation = services["scheduler"]["environment"]
    assert saturation["DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION"] == "1.0"


def test_the_image_installs_the_dask_extra() -> None:
    dockerfile = (ROOT / "Dockerfile").read_text()
    assert 'pip install --no-cache-dir ".[dask]"' in dockerfile
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert 'dask = ["dask==2026.11.0", "distributed==2026.11.0"]' in pyproject
    assert "SWARMATLAS_EXTRAS=dev,torch,dask" in (ROOT / "scripts" / "test.sh").read_text()


def test_the_image_copies_the_build_backend_before_it_installs() -> None:
    build = tomllib.loads((ROOT / "pyproject.toml").read_text())["build-system"]
    module = build["build-backend"].split(":")[0].replace(".", "/") + ".py"
    dockerfile = (ROOT / "Dockerfile").read_text()
    install = dockerfile.index("pip install")
    for folder in build.get("backend-path", []):
        copied = f"COPY {folder}/{module} ./{folder}/"
        assert copied in dockerfile and dockerfile.index(copied) < install
        assert (ROOT / folder / module).is_file()
