"""Swarm Chemistry: 8 tiles a generation; advance (1-2 parents), skip (8 random), exact back,
and goto (any node of the tree, exactly as it was).

State: ``{"shown": node id, "tree": ChemistryTree.to_json()}``; every node is also a
``node`` record (number = node id) with its tiles. ``advance`` returns as soon as the new
generation's genomes exist and its 8 renders are queued (the GIF URLs wait for their render;
a ``render-ready`` event is pushed per tile), which shows the first tiles soonest. The tiles'
behaviour vectors (for their label suggestions) are computed after the answer, behind the
renders, then stored with the generation and pushed as a ``suggestions-ready`` event. Node ids
count creations, not generations: a person's "generation N" is the node's depth + 1.
"""

from __future__ import annotations

import asyncio
import functools
from typing import Any

from swarmatlas.capability import CapabilityModel
from swarmatlas.errors import ConflictError, InvalidInputError, NotFoundError
from swarmatlas.search.chemistry import ChemistryError, ChemistryNode, ChemistryTree
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.tiles import stored_tiles, tile_jobs
from swarmatlas.sessions.vocabulary import (
    GenerationReadyEvent,
    Mode,
    Progress,
    RenderReadyEvent,
    StoredTile,
    SuggestionsReadyEvent,
    TreeNode,
)


def node_tiles(node: ChemistryNode) -> list[StoredTile]:
    return stored_tiles(node.genomes, node.seeds)


