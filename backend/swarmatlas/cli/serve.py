"""``swarmatlas serve``: run the web server with uvicorn.

Options override the ``SWARMATLAS_*`` environment variables, which override the defaults.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any


def add_serve_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``serve`` on an ``argparse`` subparsers object; ``func`` returns an exit code."""
    p = subparsers.add_parser(
        "serve",
        help="run the web server (API under /api, the frontend at /)",
        description="Run the SwarmAtlas server. Every option can also be set as an environment "
        "variable SWARMATLAS_HOST, SWARMATLAS_PORT, SWARMATLAS_DATA_DIR, SWARMATLAS_WORKERS, "
        "SWARMATLAS_DASK_SCHEDULER, SWARMATLAS_RESNET_WEIGHTS.",
    )
    p.add_argument("--host", default=None, help="interface to bind (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=None, help="TCP port (default 8000)")
    p.add_argument(
        "--data-dir",
        type=Path,
        default=None,
        help="folder for the database and renders (default ./data)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="simulation worker processes (default 2; 0 = in-process)",
    )
    p.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="send searches running ahead to a Dask cluster: tcp://HOST:PORT or local:N "
        "(SWARMATLAS_DASK_SCHEDULER; renders and interactive simulations stay in the local "
        "workers; needs the dask extra)",
    )
    p.add_argument(
        "--resnet-weights",
        type=Path,
        default=None,
        metavar="PATH",
        help="torchvision ResNet18 state-dict file for the resnet representations "
        "(SWARMATLAS_RESNET_WEIGHTS)",
    )
    p.add_argument(
        "--log-level", default="info", choices=["critical", "error", "warning", "info", "debug"]
    )
    p.set_defaults(func=run_serve)
    return p


def _dask_installed() -> bool:
    import importlib.util

    return all(importlib.util.find_spec(m) is not None for m in ("dask", "distributed"))


def run_serve(args: argparse.Namespace) -> int:
    import uvicorn
    from pydantic import ValidationError

    from swarmatlas.api.app import create_app
    from swarmatlas.config import Settings

    overrides = {
        k: v
        for k, v in {
            "host": args.host,
            "port": args.port,
            "data_dir": args.data_dir,
            "workers": args.workers,
            "dask_scheduler": args.scheduler,
            "resnet_weights": args.resnet_weights,
        }.items()
        if v is not None
    }
    try:
        settings = Settings(**overrides)
    except ValidationError as exc:
        for err in exc.errors():
            print(f"swarmatlas serve: {'.'.join(map(str, err['loc']))}: {err['msg']}")
        return 2
    if settings.resnet_weights is not None and not settings.resnet_weights.is_file():
        print(f"swarmatlas serve: resnet_weights: no file at {settings.resnet_weights}")
        return 2
    if settings.dask_scheduler is not None and not _dask_installed():
        print(
            "swarmatlas serve: dask_scheduler: the dask extra is not installed: "
            'pip install "swarmatlas[dask]"'
        )
        return 2
    app = create_app(settings)
    uvicorn.run(app, host=settings.host, port=settings.port, log_level=args.log_level)
    return 0
