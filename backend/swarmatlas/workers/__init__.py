"""Stateless workers: pure tasks (simulate + represent, render) and the pools that run them."""

from swarmatlas.workers.pool import EvaluationPool, SerialPool, WorkerError, WorkerPool

__all__ = ["EvaluationPool", "SerialPool", "WorkerError", "WorkerPool"]
