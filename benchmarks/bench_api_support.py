"""Start a real ``swarmatlas serve`` process for the API benchmarks (free port, temp data).

The process handling is the test suite's (``tests/e2e_server/support.Server``); the benchmarks
keep the default render settings (300 px GIFs, a frame every 10 ticks) instead of the tests'
small ones.
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.e2e_server.support import Server  # noqa: E402

DEFAULT_RENDERS = {"SWARMATLAS_RENDER_SIZE": "300", "SWARMATLAS_RENDER_FRAME_EVERY": "10"}


def BenchServer(data_dir: Path, workers: int, env: dict[str, str] | None = None) -> Server:  # noqa: N802
    """A started server with ``workers`` pool processes; ``.url``, ``.ws_url``, ``.stop()``."""
    return Server(data_dir, workers=workers, env={**DEFAULT_RENDERS, **(env or {})}).start()


def summary(name: str, values: list[float]) -> str:
    v = sorted(values)
    q = statistics.quantiles(v, n=10) if len(v) > 1 else [v[0]] * 9
    return (
        f"{name}: n={len(v)} p50={statistics.median(v):.3f}s p90={q[8]:.3f}s "
        f"min={v[0]:.3f}s max={v[-1]:.3f}s"
    )
