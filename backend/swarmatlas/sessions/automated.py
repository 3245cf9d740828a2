"""Automated discovery: a novelty or random archive, clustered, its k representatives labelled.

Records: one ``generation_record`` per finished archive block (genomes, seeds, vectors and, for
a novelty archive, each member's novelty), so a restart resumes the archive where it stopped;
when it is complete the clustering runs (off the event loop) and the representatives become the
session's only "generation" (index 0, which also keeps every archive member's cluster label),
kept in ``state["representatives"]``. The discovery count is the number of distinct labels given to
them, the paper's Table I figure.
"""

from __future__ import annotations

import asyncio
from typing import Any

import numpy as np

from swarmatlas.clustering import cluster, taxonomy
from swarmatlas.search.novelty import GenerationReport, NoveltySearch
from swarmatlas.search.random_archive import RandomSearch
from swarmatlas.sessions.archive import ArchiveBuffer, payload_entries
from swarmatlas.sessions.base import BaseSession, tile_dicts
from swarmatlas.sessions.hil_ns import novelty_config
from swarmatlas.sessions.renders import render_urls


class AutomatedSession(BaseSession):
    mode = "automated"

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.search: NoveltySearch | RandomSearch
        if self.params["source"] == "novelty":
            p = dict(self.params)
            p["generations"] = -(-int(p["samples"]) // int(p["population"]))
            p["top"] = 1
            self.search = NoveltySearch(novelty_config(p), self.seed)
        else:
            self.search = RandomSearch(self.seed, int(self.params["samples"]))
        self._blocks = 0
        self._archive = ArchiveBuffer()
        self._archive_lock = asyncio.Lock()
        self._labels: list[int] | None = None

    @property
    def total_blocks(self) -> int:
        if isinstance(self.search, NoveltySearch):
            return self.search.config.generations
        return self.search.generations

    async def start(self) -> None:
        if "representatives" in self.state:
            self._blocks = self.total_blocks
            self._queue_renders()
            return
        for rec in self.load_generations():
            if "vectors" not in rec:  # the representatives' page
                continue
            self.search.ask()
            self.search.tell(np.asarray(rec["vectors"], dtype=np.float64))
            self._blocks += 1
        self.spawn(self._run())

    async def _run(self) -> None:
        while not self.search.done:
            genomes, seeds = self.search.ask()
            block = self._blocks
            vectors = await self.ctx.compute.evaluate(
                genomes,
                seeds,
                n_agents=self.n_agents,
                steps=self.steps,
                representation=self.params["representation"],
            )
            told = self.search.tell(vectors)
            payload = {  # index 0 is the representatives' page
                "genomes": genomes.tolist(),
                "seeds": seeds.tolist(),
                "vectors": np.asarray(vectors).tolist(),
            }
            if isinstance(told, GenerationReport):
                payload["novelty"] = told.novelty.tolist()
            self.save_generation(block + 1, payload)
            self._blocks = block + 1
            self.publish("progress", **self.progress())
        self.publish("progress", **self.progress(phase="clustering"))
        archive = self.search.archive
        clustering, members = await asyncio.to_thread(
            taxonomy, archive, self.params["clustering"], k=int(self.params["k"]), seed=self.seed
        )
        tiles = tile_dicts(
            np.stack([m.entry.genome for m in members]),
            [m.entry.seed for m in members],
            [float(m.representative.size) for m in members],
        )
        jobs = self.render_jobs(tiles)
        await asyncio.gather(*(self.ctx.renders.ensure(job) for job in jobs))
        self.save_generation(
            0,
            {
                "tiles": tiles,
                "archive_index": [m.representative.index for m in members],
                "labels": clustering.labels.tolist(),
            },
        )
        self.state["representatives"] = tiles
        self.state["shown"] = 0
        self.persist(status="ready")
        self.publish("generation-ready", generation=0, tiles=self.public_tiles(tiles))
        self.publish("progress", **self.progress())

    def _queue_renders(self) -> None:
        for job in self.render_jobs(self.state["representatives"]):
            self.ctx.renders.ensure_soon(job)

    def current_tiles(self) -> list[dict[str, Any]] | None:
        reps = self.state.get("representatives")
        return None if reps is None else list(reps)

    def progress(self, phase: str | None = None) -> dict[str, Any]:
        if phase is None:
            phase = "done" if "representatives" in self.state else "simulating"
        return {
            "generations_done": self._blocks,
            "generations_total": self.total_blocks,
            "simulations_done": len(self.search.archive),
            "phase": phase,
        }

    # --- the behaviour map ---------------------------------------------------------------
    def _extend_archive(self) -> None:
        """Add the blocks finished since the last call; label them once clustered (a thread)."""
        buf = self._archive
        for index, payload in self.load_payloads(since=buf.records + 1):
            if index != buf.records + 1:
                break
            buf.add(payload_entries(payload, generation=index - 1))
        if "representatives" not in self.state or self._labels is not None:
            return
        reps = self.load_generation(0) or {}
        labels = reps.get("labels")
        if labels is None:  # clustered before labels were kept: the clustering is repeatable
            result = cluster(
                np.asarray([e["vector"] for e in buf.entries], dtype=np.float64),
                self.params["clustering"],
                k=int(self.params["k"]),
                seed=self.seed,
            )
            labels = result.labels.tolist()
            self.save_generation(0, {**reps, "labels": labels})
        tiles = self.state["representatives"]
        shown = [int(i) for i in reps.get("archive_index", [])]
        for i, job in zip(shown, self.render_jobs(tiles), strict=True):
            buf.entries[i]["gif_url"] = render_urls(job.key)["gif_url"]
        buf.keep = shown
        self._labels = [int(c) for c in labels]

    async def archive(self, max_entries: int | None = None) -> dict[str, Any]:
        """The archive (so far); once clustered every entry has its cluster."""
        async with self._archive_lock:
            await asyncio.to_thread(self._extend_archive)
        return {
            "representation": self.params["representation"],
            "total": len(self._archive.entries),
            "entries": self._archive.view(max_entries, clusters=self._labels),
        }
