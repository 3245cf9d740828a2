"""HIL-NS: novelty search running ahead of the person, the top-3 of each generation shown.

State: ``{"shown": g}`` (the generation the person looks at). Each finished generation is a
``generation_record`` holding the full population (genomes, seeds, behaviour vectors, novelty)
and its top tiles; the search is rebuilt exactly from those records on restart (ask/tell is
deterministic in (config, seed, vectors)), so it continues from the last finished generation.
"""

from __future__ import annotations

import asyncio
from typing import Any

import numpy as np

from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.sessions.archive import ArchiveBuffer, payload_entries
from swarmatlas.sessions.base import BaseSession, tile_dicts
from swarmatlas.sessions.errors import SessionError
from swarmatlas.sessions.renders import render_urls


def novelty_config(params: dict[str, Any]) -> NoveltyConfig:
    """The search settings of a session's params (unset novelty k = the paper's default)."""
    kw: dict[str, Any] = {
        "population": params["population"],
        "generations": params["generations"],
        "representation": params["representation"],
        "n_agents": params["n_agents"],
        "steps": params["steps"],
        "top": min(params.get("top", 3), params["population"]),
    }
    if params.get("novelty_k") is not None:
        kw["k"] = params["novelty_k"]
    return NoveltyConfig(**kw)


class HilNsSession(BaseSession):
    mode = "hil-ns"

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.config = novelty_config(self.params)
        self.search = NoveltySearch(self.config, self.seed)
        self._wake = asyncio.Event()
        self._done = 0
        self._archive = ArchiveBuffer()
        self._archive_lock = asyncio.Lock()

    @property
    def generations(self) -> int:
        return self.config.generations

    async def start(self) -> None:
        records = self.load_generations()
        for rec in records:  # replay: tell the saved vectors, no simulation
            genomes, seeds = self.search.ask()
            if not (
                np.array_equal(genomes, np.asarray(rec["genomes"]))
                and np.array_equal(seeds, np.asarray(rec["seeds"]))
            ):
                raise SessionError(f"session {self.id}: stored generation does not replay")
            self.search.tell(np.asarray(rec["vectors"], dtype=np.float64))
        self._done = len(records)
        if not self.search.done:
            self.spawn(self._run())
        elif self.status == "running":
            self.persist(status="ready")

    def _lookahead_ok(self) -> bool:
        return self.search.generation <= self.shown_index() + self.ctx.settings.hil_ns_lookahead

    async def _run(self) -> None:
        while not self.search.done:
            while not self._lookahead_ok():
                self._wake.clear()
                await self._wake.wait()
            genomes, seeds = self.search.ask()
            g = self.search.generation
            self.publish("progress", **self.progress(phase="simulating"))
            vectors = await self.ctx.compute.evaluate(
                genomes,
                seeds,
                n_agents=self.n_agents,
                steps=self.steps,
                representation=self.config.representation,
            )
            # scoring and the large record write run in a thread: the loop keeps serving
            report = await asyncio.to_thread(self.search.tell, vectors)
            top = [int(i) for i in report.top]
            tiles = tile_dicts(genomes[top], seeds[top], [float(report.novelty[i]) for i in top])
            jobs = self.render_jobs(tiles)
            await asyncio.gather(*(self.ctx.renders.ensure(job) for job in jobs))
            payload = {
                "genomes": genomes.tolist(),
                "seeds": seeds.tolist(),
                "vectors": np.asarray(vectors).tolist(),
                "novelty": report.novelty.tolist(),
                "top": top,
                "tiles": tiles,
            }
            await asyncio.to_thread(self.save_generation, g, payload)
            self._done = g + 1
            self.state["generations_done"] = self._done
            self.persist(status="running" if not self.search.done else "ready")
            self.publish("generation-ready", generation=g, tiles=self.public_tiles(tiles))
            self.publish("progress", **self.progress())

    def progress(self, phase: str | None = None) -> dict[str, Any]:
        if phase is None:
            phase = (
                "done"
                if self.search.done
                else ("waiting" if not self._lookahead_ok() else "simulating")
            )
        return {
            "generations_done": self._done,
            "generations_total": self.generations,
            "simulations_done": self._done * self.config.population,
            "phase": phase,
        }

    def can_back(self) -> bool:
        return self.shown_index() > 0

    def _extend_archive(self) -> None:
        """Add the generations finished since the last call (runs in a thread)."""
        buf = self._archive
        new: list[tuple[list[dict[str, Any]], list[int], list[dict[str, Any]]]] = []
        for index, payload in self.load_payloads(since=buf.records):
            if index != buf.records + len(new):  # generations finish in order; no gaps
                break
            top = [int(i) for i in payload["top"]]
            new.append((payload_entries(payload, generation=index), top, payload["tiles"]))
        jobs = iter(self.render_jobs([t for _, _, tiles in new for t in tiles]))  # one commit
        for entries, top, _ in new:
            for i in top:
                entries[i]["gif_url"] = render_urls(next(jobs).key)["gif_url"]
            buf.add(entries, shown=top)

    async def archive(self, max_entries: int | None = None) -> dict[str, Any]:
        """Every evaluated genome of the finished generations, novelty as scored in its own."""
        async with self._archive_lock:
            await asyncio.to_thread(self._extend_archive)
        return {
            "representation": self.config.representation,
            "total": len(self._archive.entries),
            "entries": self._archive.view(max_entries),
        }

    async def next(self) -> None:
        shown = self.shown_index()
        if shown + 1 >= self.generations:
            raise SessionError(
                f"generation {shown} is the last of {self.generations}; there is no next",
                status_code=409,
            )
        self.state["shown"] = shown + 1
        self.persist()
        self.log("advanced", generation=shown, detail={"action": "next", "to": shown + 1})
        self._wake.set()

    async def back(self) -> None:
        shown = self.shown_index()
        if shown == 0:
            raise SessionError(
                "the first generation is shown; there is nothing to go back to", status_code=409
            )
        self.state["shown"] = shown - 1
        self.persist()
        self.log("back", generation=shown, detail={"to": shown - 1})
