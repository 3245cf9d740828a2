"""HIL-Rand: the paper's 150 uniform random genomes, shown in pages of 8.

State: ``{"shown": page}``. The sequence is a pure function of the seed, so pages are never
stored as records; the shown page and the next one are rendered ahead.
"""

from __future__ import annotations

from typing import Any

from swarmatlas.search.random_archive import hil_rand_sequence
from swarmatlas.sessions.base import BaseSession, tile_dicts
from swarmatlas.sessions.errors import SessionError


class HilRandSession(BaseSession):
    mode = "hil-rand"

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.genomes, self.seeds = hil_rand_sequence(self.seed, int(self.params["samples"]))
        self.page_size = int(self.params["page_size"])
        self.pages = -(-len(self.genomes) // self.page_size)

    def page_tiles(self, page: int) -> list[dict[str, Any]]:
        sl = slice(page * self.page_size, (page + 1) * self.page_size)
        return tile_dicts(self.genomes[sl], self.seeds[sl])

    async def start(self) -> None:
        if self.status != "ready":
            self.persist(status="ready")
        self._prefetch()

    def _prefetch(self) -> None:
        shown = self.shown_index()
        for page in (shown, shown + 1):
            if page < self.pages:
                for job in self.render_jobs(self.page_tiles(page)):
                    self.ctx.renders.ensure_soon(job)

    def current_tiles(self) -> list[dict[str, Any]] | None:
        return self.page_tiles(self.shown_index())

    def tile(self, generation: int, tile: int) -> dict[str, Any]:
        if not 0 <= generation < self.pages:
            raise SessionError(
                f"generation (page) must be in [0, {self.pages - 1}]", status_code=404
            )
        tiles = self.page_tiles(generation)
        if not 0 <= tile < len(tiles):
            raise SessionError(f"tile must be in [0, {len(tiles) - 1}], got {tile}")
        return tiles[tile]

    def progress(self) -> dict[str, Any]:
        return {
            "generations_done": self.shown_index() + 1,
            "generations_total": self.pages,
            "simulations_done": 0,
            "phase": "ready",
        }

    def can_back(self) -> bool:
        return self.shown_index() > 0

    def _go(self, page: int, kind: str) -> None:
        shown = self.shown_index()
        self.state["shown"] = page
        self.persist()
        self.log(kind, generation=shown, detail={"to": page})
        self._prefetch()
        tiles = self.public_tiles(self.page_tiles(page))
        self.publish("generation-ready", generation=page, tiles=tiles)

    async def next(self) -> None:
        shown = self.shown_index()
        if shown + 1 >= self.pages:
            raise SessionError(
                f"page {shown} is the last of {self.pages}; there is no next", status_code=409
            )
        self._go(shown + 1, "advanced")

    async def back(self) -> None:
        shown = self.shown_index()
        if shown == 0:
            raise SessionError(
                "the first page is shown; there is nothing to go back to", status_code=409
            )
        self._go(shown - 1, "back")
