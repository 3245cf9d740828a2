"""HIL-Rand: the paper's 150 uniform random genomes, shown in pages of 8.

State: ``{"shown": page}``. The sequence is a pure function of the seed, so pages are never
stored as records; the shown page and the next one are registered and rendered ahead whenever
the person moves (and when the session starts).
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from swarmatlas.errors import ConflictError, NotFoundError
from swarmatlas.search.random_archive import hil_rand_sequence
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.mode_options import HilRandOptions
from swarmatlas.sessions.tiles import stored_tiles
from swarmatlas.sessions.vocabulary import GenerationReadyEvent, Mode, Progress, StoredTile


class HilRandSession(BaseSession):
    mode = Mode.HIL_RAND

    options: HilRandOptions

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        extra = {} if self.model.is_paper else {"model": self.model}
        self.genomes, self.seeds = hil_rand_sequence(self.seed, self.options.samples, **extra)
        self.page_size = self.options.page_size
        self.pages = self.options.pages

    def page_tiles(self, page: int) -> list[StoredTile]:
        sl = slice(page * self.page_size, (page + 1) * self.page_size)
        return stored_tiles(self.genomes[sl], self.seeds[sl])

    async def start(self) -> None:
        await super().start()
        if self.status != "ready":
            self.persist(status="ready")
        await self._page_vectors(self.shown_index(), Priority.SOON)
        self._prefetch()

    def _prefetch(self) -> None:
        shown = self.shown_index()
        for page in (shown, shown + 1):
            if page < self.pages:
                for job in self.register(self.page_tiles(page)):
                    self.services.renders.ensure_soon(job)
        if shown + 1 < self.pages:  # the next page's suggestions, ahead of the person
            self.spawn(self._page_vectors(shown + 1, Priority.SOON))  # never raises

    async def _page_vectors(self, page: int, priority: Priority) -> None:
        if page not in self._vectors:
            vectors = await self.vectors_of(self.page_tiles(page), priority=priority)
            if vectors is not None:
                self._vectors[page] = vectors

    def tile_vectors(self, index: int) -> np.ndarray | None:
        return self._vectors.get(index)  # pages are not records: kept here once computed

    def current_tiles(self) -> list[StoredTile] | None:
        return self.page_tiles(self.shown_index())

    def tile(self, generation: int, tile: int) -> StoredTile:
        if not 0 <= generation < self.pages:
            raise NotFoundError(f"page {generation} does not exist: pages are 0..{self.pages - 1}")
        tiles = self.page_tiles(generation)
        if not 0 <= tile < len(tiles):
            raise NotFoundError(f"tile {tile} does not exist: tiles are 0..{len(tiles) - 1}")
        return tiles[tile]

    def progress(self) -> Progress:
        return Progress(
            generations_done=self.shown_index() + 1,
            generations_total=self.pages,
            simulations_done=0,
            phase="failed" if self.status == "failed" else "ready",
        )

    def can_back(self) -> bool:
        return self.shown_index() > 0

    async def _go(self, page: int, kind: Literal["advanced", "back"]) -> None:
        shown = self.shown_index()
        self.state["shown"] = page
        self.persist()
        self.log(kind, generation=shown, detail={"to": page})
        await self._page_vectors(page, Priority.INTERACTIVE)
        self._prefetch()
        tiles = self.tiles(self.page_tiles(page), self.tile_vectors(page))
        self.publish(GenerationReadyEvent(session_id=self.id, generation=page, tiles=tiles))

    async def next(self) -> None:
        shown = self.shown_index()
        if shown + 1 >= self.pages:
            raise ConflictError(f"page {shown} is the last of {self.pages}; there is no next")
        await self._go(shown + 1, "advanced")

    async def back(self) -> None:
        shown = self.shown_index()
        if shown == 0:
            raise ConflictError("the first page is shown; there is nothing to go back to")
        await self._go(shown - 1, "back")
