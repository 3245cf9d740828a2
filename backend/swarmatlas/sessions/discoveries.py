"""The person's decisions that touch the taxonomy: save, relabel and delete discoveries, and the
decisions the browser reports (shown, selected, deselected). Each lands in the decision log.

Saving from a session copies the tile (genome, seed, run size) from the session's stored
generation, so what is saved is exactly what was shown; saving a run (the playground, the
gallery) takes the genome and seed as given. Either way the discovery's render is registered
when it is saved, so its GIF can always be made again.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

from sqlmodel import Session

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.defaults import PAPER
from swarmatlas.errors import ConflictError, NotFoundError
from swarmatlas.sessions.manager import SessionManager
from swarmatlas.sessions.renders import RenderJob, RenderStore
from swarmatlas.sessions.services import Services
from swarmatlas.sessions.vocabulary import DiscoveriesEvent
from swarmatlas.store import decisions, taxonomies
from swarmatlas.store.model_column import decode_model
from swarmatlas.store.models import DecisionEvent, Discovery

BrowserDecision = Literal["shown", "selected", "deselected"]


def discovery_job(renders: RenderStore, disc: Discovery) -> RenderJob:
    """The render of a saved discovery, under the model it was saved under."""
    model = decode_model(disc.model)
    return renders.job(disc.genome, disc.seed, disc.n_agents, disc.steps, model=model)


@dataclass(frozen=True)
class TileSource:
    """A tile of a session's generation."""

    session_id: int
    generation: int
    tile: int


@dataclass(frozen=True)
class RunSource:
    """A run given by its genome and seed (optionally where it was seen)."""

    genome: Sequence[float]
    seed: int
    n_agents: int = PAPER.n_agents
    steps: int = PAPER.steps
    generation: int | None = None
    tile: int | None = None
    model: CapabilityModel = PAPER_MODEL


class Discoveries:
    """Saving, relabelling and deleting discoveries, and logging the browser's decisions."""

    def __init__(self, services: Services, sessions: SessionManager) -> None:
        self.services = services
        self.sessions = sessions

    async def save(
        self,
        db: Session,
        *,
        taxonomy_id: int,
        source: TileSource | RunSource,
        label: str = "",
        note: str = "",
    ) -> Discovery:
        """Save a behaviour into a taxonomy; from a session tile it is logged as "saved" (and
        "labelled" when it has a label)."""
        taxonomies.get_taxonomy(db, taxonomy_id=taxonomy_id)
        fields: dict[str, Any]
        if isinstance(source, TileSource):
            try:  # named in the body, not the path: what the state lacks is a conflict
                runner = await self.sessions.get(source.session_id)
                tile = runner.tile(source.generation, source.tile)
            except NotFoundError as exc:
                raise ConflictError(f"the tile to save cannot be found: {exc}") from None
            fields = {
                "genome": tile["genome"],
                "seed": tile["seed"],
                "n_agents": runner.n_agents,
                "steps": runner.steps,
                "session_id": runner.id,
                "mode": runner.mode.value,
                "generation": source.generation,
                "tile": source.tile,
                "model": runner.generation_model(source.generation),
            }
        else:
            fields = {
                "genome": [float(x) for x in source.genome],
                "seed": source.seed,
                "n_agents": source.n_agents,
                "steps": source.steps,
                "generation": source.generation,
                "tile": source.tile,
                "model": source.model,
            }
        disc = taxonomies.create_discovery(
            db, taxonomy_id=taxonomy_id, label=label, note=note, **fields
        )
        renders = self.services.renders
        renders.register([discovery_job(renders, disc)])
        self._learn(taxonomy_id)
        if disc.session_id is not None:
            kinds: tuple[decisions.DecisionKind, ...] = (
                ("saved", "labelled") if disc.label else ("saved",)
            )
            for kind in kinds:
                decisions.log_event(
                    db,
                    kind=kind,
                    session_id=disc.session_id,
                    taxonomy_id=taxonomy_id,
                    generation=disc.generation,
                    tile=disc.tile,
                    discovery_id=disc.id,
                    label=disc.label or None,
                )
            self._announce(db, disc.session_id)
        return disc

    def register_imported(self, db: Session, *, taxonomy_id: int) -> None:
        """Register the renders of every discovery of an imported taxonomy."""
        renders = self.services.renders
        renders.register(
            [
                discovery_job(renders, d)
                for d in taxonomies.list_discoveries(db, taxonomy_id=taxonomy_id)
            ]
        )
        self._learn(taxonomy_id)

    def update(
        self, db: Session, *, discovery_id: int, label: str | None, note: str | None
    ) -> Discovery:
        """Change a label (logged as "labelled" or "relabelled") and/or the note."""
        before = taxonomies.get_discovery(db, discovery_id=discovery_id).label
        disc = taxonomies.update_discovery(db, discovery_id=discovery_id, label=label, note=note)
        self._learn(disc.taxonomy_id)
        if label is not None and disc.label != before and disc.session_id is not None:
            decisions.log_event(
                db,
                kind="relabelled" if before else "labelled",
                session_id=disc.session_id,
                taxonomy_id=disc.taxonomy_id,
                generation=disc.generation,
                tile=disc.tile,
                discovery_id=disc.id,
                label=disc.label,
                detail={"from": before},
            )
            self._announce(db, disc.session_id)
        return disc

    def delete(self, db: Session, *, discovery_id: int) -> None:
        """Delete a discovery (logged as "unsaved")."""
        disc = taxonomies.delete_discovery(db, discovery_id=discovery_id)
        self._learn(disc.taxonomy_id)
        if disc.session_id is not None:
            decisions.log_event(
                db,
                kind="unsaved",
                session_id=disc.session_id,
                taxonomy_id=disc.taxonomy_id,
                generation=disc.generation,
                tile=disc.tile,
                discovery_id=discovery_id,
                label=disc.label or None,
            )
            self._announce(db, disc.session_id)

    async def log_browser(
        self,
        db: Session,
        *,
        session_id: int,
        kind: BrowserDecision,
        generation: int | None,
        tile: int | None,
        detail: dict[str, Any],
    ) -> DecisionEvent:
        """Log what the browser reports (tile None: the whole generation)."""
        runner = await self.sessions.get(session_id)
        return decisions.log_event(
            db,
            kind=kind,
            session_id=runner.id,
            taxonomy_id=runner.taxonomy_id,
            generation=generation,
            tile=tile,
            detail=detail,
        )

    def _learn(self, taxonomy_id: int) -> None:
        """The taxonomy changed: suggestions and metrics learn it, off the request."""
        self.services.knowledge.refresh_soon(taxonomy_id)

    def _announce(self, db: Session, session_id: int) -> None:
        """A discovery of the session was saved, relabelled or deleted: the browser's count,
        and the session itself if it runs (Guided re-reads what the person judged)."""
        count = taxonomies.discovery_count(taxonomies.distinct_labels(db, session_id=session_id))
        self.services.hub.publish(DiscoveriesEvent(session_id=session_id, discovery_count=count))
        runner = self.sessions.live(session_id)
        if runner is not None:
            runner.discoveries_changed()
