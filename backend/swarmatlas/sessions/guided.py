"""Guided discovery: a large pool explored in the background, rounds of typical exemplars of
what the person has not seen, an interest model learned from what they judge.

Records: ``round`` r (its tiles with their reasons, the tiles' vectors, their pool members, how
many blocks it chose among, the action that asked for it and what the person had judged then);
``block`` b of the pool (:mod:`swarmatlas.sessions.guided_pool`), so a restart loses no finished
block and exploration resumes after the last one. State: ``{"shown": r, "pending":
spec}``: ``pending`` is the round being chosen (kept so a restart chooses it exactly).

Exploration runs at ``Priority.BACKGROUND``, one background turn per block (ahead of the person,
never ahead of their renders and rounds); when a round waits for a block (the schedule of
:func:`~swarmatlas.sessions.guided_options.blocks_for_round` asks for more than is explored)
that block is urgent and runs at ``SOON``. A round depends only on the seed, the schedule and
what the person did before asking for it (captured when they asked: their saves, the metric
learned from the taxonomy's labels), never on timing.
"""

from __future__ import annotations

import asyncio
import json
import logging
from typing import Any, Literal

import numpy as np

from swarmatlas.errors import ConflictError, NotFoundError
from swarmatlas.learning.guided import warm_up
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.guided_options import blocks_for_round, total_blocks
from swarmatlas.sessions.guided_pool import (
    GuidedPool,
    PreparedCache,
    judged_members,
    plan_round,
)
from swarmatlas.sessions.guided_space import guided_space
from swarmatlas.sessions.learned import Space
from swarmatlas.sessions.mode_options import GuidedOptions
from swarmatlas.sessions.tiles import stored_tiles, tile_jobs
from swarmatlas.sessions.vocabulary import (
    GenerationReadyEvent,
    Mode,
    Phase,
    Progress,
    Status,
    StoredTile,
)
from swarmatlas.store import taxonomies
from swarmatlas.store import vectors as vector_rows
from swarmatlas.store.taxonomies import UNINTERESTING_LABEL

log = logging.getLogger(__name__)


def spec_key(spec: dict[str, Any]) -> str:
    """Everything a round is chosen from, as one comparable string."""
    return json.dumps(spec, sort_keys=True)


