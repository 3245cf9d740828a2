"""Stateless workers: pure tasks (simulate + represent, render) and the pools that run them."""

from swarmatlas.workers.pool import (
    EvaluationPool,
    Priority,
    SerialPool,
    ThreadedPool,
    WorkerError,
    WorkerPool,
)

__all__ = ["EvaluationPool", "Priority", "SerialPool", "ThreadedPool", "WorkerError", "WorkerPool"]
