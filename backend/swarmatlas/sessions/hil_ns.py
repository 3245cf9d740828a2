"""HIL-NS: novelty search running ahead of the person, the top-3 of each generation shown.

State: ``{"shown": g}`` (the generation the person looks at). Each finished generation is a
``generation`` record (number g) holding the full population (genomes, seeds, behaviour
vectors, novelty) and its top tiles; the search is rebuilt exactly from those records on start
(:func:`~swarmatlas.search.base.replay`), so it continues from the last finished generation.

The search runs at most ``hil_ns_lookahead`` generations ahead of the person, one background
turn (:mod:`swarmatlas.sessions.slots`) per generation. A generation the person is waiting for
(the shown one is not computed yet) is urgent: it skips the queue of turns and its simulations
run at ``Priority.SOON``, before every search running ahead (but after single simulations and
renders someone is waiting for, which are short).
"""

from __future__ import annotations

import asyncio
import functools
from typing import Any

import numpy as np

from swarmatlas.errors import ConflictError
from swarmatlas.search.base import StoredGeneration, replay
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.sessions.archive import ArchiveBuffer, payload_entries
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.learned import Space, choose, current_space, learning_state
from swarmatlas.sessions.mode_options import AutomatedOptions, HilNsOptions, stored_options
from swarmatlas.sessions.tiles import stored_tiles, tile_jobs
from swarmatlas.sessions.vocabulary import GenerationReadyEvent, Learning, Mode, Phase, Progress


def novelty_config(options: HilNsOptions | dict[str, Any]) -> NoveltyConfig:
    """The search settings of a HIL-NS session's options (a dict is read as stored params are,
    :func:`~swarmatlas.sessions.mode_options.stored_options`)."""
    if not isinstance(options, HilNsOptions):
        parsed = stored_options(Mode.HIL_NS, options)
        assert isinstance(parsed, HilNsOptions)
        options = parsed
    return search_config(options, generations=options.generations, top=options.top)


def search_config(
    options: HilNsOptions | AutomatedOptions, *, generations: int, top: int
) -> NoveltyConfig:
    """The novelty search of a session's options (unset novelty k = the paper's default)."""
    kw: dict[str, Any] = {
        "population": options.population,
        "generations": generations,
        "representation": options.representation,
        "n_agents": options.n_agents,
        "steps": options.steps,
        "top": min(top, options.population),
    }
    if options.novelty_k is not None:
        kw["k"] = options.novelty_k
    model = options.capability
    if not model.is_paper:  # the paper's config keeps its fields (and its archive's bytes)
        kw["model"] = model
    return NoveltyConfig(**kw)


