"""``swarmatlas serve``: run the web server with uvicorn.

Options override the ``SWARMATLAS_*`` environment variables, which override the defaults.
Listening on an address outside the loopback range needs an admin token (anyone who can reach
the address could otherwise read and delete everything); the one opt-out,
``SWARMATLAS_PUBLISHED_ON_LOOPBACK=1``, is for a container whose port is published on
127.0.0.1 only (``docker-compose.yml`` sets it).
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
        "--admin-token-file",
        type=Path,
        default=None,
        metavar="PATH",
        help="a file (readable by its owner only) holding the admin token; or set "
        "SWARMATLAS_ADMIN_TOKEN. With a token every route but a participant's own needs it",
    )
    p.add_argument(
        "--allowed-hosts",
        default=None,
        metavar="A,B",
        help="host names the server answers to besides loopback, the bound address and the "
        "public URL's (SWARMATLAS_ALLOWED_HOSTS)",
    )
    p.add_argument(
        "--public-url",
        default=None,
        metavar="URL",
        help="the address participants open, e.g. http://lab-pc.local:8000; their links start "
        "with it (SWARMATLAS_PUBLIC_URL)",
    )
    p.add_argument(
        "--log-level", default="info", choices=["critical", "error", "warning", "info", "debug"]
    )
    p.set_defaults(func=run_serve)
    return p


def _dask_installed() -> bool:
    import importlib.util

    return all(importlib.util.find_spec(m) is not None for m in ("dask", "distributed"))


#: WebSocket messages from a browser are ignored (the sockets push events); keep them small.
WS_MAX_BYTES = 64 * 1024
#: Seconds an idle keep-alive connection stays open. Longer than clients keep theirs (httpx
#: and most libraries: 5 s), so a client never sends a request on a connection the server is
#: closing just then (a "connection reset" under load; uvicorn's default is 5 s too).
KEEP_ALIVE_S = 75

NEEDS_TOKEN = (
    "swarmatlas serve: refusing to listen on {host} without an admin token: anyone who can "
    "reach that address could read and delete everything. Set SWARMATLAS_ADMIN_TOKEN or pass "
    "--admin-token-file PATH (owner-only), or listen on 127.0.0.1. (Inside a container whose "
    "port is published on 127.0.0.1 only, SWARMATLAS_PUBLISHED_ON_LOOPBACK=1 says so.)"
)


def run_serve(args: argparse.Namespace) -> int:
    import uvicorn
    from pydantic import ValidationError

    from swarmatlas.api.app import create_app
    from swarmatlas.config import AdminTokenError, Settings, is_loopback

    overrides = {
        k: v
        for k, v in {
            "host": args.host,
            "port": args.port,
            "data_dir": args.data_dir,
            "workers": args.workers,
            "dask_scheduler": args.scheduler,
            "resnet_weights": args.resnet_weights,
            "admin_token_file": args.admin_token_file,
            "allowed_hosts": args.allowed_hosts,
            "public_url": args.public_url,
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
    try:
        secret = settings.admin_secret()
    except AdminTokenError as exc:
        print(f"swarmatlas serve: {exc}")
        return 2
    if secret is None and not is_loopback(settings.host) and not settings.published_on_loopback:
        print(NEEDS_TOKEN.format(host=settings.host))
        return 2
    mode = "admin token configured" if secret else "single-user mode (no token)"
    hosts = settings.served_hosts()
    served = "any" if hosts is None else ", ".join(sorted(hosts))
    print(f"swarmatlas serve: {mode}; answering for hosts: {served}", flush=True)
    app = create_app(settings)
    uvicorn.run(
        app,
        host=settings.host,
        port=settings.port,
        log_level=args.log_level,
        ws_max_size=WS_MAX_BYTES,
        timeout_keep_alive=KEEP_ALIVE_S,
    )
    return 0
