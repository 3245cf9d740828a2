"""The server's robustness reports: judged by the knowledge's models, run on the app's pool,
stored so a second request or a restart reads them.

Everything runs off the event loop: the grid's conditions are tasks on the app's worker pool
(``submit_task`` at ``Priority.SOON``, grouped by discovery so they share the pool fairly with
other work), database reads and writes in threads. Two requests for the same report while it
runs share one computation.
"""

from __future__ import annotations

import asyncio
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from swarmatlas.defaults import PAPER
from swarmatlas.robustness.conditions import RobustnessRequest
from swarmatlas.robustness.judge import Judge, gallery_gap, make_judge
from swarmatlas.robustness.report import rejudge, report_from_json, summarise
from swarmatlas.robustness.runs import submit_grid
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.knowledge import Run
from swarmatlas.sessions.services import Services
from swarmatlas.store import robustness as rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies


@dataclass(frozen=True)
class Target:
    """The discovery a report is about, read once."""

    id: int
    taxonomy_id: int
    run: dict[str, Any]  # genome, seed, n_agents, steps, label
    representation: str


class RobustnessService:
    """Reports of discoveries (one per app: :func:`robustness_service`)."""

    def __init__(self, services: Services) -> None:
        self.services = services
        self._running: dict[tuple[str, str], asyncio.Task[rows.RobustnessRow]] = {}

    def target(self, discovery_id: int, representation: str | None) -> Target:
        """The discovery (404 if none) and the representation: the asked one, else its
        session's, else the paper's."""
        with self.services.db() as db:
            disc = taxonomies.get_discovery(db, discovery_id=discovery_id)
            rep = representation
            if rep is None and disc.session_id is not None:
                try:
                    params = session_rows.get_session_row(db, session_id=disc.session_id).params
                    rep = params.get("representation") or params.get("space")
                except LookupError:
                    rep = None
        run = {
            "id": disc.id,
            "genome": list(disc.genome),
            "seed": disc.seed,
            "n_agents": disc.n_agents,
            "steps": disc.steps,
            "label": disc.label,
        }
        return Target(discovery_id, disc.taxonomy_id, run, str(rep or PAPER.representation))

    async def report(self, target: Target, request: RobustnessRequest) -> rows.RobustnessRow:
        """The stored report of this grid judged by the taxonomy as it is now; computed (or
        judged again from the stored runs) when there is none."""
        judge, version = await self._judge(target)
        key = rows.robustness_key(target.run, target.representation, request.to_json())
        found = await asyncio.to_thread(self._find, target.id, key)
        for row in found:
            if row.judge_version == version:
                return row
        if found:  # the same runs, another taxonomy: judge them again, simulate nothing
            again = rejudge(report_from_json(found[0].report), judge).to_json()
            return await asyncio.to_thread(self._save, target.id, key, version, again)
        task = self._running.get((key, version))
        if task is None:
            task = asyncio.create_task(self._compute(target, request, judge, key, version))
            self._running[(key, version)] = task
            task.add_done_callback(lambda _: self._running.pop((key, version), None))
        return await asyncio.shield(task)

    async def _judge(self, target: Target) -> tuple[Judge, str]:
        knowledge = self.services.knowledge
        rep = target.representation
        scale, prior = await knowledge.prior(rep)
        examples = await knowledge.refresh(target.taxonomy_id, rep)
        run = target.run
        own = Run(tuple(run["genome"]), run["seed"], run["n_agents"], run["steps"])
        nominal = (await knowledge.vectors([own], rep))[0]
        gap = gallery_gap(scale, prior.vectors, prior.labels)
        judge = make_judge(
            scale=scale,
            vectors=examples.vectors,
            labels=examples.labels,
            nominal=nominal,
            label=run["label"] or None,
            gap=gap,
        )
        return judge, rows.judge_version([rep, list(examples.version)])

    async def _compute(
        self, target: Target, request: RobustnessRequest, judge: Judge, key: str, version: str
    ) -> rows.RobustnessRow:
        t0 = time.perf_counter()
        futures = submit_grid(
            self.services.compute.pool,
            target.run["genome"],
            request,
            steps=target.run["steps"],
            representation=target.representation,
            priority=Priority.SOON,
            group=("robustness", target.id),
        )
        blocks = [await asyncio.wrap_future(f) for f in futures]
        report = summarise(
            judge,
            request,
            np.stack(blocks),
            discovery=target.run,
            representation=target.representation,
            seconds=time.perf_counter() - t0,
        )
        return await asyncio.to_thread(self._save, target.id, key, version, report.to_json())

    def _find(self, discovery_id: int, key: str) -> list[rows.RobustnessRow]:
        with self.services.db() as db:
            return rows.find_robustness(db, discovery_id=discovery_id, key=key)

    def _save(self, discovery_id: int, key: str, version: str, report: dict[str, Any]) -> Any:
        with self.services.db() as db:
            return rows.save_robustness(
                db, discovery_id=discovery_id, key=key, judge_version=version, report=report
            )

    def latest(self, discovery_id: int) -> rows.RobustnessRow | None:
        with self.services.db() as db:
            return rows.latest_robustness(db, discovery_id)