class HilNsSession(BaseSession):
    mode = Mode.HIL_NS
    record_kinds = ("generation",)
    shown_kind = "generation"

    options: HilNsOptions

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.finished = self.records("generation")  # one per finished generation, in order
        self.config = novelty_config(self.options)
        self.search: NoveltySearch | None = None  # built by start()
        self._wake = asyncio.Event()
        self._done = 0  # finished generations
        self._archive = ArchiveBuffer()
        self._archive_lock = asyncio.Lock()
        self.learn = self.options.learn_from_labels
        self.show = self.options.show
        self._space = Space()  # the space of the last finished generation
        self._hidden = 0  # behaviours hidden for looking "Random", all generations
        self._seen: list[np.ndarray] = []  # the shown tiles' vectors, generation by generation

    @property
    def generations(self) -> int:
        return self.config.generations

    # --- lifecycle -----------------------------------------------------------------------
    async def load(self) -> None:
        self._done = self.finished.count()
        if self._done and (self.learn or self.show != "most-novel"):
            last = self.finished.load(self._done - 1) or {}
            self._space = Space.from_json(last.get("space"))
            self._hidden = int(last.get("hidden_total", 0))

    async def start(self) -> None:
        await super().start()
        search = NoveltySearch(self.config, self.seed)
        payloads = [p for _, p in self.finished.payloads()]
        stored = [stored_generation(p) for p in payloads]
        await asyncio.to_thread(replay, search, stored)  # rescoring is CPU work: off the loop
        self.search, self._done = search, search.generation
        self._seen = [np.asarray(p["vectors"])[p["top"]] for p in payloads]
        if payloads:
            self._space = Space.from_json(payloads[-1].get("space"))
            self._hidden = int(payloads[-1].get("hidden_total", 0))
        if not search.done:
            self.spawn(self._run(search))
        elif self.status != "ready":
            self.persist(status="ready")

    def _lookahead_ok(self) -> bool:
        return self._done <= self.shown_index() + self.services.settings.hil_ns_lookahead

    def _awaited(self, generation: int) -> bool:
        """The person is looking at ``generation`` and it is not computed yet."""
        return generation == self.shown_index()

    async def _run(self, search: NoveltySearch) -> None:
        while not search.done:
            while not self._lookahead_ok():
                self._wake.clear()
                await self._wake.wait()
            genomes, seeds = search.ask()
            g = search.generation
            awaited = functools.partial(self._awaited, g)
            async with self.services.slots.turn(self.id, urgent=awaited):
                self.publish_progress()
                vectors = await self.services.compute.evaluate(
                    genomes,
                    seeds,
                    n_agents=self.n_agents,
                    steps=self.steps,
                    representation=self.config.representation,
                    priority=Priority.SOON if self._awaited(g) else Priority.BACKGROUND,
                    group=self.id,
                    model=self.model,
                )
            space, examples = await current_space(
                self.services.knowledge,
                taxonomy_id=self.taxonomy_id,
                representation=self.config.representation,
                model=self.model,
                seed=self.seed,
                learn=self.learn,
                show=self.show,
            )
            # scoring and the large record write run in a thread: the loop keeps serving
            report = await asyncio.to_thread(search.tell, vectors, embed=space.novelty_embed)
            assert report.novelty is not None
            priority = Priority.SOON if self._awaited(g) else Priority.BACKGROUND
            shown, hidden = choose(
                show=self.show,
                top=self.config.top,
                novelty=report.novelty,
                vectors=vectors,
                space=space,
                seen=np.concatenate(self._seen) if self._seen else np.zeros((0, 0)),
                examples=examples,
            )
            top = [int(i) for i in shown]
            tiles = stored_tiles(genomes[top], seeds[top], report.novelty[top])
            jobs = self.register(tiles)
            await asyncio.gather(
                *(self.services.renders.ensure(job, priority=priority) for job in jobs)
            )
            payload = {
                "genomes": genomes.tolist(),
                "seeds": seeds.tolist(),
                "vectors": np.asarray(vectors).tolist(),
                "novelty": report.novelty.tolist(),
                "top": top,
                "tiles": tiles,
                "tile_vectors": np.asarray(vectors)[top].tolist(),
            }
            if self.learn or self.show != "most-novel":
                payload["space"] = space.to_json()
                payload["hidden"] = hidden
                payload["hidden_total"] = self._hidden + hidden
            await asyncio.to_thread(self.finished.save, g, payload)
            self._seen.append(np.asarray(vectors)[top])
            self._space, self._hidden = space, self._hidden + hidden
            self._done = g + 1
            self.state["generations_done"] = self._done
            self.persist(status="running" if not search.done else "ready")
            ready = self.tiles(tiles, np.asarray(vectors)[top])
            self.publish(GenerationReadyEvent(session_id=self.id, generation=g, tiles=ready))
            self.publish_progress()

    # --- the view --------------------------------------------------------------------------
    def _phase(self) -> Phase:
        if self.status == "failed":
            return "failed"
        if self._done >= self.generations:
            return "done"
        if not self.started:
            return "ready"
        if self.services.slots.position(self.id) is not None:
            return "queued"
        return "simulating" if self._lookahead_ok() else "waiting"

    def progress(self) -> Progress:
        phase = self._phase()
        return Progress(
            generations_done=self._done,
            generations_total=self.generations,
            simulations_done=self._done * self.config.population,
            phase=phase,
            queue_position=self.services.slots.position(self.id) if phase == "queued" else None,
        )

    def can_back(self) -> bool:
        return self.shown_index() > 0

    def tile_vectors(self, index: int) -> np.ndarray | None:
        cached = super().tile_vectors(index)
        if cached is None:  # a record written before tile vectors were kept
            payload = self.finished.load(index)
            if payload is None:
                return None
            cached = np.asarray(payload["vectors"], dtype=np.float64)[payload["top"]]
            self._vectors[index] = cached
        return cached

    def learning(self) -> Learning | None:
        return learning_state(self._space, self._hidden) if self.learn else None

    def metric_space(self) -> Space | None:
        return self._space if self._space.metric is not None else None

    def _extend_archive(self) -> None:
        """Add the generations finished since the last call (runs in a thread)."""
        buf = self._archive
        for index, payload in self.finished.payloads(since=buf.records):
            if index != buf.records:  # generations finish in order; no gaps
                break
            top = [int(i) for i in payload["top"]]
            entries = payload_entries(payload, generation=index)
            jobs = tile_jobs(
                self.services.renders,
                payload["tiles"],
                n_agents=self.n_agents,
                steps=self.steps,
                model=self.model,
            )
            for i, job in zip(top, jobs, strict=True):
                entries[i]["gif_url"] = self.services.renders.links(job.key).gif_url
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

    # --- actions ---------------------------------------------------------------------------
    async def next(self) -> None:
        shown = self.shown_index()
        if shown + 1 >= self.generations:
            raise ConflictError(
                f"generation {shown} is the last of {self.generations}; there is no next"
            )
        self.state["shown"] = shown + 1
        self.persist()
        self.log("advanced", generation=shown, detail={"action": "next", "to": shown + 1})
        self._wake.set()
        if self._done <= shown + 1:  # the person now waits for it: it goes first
            self.services.compute.promote(self.id, Priority.SOON)
            self.services.slots.nudge()

    async def back(self) -> None:
        shown = self.shown_index()
        if shown == 0:
            raise ConflictError("the first generation is shown; there is nothing to go back to")
        self.state["shown"] = shown - 1
        self.persist()
        self.log("back", generation=shown, detail={"to": shown - 1})


def stored_generation(payload: dict[str, Any]) -> StoredGeneration:
    """A record as the search replays it, in the space it was scored in."""
    stored = StoredGeneration.from_json(payload)
    embed = Space.from_json(payload.get("space")).novelty_embed
    if embed is None:
        return stored
    return StoredGeneration(stored.genomes, stored.seeds, stored.vectors, stored.novelty, embed)
