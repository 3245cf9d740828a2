"""The study layer's one stateful part: a participant's moves through their study (begin a
condition, which creates its session; finish it; answer its questionnaire) and the export,
which reads the tiles behind the decisions from the sessions.

Each participant's moves run one at a time (a lock per participant), so two tabs pressing
Begin at once make one session, not two.
"""

from __future__ import annotations

import asyncio
from datetime import datetime
from typing import Any

from sqlmodel import Session

from swarmatlas.config import LIMITS
from swarmatlas.errors import ConflictError, SwarmAtlasError
from swarmatlas.sessions.manager import SessionManager
from swarmatlas.sessions.mode_options import (
    GuidedOptions,
    HilNsOptions,
    HilRandOptions,
    SessionOptions,
    stored_options,
)
from swarmatlas.sessions.services import Services
from swarmatlas.sessions.vocabulary import Mode
from swarmatlas.store import studies as rows
from swarmatlas.store.models import Participant, Study
from swarmatlas.studies import progress
from swarmatlas.studies.definition import suggestion_mode
from swarmatlas.studies.export import export_data
from swarmatlas.studies.vocabulary import ParticipantState


def session_options(
    study: Study, condition: dict[str, Any], participant: Participant
) -> tuple[int, SessionOptions]:
    """The seed and options of the session a participant works on in ``condition``.

    The condition's options (every default filled in when the study was made), its seed
    (plus the participant's number when the condition varies it), the budget applied where
    the session itself can keep it: a HIL-NS session has at most the budget's generations, a
    Guided session at most as many rounds, a HIL-Rand session at most the budget's pages.
    """
    raw = dict(condition["options"])
    seed = int(raw.pop("seed", 0))
    if condition.get("vary_seed"):
        seed = (seed + participant.number) % (LIMITS.seed[1] + 1)
    # Never the session's default: a participant gets no suggestions drawn from the paper's
    # gallery unless the study shows the gallery, and none at all unless the study turns them on.
    raw["suggestions"] = suggestion_mode(study)
    options = stored_options(condition["mode"], raw)
    budget = condition["budget"]
    if isinstance(options, HilNsOptions) and budget.get("generations") is not None:
        options.generations = min(options.generations, int(budget["generations"]))
    if isinstance(options, GuidedOptions) and budget.get("generations") is not None:
        options.rounds = min(options.rounds, int(budget["generations"]))
    if isinstance(options, HilRandOptions) and budget.get("pages") is not None:
        options.samples = min(options.samples, int(budget["pages"]) * options.page_size)
    return seed, options


class Studies:
    """Participants' moves and the export, for one server."""

    def __init__(self, services: Services, sessions: SessionManager) -> None:
        self.services = services
        self.sessions = sessions
        self._locks: dict[int, asyncio.Lock] = {}

    def _lock(self, participant_id: int) -> asyncio.Lock:
        return self._locks.setdefault(participant_id, asyncio.Lock())

    @staticmethod
    def place(db: Session, *, participant_id: int) -> progress.Place:
        participant = rows.get_participant(db, participant_id=participant_id)
        study = rows.get_study(db, study_id=participant.study_id)
        return progress.place_of(db, study=study, participant=participant)

    def state(self, db: Session, *, participant_id: int) -> ParticipantState:
        place = self.place(db, participant_id=participant_id)
        return progress.participant_state(db, place=place, now=rows.now())

    async def begin(self, db: Session, *, participant_id: int) -> ParticipantState:
        """Begin the condition whose instructions are shown: its session is created now (and
        starts computing). Asking again while it runs changes nothing."""
        async with self._lock(participant_id):
            place = self.place(db, participant_id=participant_id)
            if place.stage == "instructions":
                index, cond = place.condition()
                seed, options = session_options(place.study, cond, place.participant)
                runner = await self.sessions.create(
                    mode=Mode(cond["mode"]),
                    seed=seed,
                    taxonomy_id=place.participant.taxonomy_id,
                    options=options,
                )
                rows.add_participation(
                    db,
                    participant_id=participant_id,
                    position=place.position,
                    condition=index,
                    session_id=runner.id,
                )
                rows.mark_joined(db, participant_id=participant_id)
            elif place.stage != "working":
                raise ConflictError(f"there is no part to begin now (the stage is {place.stage})")
        return self.state(db, participant_id=participant_id)

    async def finish(self, db: Session, *, participant_id: int) -> ParticipantState:
        async with self._lock(participant_id):
            place = self.place(db, participant_id=participant_id)
            progress.finish(db, place=place, now=rows.now())
        return self.state(db, participant_id=participant_id)

    async def answer(
        self, db: Session, *, participant_id: int, answers: dict[str, Any]
    ) -> ParticipantState:
        async with self._lock(participant_id):
            place = self.place(db, participant_id=participant_id)
            progress.answer(db, place=place, answers=answers)
        return self.state(db, participant_id=participant_id)

    async def export(self, db: Session, *, study: Study, now: datetime) -> dict[str, Any]:
        """The JSON export; each decision's tile is read from its (loaded) session."""
        cache: dict[tuple[int, int, int], tuple[list[float], int, int, int] | None] = {}

        async def resolve(
            session_id: int, generation: int, tile: int
        ) -> tuple[list[float], int, int, int] | None:
            key = (session_id, generation, tile)
            if key not in cache:
                try:
                    runner = await self.sessions.get(session_id)
                    t = runner.tile(generation, tile)
                    cache[key] = (list(t["genome"]), int(t["seed"]), runner.n_agents, runner.steps)
                except SwarmAtlasError:
                    cache[key] = None
            return cache[key]

        return await export_data(db, study=study, resolve=resolve, now=now)
