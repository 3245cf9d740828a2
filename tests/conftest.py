"""Fixtures shared across the test packages: one real Dask cluster for the whole run."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from tests.dask_support import DaskProcesses


@pytest.fixture(scope="session")
def dask_cluster(tmp_path_factory: pytest.TempPathFactory) -> Iterator[DaskProcesses]:
    """A ``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1 (slow to start:
    shared by every test that asks for it; tests that kill the scheduler start their own)."""
    with DaskProcesses(tmp_path_factory.mktemp("dask"), n_workers=2) as cluster:
        yield cluster
