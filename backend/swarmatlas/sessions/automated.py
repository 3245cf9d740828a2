"""Automated discovery: a novelty or random archive, clustered, its k representatives labelled.

Records of two kinds, each numbered on its own: a ``block`` record per finished archive block
(number b: genomes, seeds, vectors and, for a novelty archive, each member's novelty), so a
restart resumes the archive where it stopped (:func:`~swarmatlas.search.base.replay`); when it is
complete the clustering runs (off the event loop) and its representatives become the
``representatives`` page 0 (which also keeps every archive member's cluster label), shown and
kept in ``state["representatives"]``; each re-cluster adds a page, one past the highest (a
session made before the kinds had its first re-cluster page numbered after the blocks: it
keeps that number). The discovery count is the number of distinct labels given to
them, the paper's Table I figure. Building the archive is background work: one turn per block.
"""

from __future__ import annotations

import asyncio
from typing import Any

import numpy as np

from swarmatlas.clustering import cluster, representatives, taxonomy
from swarmatlas.errors import ConflictError
from swarmatlas.search.base import Search, StoredGeneration, replay
from swarmatlas.search.novelty import NoveltySearch
from swarmatlas.search.random_archive import RANDOM_BLOCK, RandomSearch
from swarmatlas.sessions.archive import ArchiveBuffer, payload_entries
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.hil_ns import search_config
from swarmatlas.sessions.learned import Space, current_space, learning_state
from swarmatlas.sessions.mode_options import AutomatedOptions
from swarmatlas.sessions.tiles import stored_tiles, tile_jobs
from swarmatlas.sessions.vocabulary import (
    GenerationReadyEvent,
    Learning,
    Mode,
    Phase,
    Progress,
    StoredTile,
)