class GuidedSession(BaseSession):
    mode = Mode.GUIDED
    record_kinds = ("round", "block")
    shown_kind = "round"
    options: GuidedOptions

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        o = self.options
        self.n_tiles, self.rounds = o.tiles, o.rounds
        self.round_records, self.blocks = self.records("round"), self.records("block")
        self.pool = GuidedPool(
            self.seed,
            block=o.block,
            total=total_blocks(o.pool_size, o.block),
            representation=self.representation,
            n_agents=self.n_agents,
            steps=self.steps,
            model=self.model,
        )
        self._made = 0  # rounds made
        self._explored = 0  # blocks stored (known by load() before the pool is replayed)
        self._need = 0  # blocks a round waits for
        self._grown = asyncio.Event()
        self._members: list[list[int]] = []  # each round's pool members, tile by tile
        self._focus: dict[int, int] = {}  # round -> the tile "more like this" was asked of
        self._prepared = PreparedCache(self.seed)  # densities by (space, blocks)
        self._guess: tuple[str, dict[str, Any]] | None = None  # (spec_key, the round's payload)
        self._guessing = 0  # the latest guess asked for (an older one finishing is dropped)

    # --- the store: every access of this mode -------------------------------------------------
    def _save_block(self, index: int, payload: dict[str, Any]) -> None:
        self.blocks.save(index, payload)

    def _records(self) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
        """The stored rounds and blocks, each in order up to the first gap."""
        out: tuple[list[dict[str, Any]], list[dict[str, Any]]] = ([], [])
        for records, kept in zip((self.round_records, self.blocks), out, strict=True):
            for number, payload in records.payloads():
                if number != len(kept):
                    break
                kept.append(payload)
        return out

    def _saves(self) -> dict[tuple[int, int], list[str]]:
        """``(round, tile) -> labels`` of this session's saved discoveries."""
        out: dict[tuple[int, int], list[str]] = {}
        with self.db() as db:
            for d in taxonomies.list_discoveries(db, session_id=self.id):
                if d.generation is not None and d.tile is not None:
                    out.setdefault((d.generation, d.tile), []).append(d.label)
        return out

    def _keep_vectors(self, tiles: list[StoredTile], vectors: np.ndarray) -> None:
        """The shown tiles' vectors into the vector store: the knowledge service (labels,
        metric) finds them there instead of simulating them again."""
        rep = self.representation
        keys = {
            vector_rows.vector_key(t["genome"], t["seed"], self.n_agents, self.steps, rep): v
            for t, v in zip(tiles, vectors.tolist(), strict=True)
        }
        if not vector_rows.save_vectors_racing(self.db, representation=rep, vectors=keys):
            log.warning("session %s: the shown tiles' vectors were not kept", self.id)

    # --- lifecycle -----------------------------------------------------------------------
    async def load(self) -> None:
        self._made, self._explored = self.round_records.count(), self.blocks.count()

    async def start(self) -> None:
        await super().start()
        self.spawn(asyncio.to_thread(warm_up))  # kernel and NCA, while the first block runs
        rounds, blocks = await asyncio.to_thread(self._records)
        await asyncio.to_thread(self._replay, blocks)
        self._made, self._explored = len(rounds), self.pool.blocks
        self._focus = {p["focus"][0]: p["focus"][1] for p in rounds if p.get("focus")}
        self._members = [list(p["members"]) for p in rounds]
        if not self.pool.done:
            self.spawn(self._explore())
        spec = self.state.get("pending")
        if spec is not None and int(spec["round"]) < self._made:  # stored, then interrupted
            self.state.pop("pending")
            spec = None
        if spec is None and self._made == 0:
            spec = {"round": 0, "action": "start", "focus": None, "space": None}
        if spec is not None and int(spec["round"]) == self._made:
            self.spawn(self._make_round(spec))
        elif spec is None and self._made < self.rounds:
            self.spawn(self._guess_next(self._made))
        status: Status = "running" if not self.pool.done or spec is not None else "ready"
        if status != self.status:
            self.persist(status=status)

    def _replay(self, blocks: list[dict[str, Any]]) -> None:
        for payload in blocks[: self.pool.total]:
            self.pool.absorb(payload)

    def _awaited(self) -> bool:
        """A round waits for the block being explored."""
        return self._need > self.pool.blocks

    async def _explore(self) -> None:
        pool = self.pool
        while not pool.done:
            block = pool.blocks
            genomes, seeds = pool.ask()
            async with self.services.slots.turn(self.id, urgent=self._awaited):
                vectors = await self.services.compute.evaluate(
                    genomes,
                    seeds,
                    n_agents=self.n_agents,
                    steps=self.steps,
                    representation=self.representation,
                    priority=Priority.SOON if self._awaited() else Priority.BACKGROUND,
                    group=self.id,
                    model=self.model,
                )
            payload = await asyncio.to_thread(pool.tell, vectors)  # novelty scoring: a thread
            await asyncio.to_thread(self._save_block, block, payload)
            self._explored = pool.blocks
            self._grown.set()
            self.publish_progress()
        if self.status == "running" and "pending" not in self.state:
            self.persist(status="ready")

    async def _pool_reached(self, n_blocks: int, *, urgent: bool = True) -> None:
        """Wait until the first ``n_blocks`` blocks are explored (``urgent``: a person waits,
        so they go first meanwhile)."""
        if urgent:
            self._need = n_blocks
        if urgent and self.pool.blocks < n_blocks:
            self.services.compute.promote(self.id, Priority.SOON)
            self.services.slots.nudge()
        while self.pool.blocks < n_blocks:
            self._grown.clear()
            await self._grown.wait()
        if urgent:
            self._need = 0

    # --- rounds ----------------------------------------------------------------------------
    async def _space_now(self) -> Space:
        """The round's space (:mod:`~swarmatlas.sessions.guided_space`): the session's own
        scale (its first block's), mapped by the metric learned from the labels once any."""
        await self._pool_reached(1)
        return await guided_space(
            self.services.knowledge,
            taxonomy_id=self.taxonomy_id,
            representation=self.representation,
            seed=self.seed,
            first_block=self.pool.first(1)[2],
            model=self.model,
        )

    async def _make_round(self, spec: dict[str, Any]) -> None:
        r = int(spec["round"])
        n_blocks = blocks_for_round(r, self.pool.total, self.options.blocks_per_round)
        space = Space.from_json(spec["space"]) if spec["space"] else await self._space_now()
        guess, self._guess = self._guess, None
        if guess is not None and guess[0] == spec_key(spec):
            payload = guess[1]  # chosen while the person looked, from exactly these inputs
        else:
            await self._pool_reached(n_blocks)
            payload = await asyncio.to_thread(self._choose, spec, space, n_blocks)
        tiles: list[StoredTile] = payload["tiles"]
        for job in self.register(tiles):
            self.services.renders.ensure_soon(job)
        await asyncio.to_thread(self._finish_round, r, payload)
        self._made, self._members = r + 1, [*self._members, payload["members"]]
        if spec.get("focus"):
            self._focus[r - 1] = int(spec["focus"][1])
        self.state.pop("pending", None)
        self.persist(status="running" if not self.pool.done else "ready")
        reasons = [
            {"tile": i, "reason": t.get("reason"), "detail": t.get("reason_detail")}
            for i, t in enumerate(tiles)
        ]
        self.log("proposed", generation=r, detail={"pool": payload["pool"], "tiles": reasons})
        vectors = np.asarray(payload["tile_vectors"])
        ready = self.tiles(tiles, vectors)
        self.publish(GenerationReadyEvent(session_id=self.id, generation=r, tiles=ready))
        self.publish_progress()
        if r + 1 < self.rounds:
            self.spawn(self._guess_next(r + 1))

    async def _guess_next(self, r: int) -> None:
        """While the person looks: choose the round "something else" would give with what they
        have judged so far (chosen again after each save, relabel or delete:
        :meth:`discoveries_changed`), and render it behind all other work. It is used only if
        the step they take has exactly its inputs (:func:`spec_key`), so it changes no round;
        it makes the usual step immediate."""
        self._guessing += 1
        mine = self._guessing
        spec = await self._spec("next", None)
        n_blocks = blocks_for_round(r, self.pool.total, self.options.blocks_per_round)
        await self._pool_reached(n_blocks, urgent=False)
        space = Space.from_json(spec["space"])
        if self._guess is not None and self._guess[0] == spec_key(spec):
            return  # already chosen from exactly these inputs
        payload = await asyncio.to_thread(self._choose, spec, space, n_blocks)
        if self._made != r or "pending" in self.state or mine != self._guessing:
            return  # the person moved on first, or judged more since
        self._guess = (spec_key(spec), payload)
        renders = self.services.renders
        for job in tile_jobs(
            renders, payload["tiles"], n_agents=self.n_agents, steps=self.steps, model=self.model
        ):
            renders.ensure_soon(job, priority=Priority.BACKGROUND)

    def _choose(self, spec: dict[str, Any], space: Space, n_blocks: int) -> dict[str, Any]:
        """The round's record payload (runs in a thread: fitting and choosing are CPU work)."""
        genomes, seeds, vectors = self.pool.first(n_blocks)
        points = space.points(vectors)
        shown = [m for members in self._members for m in members]
        judged = [tuple(j) for j in spec.get("judged", [])]
        focus = spec.get("focus")
        focus_member = None if not focus else self._members[focus[0]][focus[1]]
        # only the typical rule and "more like this" need the pool's densities (seconds)
        dense = (chooser := self.options.chooser) == "typical" or focus_member is not None
        plan = plan_round(
            points,
            prepared=self._prepared.get(space.to_json(), n_blocks, points) if dense else None,
            shown=shown,
            judged=[(int(m), bool(y)) for m, y in judged],
            focus=focus_member,
            n=self.n_tiles,
            seed=self.seed,
            chooser=chooser,
            round_index=int(spec["round"]),
        )
        members = [p.index for p in plan.picks]
        tiles = stored_tiles(genomes[members], seeds[members], [p.score for p in plan.picks])
        for tile, pick in zip(tiles, plan.picks, strict=True):
            tile["reason"] = pick.reason  # type: ignore[typeddict-item]
            tile["reason_detail"] = pick.detail
        interest = plan.interest
        return {
            "tiles": tiles,
            "tile_vectors": vectors[members].tolist(),
            "members": members,
            "pool": int(len(points)),
            "blocks": n_blocks,
            "action": spec["action"],
            "focus": focus,
            "judged": [list(j) for j in judged],
            "space": space.to_json(),
            "interest": None
            if interest is None
            else {"judged": int(len(interest.votes)), "bandwidth": interest.bandwidth},
        }

    def _finish_round(self, r: int, payload: dict[str, Any]) -> None:
        self.round_records.save(r, payload)
        self._keep_vectors(payload["tiles"], np.asarray(payload["tile_vectors"]))

    async def _spec(self, action: Literal["next", "more"], tile: int | None) -> dict[str, Any]:
        """What the round after the latest one is chosen from, as the person leaves it now."""
        latest = self._made - 1
        focus_of = dict(self._focus)
        if tile is not None:
            focus_of[latest] = tile
        saves = await asyncio.to_thread(self._saves)
        judged = judged_members(self._members, saves, focus_of, random_label=UNINTERESTING_LABEL)
        space = await self._space_now()
        return {
            "round": latest + 1,
            "action": action,
            "focus": None if tile is None else [latest, tile],
            "judged": [[m, y] for m, y in judged],
            "space": space.to_json(),
        }

    async def _ask_round(self, action: Literal["next", "more"], tile: int | None) -> None:
        """Ask for the next round: what the person judged so far is captured now."""
        shown = self.shown_index()
        spec = await self._spec(action, tile)
        self.state.update(shown=shown + 1, pending=spec)
        self.persist(status="running")
        detail = {"action": action, "to": shown + 1, **({} if tile is None else {"tile": tile})}
        self.log("advanced", generation=shown, tile=tile, detail=detail)
        self.spawn(self._make_round(spec))

    def _check_can_ask(self) -> int:
        shown = self.shown_index()
        if "pending" in self.state:
            raise ConflictError(f"round {shown} is still being chosen; wait for it")
        if shown + 1 >= self.rounds:
            raise ConflictError(f"round {shown} is the last of {self.rounds}; there is no next")
        return shown

    def discoveries_changed(self) -> None:
        """What the person judged changed: the round chosen ahead is chosen again."""
        if self.status != "failed" and self._made < self.rounds and "pending" not in self.state:
            self.spawn(self._guess_next(self._made))

    # --- the view --------------------------------------------------------------------------
    def _phase(self) -> Phase:
        if self.status == "failed":
            return "failed"
        if "pending" in self.state:
            return "simulating"
        return "done" if self._made >= self.rounds else "ready"

    def progress(self) -> Progress:
        return Progress(
            generations_done=self._made,
            generations_total=self.rounds,
            simulations_done=self._explored * self.pool.block,
            phase=self._phase(),
        )

    def can_back(self) -> bool:
        return self.shown_index() > 0

    def current_tiles(self) -> list[StoredTile] | None:
        if "pending" in self.state:  # its record may be written, its round not yet shown
            return None
        return super().current_tiles()

    # --- actions ---------------------------------------------------------------------------
    async def next(self) -> None:
        """ "Something else": a new round (the unsaved tiles of this one are passed over); on
        an earlier round (after back) it shows the round after it again."""
        shown = self._check_can_ask()
        if shown + 1 < self._made:
            self.state["shown"] = shown + 1
            self.persist()
            self.log("advanced", generation=shown, detail={"action": "next", "to": shown + 1})
            return
        await self._ask_round("next", None)

    async def more(self, tile: int) -> None:
        """ "More like this": the next round looks near ``tile`` of the latest round."""
        shown = self._check_can_ask()
        if shown + 1 < self._made:
            raise ConflictError(
                f"round {shown} is not the latest ({self._made - 1}): more like this asks "
                "about a tile of the latest round"
            )
        count = len(self.current_tiles() or [])
        if not 0 <= tile < count:
            # like a save's tile: the schema allows any tile a round may have, this round lacks it
            raise NotFoundError(f"tile {tile} does not exist: tiles are 0..{count - 1}")
        await self._ask_round("more", tile)

    async def back(self) -> None:
        shown = self.shown_index()
        if shown == 0:
            raise ConflictError("the first round is shown; there is nothing to go back to")
        if "pending" in self.state:
            raise ConflictError(f"round {shown} is still being chosen; wait for it")
        self.state["shown"] = shown - 1
        self.persist()
        self.log("back", generation=shown, detail={"to": shown - 1})
