"""Helpers shared by the CLI commands: clean one-line errors and argument parsing."""

from __future__ import annotations

import argparse
import sys
from typing import Any


def make_pool(workers: int, n_agents: int, steps: int) -> Any:
    """A warmed pool of ``workers`` processes, or the in-process pool for 0 (``--workers``)."""
    from swarmatlas.workers.pool import SerialPool, WorkerPool

    if workers < 0:
        raise ValueError(f"--workers must be >= 0 (0 = in-process), got {workers}")
    if workers == 0:
        return SerialPool(n_agents=n_agents, steps=steps)
    pool = WorkerPool(workers, n_agents=n_agents, steps=steps)
    pool.warm()
    return pool


def fail(message: str) -> int:
    print(f"swarmatlas: error: {message}", file=sys.stderr)
    return 2


def parse_seeds(text: str) -> list[int]:
    """``"0"`` or ``"0,1,2"`` or a range ``"0-9"`` -> list of ints."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                lo, hi = part.split("-", 1)
                seeds.extend(range(int(lo), int(hi) + 1))
            else:
                seeds.append(int(part))
        except ValueError:
            raise argparse.ArgumentTypeError(
                "--seed takes non-negative integers separated by commas (e.g. 0,1,2) "
                f"or a range such as 0-9, got {text!r}"
            ) from None
    if not seeds:
        raise argparse.ArgumentTypeError("--seed needs at least one integer")
    return seeds


def positive_int(name: str, lo: int, hi: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{name} must be in [{lo}, {hi}], got {value}")
        return value

    return parse