class AutomatedSession(BaseSession):
    mode = Mode.AUTOMATED
    record_kinds = ("block", "representatives")
    shown_kind = "representatives"

    options: AutomatedOptions

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.blocks = self.records("block")
        self.pages = self.records("representatives")
        self.search: Search = self._new_search()
        self._blocks = 0
        self._clustering = False
        self._archive = ArchiveBuffer()
        self._archive_lock = asyncio.Lock()
        self._labels: list[int] | None = None
        self._labels_of: int | None = None  # the representatives' page the labels belong to

    def _new_search(self) -> Search:
        opts = self.options
        if opts.source == "novelty":
            generations = -(-opts.samples // opts.population)
            return NoveltySearch(search_config(opts, generations=generations, top=1), self.seed)
        if self.model.is_paper:  # the paper's: the very calls made before models existed
            return RandomSearch(self.seed, opts.samples)
        return RandomSearch(self.seed, opts.samples, model=self.model)

    @property
    def _block_size(self) -> int:
        if self.options.source == "novelty":
            return self.options.population
        return RANDOM_BLOCK

    @property
    def clustered(self) -> bool:
        return "representatives" in self.state

    # --- lifecycle -----------------------------------------------------------------------
    async def load(self) -> None:
        self._blocks = self.search.total if self.clustered else self.blocks.count()

    async def start(self) -> None:
        await super().start()
        if self.clustered:
            self._blocks = self.search.total
            reps = self.state["representatives"]
            for job in self.register(reps):
                self.services.renders.ensure_soon(job)
            if self.tile_vectors(self.shown_index()) is None:  # e.g. clustered by the sweep
                vectors = await self.vectors_of(reps, priority=Priority.SOON)
                if vectors is not None:
                    self._vectors[self.shown_index()] = vectors
            return
        stored = [StoredGeneration.from_json(p) for _, p in self.blocks.payloads()]
        await asyncio.to_thread(replay, self.search, stored)
        self._blocks = self.search.generation
        self.spawn(self._run())

    async def _run(self) -> None:
        search = self.search
        while not search.done:
            genomes, seeds = search.ask()
            block = search.generation
            async with self.services.slots.turn(self.id):
                self.publish_progress()
                vectors = await self.services.compute.evaluate(
                    genomes,
                    seeds,
                    n_agents=self.n_agents,
                    steps=self.steps,
                    representation=self.options.representation,
                    group=self.id,
                    model=self.model,
                )
            report = await asyncio.to_thread(search.tell, vectors)
            payload: dict[str, Any] = {
                "genomes": genomes.tolist(),
                "seeds": seeds.tolist(),
                "vectors": np.asarray(vectors).tolist(),
            }
            if report.novelty is not None:
                payload["novelty"] = report.novelty.tolist()
            await asyncio.to_thread(self.blocks.save, block, payload)
            self._blocks = block + 1
            self.publish_progress()
        await self._cluster()

    async def _cluster(self) -> None:
        self._clustering = True
        self.publish_progress()
        clustering, members = await asyncio.to_thread(
            taxonomy,
            self.search.archive,
            self.options.clustering,
            k=self.options.k,
            seed=self.seed,
        )
        tiles = stored_tiles(
            np.stack([m.entry.genome for m in members]),
            [m.entry.seed for m in members],
            [float(m.representative.size) for m in members],
        )
        jobs = self.register(tiles)
        renders = self.services.renders
        await asyncio.gather(*(renders.ensure(job, priority=Priority.SOON) for job in jobs))
        index = [m.representative.index for m in members]
        self.pages.save(
            0,
            {
                "tiles": tiles,
                "archive_index": index,
                "labels": clustering.labels.tolist(),
                "tile_vectors": self.search.archive.vectors[index].tolist(),
            },
        )
        self.state["representatives"] = tiles
        self.state["shown"] = 0
        self._clustering = False
        self.persist(status="ready")
        ready = self.tiles(tiles, self.tile_vectors(0))
        self.publish(GenerationReadyEvent(session_id=self.id, generation=0, tiles=ready))
        self.publish_progress()

    # --- the view --------------------------------------------------------------------------
    def current_tiles(self) -> list[StoredTile] | None:
        reps = self.state.get("representatives")
        return None if reps is None else list(reps)

    def _phase(self) -> Phase:
        if self.status == "failed":
            return "failed"
        if self.clustered:
            return "done"
        if self._clustering:
            return "clustering"
        if not self.started:
            return "ready"
        return "queued" if self.services.slots.position(self.id) is not None else "simulating"

    def progress(self) -> Progress:
        phase = self._phase()
        return Progress(
            generations_done=self._blocks,
            generations_total=self.search.total,
            simulations_done=min(self._blocks * self._block_size, self.options.samples),
            phase=phase,
            queue_position=self.services.slots.position(self.id) if phase == "queued" else None,
        )

    # --- the behaviour map ---------------------------------------------------------------
    def _extend_archive(self) -> None:
        """Add the blocks finished since the last call; label them once clustered (a thread)."""
        buf = self._archive
        for block, payload in self.blocks.payloads(since=buf.records):
            if block != buf.records:  # blocks finish in order; no gaps
                break
            buf.add(payload_entries(payload, generation=block))
        if not self.clustered or self._labels_of == self.shown_index():
            return
        reps = self.pages.load(self.shown_index()) or {}
        labels = reps.get("labels")
        if labels is None:  # clustered elsewhere (the sweep): the clustering is repeatable
            if not buf.entries:
                return
            result = cluster(
                np.asarray([e["vector"] for e in buf.entries], dtype=np.float64),
                self.options.clustering,
                k=self.options.k,
                seed=self.seed,
            )
            labels = result.labels.tolist()
        tiles = self.state["representatives"]
        shown = [int(i) for i in reps.get("archive_index", [])]
        jobs = tile_jobs(
            self.services.renders, tiles, n_agents=self.n_agents, steps=self.steps, model=self.model
        )
        for i in buf.keep:  # the page shown before a re-cluster: no longer the tiles
            buf.entries[i].pop("gif_url", None)
        for i, job in zip(shown, jobs, strict=True):
            buf.entries[i]["gif_url"] = self.services.renders.links(job.key).gif_url
        buf.keep = shown
        self._labels = [int(c) for c in labels]
        self._labels_of = self.shown_index()

    async def archive(self, max_entries: int | None = None) -> dict[str, Any]:
        """The archive (so far); once clustered every entry has its cluster."""
        async with self._archive_lock:
            await asyncio.to_thread(self._extend_archive)
        return {
            "representation": self.options.representation,
            "total": len(self._archive.entries),
            "entries": self._archive.view(max_entries, clusters=self._labels),
        }

    # --- learning from the labels ----------------------------------------------------------
    def learning(self) -> Learning | None:
        if not self.options.learn_from_labels:
            return None
        page = self.pages.load(self.shown_index()) if self.clustered else None
        return learning_state(Space.from_json((page or {}).get("space")), 0)

    def metric_space(self) -> Space | None:
        if not self.clustered:
            return None
        space = Space.from_json((self.pages.load(self.shown_index()) or {}).get("space"))
        return space if space.metric is not None else None

    async def recluster(self) -> None:
        """Cluster the archive again in the metric learned from the labels given so far; the
        new representatives are shown (the earlier pages stay, with their discoveries)."""
        if not self.options.learn_from_labels:
            raise ConflictError(
                f"session {self.id} was started without learn_from_labels; only such sessions "
                "re-cluster in a learned metric"
            )
        if not self.clustered:
            raise ConflictError(f"session {self.id} has not clustered its archive yet")
        if len(self.search.archive) == 0:
            stored = [StoredGeneration.from_json(p) for _, p in self.blocks.payloads()]
            stored = [g for g in stored if g.genomes.size]
            if not stored:
                raise ConflictError(
                    f"session {self.id} has no archive in the database (it was made by the "
                    "sweep, whose archives are in its results folder)"
                )
            self.search = self._new_search()
            await asyncio.to_thread(replay, self.search, stored[: self.search.total])
        knowledge = self.services.knowledge
        space, _ = await current_space(
            knowledge,
            taxonomy_id=self.taxonomy_id,
            representation=self.representation,
            model=self.model,
            seed=self.seed,
            learn=True,
            show="most-novel",
        )
        if space.metric is None:
            raise ConflictError(
                f"taxonomy {self.taxonomy_id} needs at least 2 labels with 2 discoveries each "
                "before a metric can be learned"
            )
        archive = self.search.archive
        points = space.points(archive.vectors)
        method, k = self.options.clustering, self.options.k
        result = await asyncio.to_thread(cluster, points, method, k=k, seed=self.seed)
        reps = representatives(points, result)
        index = [r.index for r in reps]
        tiles = stored_tiles(
            archive.genomes[index], archive.seeds[index], [float(r.size) for r in reps]
        )
        for job in self.register(tiles):
            self.services.renders.ensure_soon(job)
        done = int(self.state.get("reclusterings", 0))
        page = self.pages.next_number()
        self.pages.save(
            page,
            {
                "tiles": tiles,
                "archive_index": index,
                "labels": result.labels.tolist(),
                "tile_vectors": archive.vectors[index].tolist(),
                "space": space.to_json(),
            },
        )
        previous = self.shown_index()
        self.state.update(representatives=tiles, shown=page, reclusterings=done + 1)
        self.persist()
        self.log("reclustered", generation=previous, detail={"to": page, "metric": "nca"})
        ready = self.tiles(tiles, self.tile_vectors(page))
        self.publish(GenerationReadyEvent(session_id=self.id, generation=page, tiles=ready))
