"""The link to a Dask cluster: the optional import, the client, its workers' set-up, reconnection.

Only imported when a Dask scheduler is asked for; without the ``dask`` extra it raises
:class:`DaskMissingError` naming the extra. :class:`DaskLink` owns the ``distributed.Client``
(and, for ``local:N``, the ``LocalCluster``): it registers :class:`WarmWorkers` on every worker
that joins, counts workers that died, keeps the cluster's thread count fresh and, after the
scheduler went away, connects again in the background, so nothing blocks a caller's thread.
"""

from __future__ import annotations

import contextlib
import logging
import os
import threading
from typing import Any

from swarmatlas.config import check_scheduler
from swarmatlas.workers import tasks
from swarmatlas.workers.scheduler import WorkerError

EXTRA_HINT = 'install the dask extra: pip install "swarmatlas[dask]"'


class DaskMissingError(WorkerError, ImportError):
    """``dask``/``distributed`` are not installed (they are the optional ``dask`` extra)."""


try:
    import dask
    import distributed
    from distributed.client import FutureCancelledError
    from distributed.comm.core import CommClosedError
    from distributed.scheduler import KilledWorker
except ImportError as _exc:
    raise DaskMissingError(
        f"a Dask scheduler was asked for, but {_exc.name or 'distributed'} is not installed: "
        f"{EXTRA_HINT}"
    ) from None


__all__ = [
    "CommClosedError",
    "DaskLink",
    "DaskMissingError",
    "FutureCancelledError",
    "KilledWorker",
    "SchedulerError",
    "WarmWorkers",
    "local_cluster",
    "worker_identity",
]


class SchedulerError(WorkerError):
    """The Dask scheduler cannot be reached, went away, or has no workers."""


REFRESH_SECONDS = 2.0  # between looks at the cluster (thread count, reconnection)


def worker_identity() -> dict[str, Any]:
    """What a worker reports to :meth:`DaskPool.warm`: its process id and SwarmAtlas version."""
    from swarmatlas import __version__

    return {"pid": os.getpid(), "version": __version__}


class WarmWorkers(distributed.WorkerPlugin):
    """Set-up of every worker that joins, now or later (a restarted one too): one numba
    thread, the kernels loaded. (The weights files travel with each task, as a value.)"""

    def setup(self, worker: Any) -> None:
        tasks.init_worker()


def local_cluster(n_workers: int) -> Any:
    """A ``LocalCluster`` of ``n_workers`` single-threaded worker processes on 127.0.0.1.

    Its scheduler hands each worker one task at a time (``worker-saturation`` 1.0, Dask's
    default is 1.1, i.e. two for a one-thread worker), so what runs next is decided by the
    scheduler's priority queue, as late as possible.
    """
    with dask.config.set({"distributed.scheduler.worker-saturation": 1.0}):
        return distributed.LocalCluster(
            n_workers=n_workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            # no dashboard, and the scheduler's small HTTP server (health, metrics) on any free
            # port instead of 8787, which another cluster may hold
            scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
            silence_logs=logging.ERROR,
        )


class DaskLink:
    """A client of the scheduler ``scheduler`` (``tcp://HOST:PORT`` or ``local:N``).

    Args:
        connect_timeout: seconds to reach the scheduler (and to win it back after a loss,
            which the client tries by itself first).
    """

    def __init__(self, scheduler: str, *, connect_timeout: float) -> None:
        self.scheduler = check_scheduler(scheduler)
        self.restarts = 0  # workers that left the cluster without being asked to
        self.threads = 1
        self.closed = False
        self._timeout = connect_timeout
        self._scheduler_id: str | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._cluster: Any = None
        if self.scheduler.startswith("local:"):
            self._cluster = local_cluster(int(self.scheduler.removeprefix("local:")))
            self.address = str(self._cluster.scheduler_address)
        else:
            self.address = self.scheduler
        try:
            self._client = self._connect(connect_timeout)
        except BaseException:
            self._close_cluster()
            raise
        self._watch = threading.Thread(target=self._watch_loop, name="swarmatlas-dask", daemon=True)
        self._watch.start()

    def _connect(self, timeout: float) -> Any:
        try:
            client = distributed.Client(self.address, timeout=timeout, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise SchedulerError(
                f"cannot reach the Dask scheduler at {self.address}: {exc} "
                "(start one with `dask scheduler`, or use --scheduler local:N)"
            ) from None
        try:
            self._setup(client)
        except BaseException:
            client.close()
            raise
        return client

    def _setup(self, client: Any) -> None:
        """Plugins and topics live on the scheduler: set up again whenever it is a new one."""
        client.register_plugin(WarmWorkers(), name="swarmatlas-warm")
        client.subscribe_topic("all", self._on_event)
        info = client.scheduler_info(n_workers=0)
        self._scheduler_id = info.get("id")
        self.threads = max(1, int(info.get("total_threads", 1)))

    def _on_event(self, event: tuple[float, Any]) -> None:
        msg = event[1]
        lost = isinstance(msg, dict) and msg.get("action") == "remove-worker"
        if lost and not msg.get("expected", False):
            self.restarts += 1

    def _watch_loop(self) -> None:
        while not self._stop.wait(REFRESH_SECONDS):
            client = self._client
            try:
                if client.status == "running":
                    info = client.scheduler_info(n_workers=0)
                    if info.get("id") != self._scheduler_id:  # reconnected to a new scheduler
                        self._setup(client)
                    self.threads = max(1, int(info.get("total_threads", 1)))
                elif client.status == "closed" and self._cluster is None:
                    fresh = self._connect(min(self._timeout, 5.0))  # the client gave up
                    with self._lock:
                        self._client, closed = fresh, self.closed
                    if closed:
                        fresh.close()
            except Exception:  # noqa: BLE001 - not there yet: the next round tries again
                continue

    def client(self) -> Any:
        """The connected client; :class:`SchedulerError` at once when it is not connected."""
        with self._lock:
            if self.closed:
                raise WorkerError("the worker pool is closed")
            client = self._client
        if client.status != "running":
            raise SchedulerError(
                f"not connected to the Dask scheduler at {self.address} ({client.status}); "
                "this process connects again by itself when the scheduler is back"
            )
        return client

    def lost_error(self) -> WorkerError:
        """What a job that lost its tasks with the scheduler fails with."""
        if self.closed:
            return WorkerError("the worker pool is closed")
        return SchedulerError(
            f"lost the connection to the Dask scheduler at {self.address}: the work in flight "
            "is gone, what finished before is kept; run it again when the scheduler is back"
        )

    def close(self) -> None:
        with self._lock:
            self.closed = True
            client = self._client
        self._stop.set()
        with contextlib.suppress(Exception):
            # else the scheduler tells this (closing) client that it left, and logs a failure
            client.unsubscribe_topic("all")
        with contextlib.suppress(Exception):
            client.close()
        self._close_cluster()
        self._watch.join(timeout=REFRESH_SECONDS + 6.0)

    def _close_cluster(self) -> None:
        if self._cluster is not None:
            with contextlib.suppress(Exception):
                self._cluster.close()
