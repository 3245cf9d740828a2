"""Fixtures of the browser tests: one server and one Chromium per test module."""

from __future__ import annotations

import os
from collections.abc import Iterator
from typing import Any

import pytest

from tests.e2e.support import (
    VIEWPORT,
    chromium_path,
    ensure_frontend_built,
    launch_chromium,
    running_server,
)

sync_api = pytest.importorskip("playwright.sync_api")


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A real ``swarmatlas serve`` on a free port and an empty data folder."""
    ensure_frontend_built()
    tmp = tmp_path_factory.mktemp("serve")
    with running_server(tmp / "data", workers=1, log=tmp / "server.log") as base:
        yield base


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if chromium_path() is None:  # scripts/test.sh installs it; in CI a missing browser is a failure
        missing = "Debian's chromium is not installed (apt-get install chromium)"
        if os.environ.get("CI"):
            pytest.fail(missing)
        pytest.skip(missing)
    with sync_api.sync_playwright() as p:
        b = launch_chromium(p)
        yield b
        b.close()


@pytest.fixture
def page(browser: Any, server: str) -> Iterator[Any]:
    """A fresh page at 1280x800; fails the test on uncaught page errors."""
    context = browser.new_context(viewport=VIEWPORT, base_url=server)
    context.set_default_timeout(30_000)
    pg = context.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    yield pg
    context.close()
    assert not errors, f"uncaught errors in the page: {errors}"


@pytest.fixture
def base_url(server: str) -> str:
    return server
