"""Shared helpers of the web-backend tests: an app on a temporary data folder (waiting on a
condition is ``tests.support.wait_for``)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from swarmatlas.api.app import create_app
from swarmatlas.config import Settings

SMALL_STEPS = 200


def make_settings(data_dir: Path, **overrides: Any) -> Settings:
    base: dict[str, Any] = {
        "data_dir": data_dir,
        "workers": 0,
        "render_size": 64,
        "render_frame_every": 20,
        "static_dir": data_dir / "no-frontend",
        "allowed_hosts": ["testserver"],  # the TestClient's host name
    }
    base.update(overrides)
    return Settings(**base)


@contextmanager
def running_client(data_dir: Path, **overrides: Any) -> Iterator[TestClient]:
    """A TestClient whose lifespan (engine, pool, resume) runs for the ``with`` block."""
    with TestClient(create_app(make_settings(data_dir, **overrides))) as client:
        yield client


def session_ready(client: TestClient, session_id: int) -> Callable[[], dict[str, Any] | None]:
    def check() -> dict[str, Any] | None:
        body = client.get(f"/api/sessions/{session_id}").json()
        return body if body["current"] is not None else None

    return check


GOOD_GENOME = [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]


def without_suggestions(shown: Any) -> Any:
    """A generation (or its tiles) without the tiles' label suggestions: those are what the
    taxonomy knows at the time of the read (the gallery prior loads in the background), while
    everything else of a generation must come back exactly."""
    if isinstance(shown, list):
        return [{k: v for k, v in t.items() if k != "suggestions"} for t in shown]
    if isinstance(shown, dict) and "tiles" in shown:
        return {**shown, "tiles": without_suggestions(shown["tiles"])}
    return shown
