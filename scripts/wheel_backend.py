"""The build backend of SwarmAtlas: setuptools, with the built frontend required in a wheel.

``pip install swarmatlas`` must give a working app without Node, so the wheel carries the
frontend that ``npm run build`` writes into ``backend/swarmatlas/static`` (git-ignored). A wheel
or sdist built before that would install an app that only shows "the frontend has not been
built": building one then fails, naming the command to run. Editable installs
(``pip install -e .``, what ``scripts/setup.sh`` does before it builds the frontend) serve the
folder in place and are not checked.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Any

from setuptools import build_meta as _setuptools
from setuptools.build_meta import (  # noqa: F401  (re-exported: the rest of PEP 517/660)
    build_editable,
    get_requires_for_build_editable,
    get_requires_for_build_sdist,
    get_requires_for_build_wheel,
    prepare_metadata_for_build_editable,
    prepare_metadata_for_build_wheel,
)

ROOT = Path(__file__).resolve().parents[1]
STATIC = ROOT / "backend" / "swarmatlas" / "static"
# `src="/assets/index-XXXX.js"` and `href="/assets/index-XXXX.css"` in Vite's index.html
_ASSET = re.compile(r"""(?:src|href)=["']/?(assets/[^"']+)["']""")


class FrontendMissingError(RuntimeError):
    """The wheel would ship an app without its frontend."""


def check_frontend(static: Path = STATIC) -> list[str]:
    """The asset paths ``static/index.html`` loads, each checked to exist.

    Raises:
        FrontendMissingError: no index.html, or it loads a file that is not there (a stale build).
    """
    index = static / "index.html"
    how = "run `npm ci && npm run build` in the repository root first"
    if not index.is_file():
        raise FrontendMissingError(
            f"the built frontend is missing ({index} does not exist): a wheel without it would "
            f"install an app with no user interface; {how}"
        )
    assets = _ASSET.findall(index.read_text(encoding="utf-8"))
    missing = [a for a in assets if not (static / a).is_file()]
    if not assets or missing:
        raise FrontendMissingError(
            f"{index} loads {', '.join(missing) or 'no script'} that the build did not write: {how}"
        )
    return assets


def _clean_build_dir() -> None:
    # setuptools copies into build/lib and never removes what a source tree no longer has, so an
    # earlier frontend build's hashed assets (or a deleted module) would ride along in the wheel.
    for stale in (ROOT / "build" / "lib", *ROOT.glob("build/bdist.*")):
        shutil.rmtree(stale, ignore_errors=True)


def build_wheel(
    wheel_directory: str,
    config_settings: dict[str, Any] | None = None,
    metadata_directory: str | None = None,
) -> str:
    """PEP 517 ``build_wheel``: setuptools' own, after :func:`check_frontend`."""
    check_frontend()
    _clean_build_dir()
    return str(_setuptools.build_wheel(wheel_directory, config_settings, metadata_directory))


def build_sdist(sdist_directory: str, config_settings: dict[str, Any] | None = None) -> str:
    """PEP 517 ``build_sdist``: an sdist becomes a wheel without Node, so it needs the frontend
    as much as the wheel does."""
    check_frontend()
    return str(_setuptools.build_sdist(sdist_directory, config_settings))
