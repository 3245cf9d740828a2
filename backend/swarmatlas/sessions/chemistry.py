"""Swarm Chemistry: 8 tiles a generation; advance (1-2 parents), skip (8 random), exact back,
and goto (any node of the tree, exactly as it was).

State: ``{"shown": node id, "tree": ChemistryTree.to_json()}``; every node is also a
``generation_record`` (index = node id) with its tiles. ``advance`` returns as soon as the new
generation's genomes exist and its 8 renders are queued (the GIF URLs wait for their render;
a ``render-ready`` event is pushed per tile), which shows the first tiles soonest. Node ids
count creations, not generations: a person's "generation N" is the node's depth + 1.
"""

from __future__ import annotations

import asyncio
import functools
from typing import Any

from swarmatlas.search.chemistry import ChemistryError, ChemistryNode, ChemistryTree
from swarmatlas.sessions.base import BaseSession, tile_dicts
from swarmatlas.sessions.errors import SessionError


class ChemistrySession(BaseSession):
    mode = "swarm-chemistry"

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if "tree" in self.state:
            self.tree = ChemistryTree.from_json(self.state["tree"])
        else:
            self.tree = ChemistryTree(self.seed, n_agents=self.n_agents)
            self.state["tree"] = self.tree.to_json()
            self.state["shown"] = 0

    async def start(self) -> None:
        for node in self.tree.nodes.values():  # a crash can leave the newest node unrecorded
            if self.load_generation(node.id) is None:
                self._record(node)
        if self.status != "ready":
            self.persist(status="ready")
        self._queue_renders(self.tree.node(self.shown_index()))

    def _record(self, node: ChemistryNode) -> list[dict[str, Any]]:
        tiles = tile_dicts(node.genomes, node.seeds)
        self.save_generation(
            node.id,
            {
                "tiles": tiles,
                "parent_id": node.parent_id,
                "origin": node.origin,
                "selected": node.selected,
                "depth": self.tree.depth(node.id),
            },
        )
        return tiles

    def _queue_renders(self, node: ChemistryNode) -> None:
        tiles = tile_dicts(node.genomes, node.seeds)
        public = self.public_tiles(tiles)
        for job, tile in zip(self.render_jobs(tiles), public, strict=True):
            task = self.ctx.renders.ensure_soon(job)
            task.add_done_callback(functools.partial(self._render_done, node.id, tile))

    def _render_done(self, generation: int, tile: dict[str, Any], task: asyncio.Task[str]) -> None:
        if not task.cancelled() and task.exception() is None:
            self.publish("render-ready", generation=generation, tile=tile)

    def _show(self, node: ChemistryNode) -> None:
        self.state["shown"] = node.id
        self.state["tree"] = self.tree.to_json()
        self.persist()
        self.publish(
            "generation-ready",
            generation=node.id,
            tiles=self.public_tiles(tile_dicts(node.genomes, node.seeds)),
        )
        self._queue_renders(node)

    def can_back(self) -> bool:
        return self.tree.node(self.shown_index()).parent_id is not None

    def progress(self) -> dict[str, Any]:
        return {
            "generations_done": len(self.tree.nodes),
            "generations_total": None,
            "simulations_done": 8 * len(self.tree.nodes),
            "phase": "ready",
        }

    def shown_depth(self) -> int:
        return self.tree.depth(self.shown_index())

    def tree_nodes(self) -> list[dict[str, Any]]:
        """Every node of the tree in id order; ``depth`` 0 is the first generation."""
        depths: dict[int, int] = {}
        out = []
        for node_id in sorted(self.tree.nodes):  # parents have smaller ids than children
            node = self.tree.nodes[node_id]
            depth = 0 if node.parent_id is None else depths[node.parent_id] + 1
            depths[node_id] = depth
            out.append(
                {
                    "id": node.id,
                    "parent_id": node.parent_id,
                    "origin": node.origin,
                    "selected": list(node.selected),
                    "depth": depth,
                }
            )
        return out

    async def advance(self, selected: list[int]) -> None:
        current = self.shown_index()
        try:
            node = self.tree.advance(current, selected)
        except ChemistryError as exc:
            raise SessionError(f"selected: {exc}") from None
        self._record(node)
        self.log("advanced", generation=current, detail={"selected": node.selected, "to": node.id})
        self._show(node)

    async def skip(self) -> None:
        current = self.shown_index()
        node = self.tree.skip(current)
        self._record(node)
        self.log("skipped", generation=current, detail={"to": node.id})
        self._show(node)

    async def back(self) -> None:
        current = self.shown_index()
        try:
            node = self.tree.back(current)
        except ChemistryError as exc:
            raise SessionError(str(exc), status_code=409) from None
        self.log("back", generation=current, detail={"to": node.id})
        self._show(node)

    async def goto(self, generation: int) -> None:
        """Show any node of the tree again, exactly as it was (same genomes and seeds)."""
        current = self.shown_index()
        if generation not in self.tree.nodes:
            raise SessionError(
                f"generation must be a node id of this session's tree, "
                f"0..{len(self.tree.nodes) - 1}, got {generation}"
            )
        if generation == current:
            return
        detail = {"to": generation, "to_depth": self.tree.depth(generation)}
        self.log("goto", generation=current, detail=detail)
        self._show(self.tree.node(generation))