class ChemistrySession(BaseSession):
    mode = Mode.SWARM_CHEMISTRY
    record_kinds = ("node",)
    shown_kind = "node"

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.nodes = self.records("node")
        if "tree" in self.state:
            self.tree = ChemistryTree.from_json(self.state["tree"])
        else:
            self.tree = self._new_tree()
            self.state["tree"] = self.tree.to_json()
            self.state["shown"] = 0

    def _new_tree(self) -> ChemistryTree:
        """The tree of a new session: the paper's exactly as before models existed; any other
        model's in its own genome layout."""
        vary = bool(getattr(self.options, "vary_types", False))
        if self.model.is_paper and not vary:
            return ChemistryTree(self.seed, n_agents=self.n_agents)
        return ChemistryTree(self.seed, n_agents=self.n_agents, model=self.model, vary_types=vary)

    def generation_model(self, index: int) -> CapabilityModel:
        """The node's own model (with vary_types a node may have a type more or fewer)."""
        node = self.tree.nodes.get(index)
        return self.model if node is None else node.model

    def _own_model(self, node: ChemistryNode) -> bool:
        """The node is under the session's model (its tiles' vectors and suggestions are in
        the session's representation only then)."""
        return node.model == self.model

    async def start(self) -> None:
        await super().start()
        for node in self.tree.nodes.values():  # a crash can leave the newest node unrecorded
            if self.nodes.load(node.id) is None:
                await self._record(node)
        if self.status != "ready":
            self.persist(status="ready")
        shown = self.tree.node(self.shown_index())
        if self.tile_vectors(shown.id) is None and self._own_model(shown):  # from before vectors
            vectors = await self.vectors_of(node_tiles(shown), priority=Priority.SOON)
            if vectors is not None:
                self._vectors[shown.id] = vectors
        self._queue_renders(shown)

    async def _record(self, node: ChemistryNode, *, with_vectors: bool = True) -> None:
        """Store a node as its `node` record (with its tiles' vectors unless told not to:
        then :meth:`_suggest_later` adds them)."""
        tiles = node_tiles(node)
        self.register(tiles, model=node.model)
        with_vectors = with_vectors and self._own_model(node)
        vectors = await self.vectors_of(tiles) if with_vectors else None
        self.nodes.save(
            node.id,
            {
                "tiles": tiles,
                "tile_vectors": None if vectors is None else vectors.tolist(),
                "parent_id": node.parent_id,
                "origin": node.origin,
                "selected": node.selected,
                "depth": self.tree.depth(node.id),
            },
        )

    def _suggest_later(self, node: ChemistryNode) -> None:
        """Compute a new generation's tile vectors off the response path (at ``SOON``, behind
        the renders the person waits for), store them with its record, and push its tiles with
        their suggestions. Showing the node again computes any that never landed."""
        if self.suggestion_mode == "off" or not self._own_model(node):
            return

        async def work() -> None:
            stored = node_tiles(node)
            vectors = await self.vectors_of(stored, priority=Priority.SOON)
            payload = self.nodes.load(node.id)
            if vectors is None or payload is None:
                return
            self.nodes.save(node.id, {**payload, "tile_vectors": vectors.tolist()})
            tiles = self.tiles(stored, vectors)
            self.publish(SuggestionsReadyEvent(session_id=self.id, generation=node.id, tiles=tiles))

        self.spawn(work())

    def _queue_renders(self, node: ChemistryNode) -> None:
        stored = node_tiles(node)
        jobs = tile_jobs(
            self.services.renders,
            stored,
            n_agents=self.n_agents,
            steps=self.steps,
            model=node.model,
        )
        for i, job in enumerate(jobs):
            task = self.services.renders.ensure_soon(job)
            task.add_done_callback(functools.partial(self._render_done, node.id, i))

    def _render_done(self, generation: int, index: int, task: asyncio.Task[str]) -> None:
        if task.cancelled() or task.exception() is not None:
            return
        # the tile as it is now: with its suggestion once the vectors are known (just this one)
        stored = node_tiles(self.tree.nodes[generation])[index : index + 1]
        vectors = self._vectors.get(generation)
        node_vectors = None if vectors is None else vectors[index : index + 1]
        one = self.tiles(stored, node_vectors, model=self.tree.nodes[generation].model)[0]
        tile = one.model_copy(update={"tile": index})
        self.publish(RenderReadyEvent(session_id=self.id, generation=generation, tile=tile))

    def _show(self, node: ChemistryNode) -> None:
        self.state["shown"] = node.id
        self.state["tree"] = self.tree.to_json()
        self.persist()
        vectors = self.tile_vectors(node.id)
        tiles = self.tiles(node_tiles(node), vectors, model=node.model)
        self.publish(GenerationReadyEvent(session_id=self.id, generation=node.id, tiles=tiles))
        self._queue_renders(node)
        if vectors is None:  # new (advance, skip), or a restart came before they landed
            self._suggest_later(node)

    def current_tiles(self) -> list[StoredTile] | None:
        return node_tiles(self.tree.node(self.shown_index()))

    def tile(self, generation: int, tile: int) -> StoredTile:
        node = self.tree.nodes.get(generation)
        if node is None:
            raise NotFoundError(f"generation {generation} of session {self.id} does not exist")
        tiles = node_tiles(node)
        if not 0 <= tile < len(tiles):
            raise NotFoundError(f"tile {tile} does not exist: tiles are 0..{len(tiles) - 1}")
        return tiles[tile]

    def can_back(self) -> bool:
        return self.tree.node(self.shown_index()).parent_id is not None

    def progress(self) -> Progress:
        return Progress(
            generations_done=len(self.tree.nodes),
            generations_total=None,
            simulations_done=sum(len(n.seeds) for n in self.tree.nodes.values()),
            phase="failed" if self.status == "failed" else "ready",
        )

    def shown_depth(self) -> int:
        return self.tree.depth(self.shown_index())

    def tree_nodes(self) -> list[TreeNode]:
        """Every node of the tree in id order; ``depth`` 0 is the first generation."""
        depths: dict[int, int] = {}
        out = []
        for node_id in sorted(self.tree.nodes):  # parents have smaller ids than children
            node = self.tree.nodes[node_id]
            depth = 0 if node.parent_id is None else depths[node.parent_id] + 1
            depths[node_id] = depth
            out.append(
                TreeNode(
                    id=node.id,
                    parent_id=node.parent_id,
                    origin=node.origin,  # type: ignore[arg-type]
                    selected=list(node.selected),
                    depth=depth,
                    generation_number=depth + 1,
                )
            )
        return out

    async def advance(self, selected: list[int]) -> None:
        current = self.shown_index()
        try:
            node = self.tree.advance(current, selected)
        except ChemistryError as exc:
            raise InvalidInputError(f"selected: {exc}", field="selected") from None
        await self._record(node, with_vectors=False)
        self.log("advanced", generation=current, detail={"selected": node.selected, "to": node.id})
        self._show(node)

    async def skip(self) -> None:
        current = self.shown_index()
        node = self.tree.skip(current)
        await self._record(node, with_vectors=False)
        self.log("skipped", generation=current, detail={"to": node.id})
        self._show(node)

    async def back(self) -> None:
        current = self.shown_index()
        try:
            node = self.tree.back(current)
        except ChemistryError as exc:
            raise ConflictError(str(exc)) from None
        self.log("back", generation=current, detail={"to": node.id})
        self._show(node)

    async def goto(self, generation: int) -> None:
        """Show any node of the tree again, exactly as it was (same genomes and seeds)."""
        current = self.shown_index()
        if generation not in self.tree.nodes:  # named in the body: the tree lacks it
            raise ConflictError(
                f"generation {generation} is not a node of this session's tree "
                f"(0..{len(self.tree.nodes) - 1})"
            )
        if generation == current:
            return
        detail = {"to": generation, "to_depth": self.tree.depth(generation)}
        self.log("goto", generation=current, detail=detail)
        self._show(self.tree.node(generation))
