"""SQLModel tables: taxonomies, discoveries, sessions, their records, decision events, renders,
and the studies (studies, participants, their participations, which session used which render),
and the lineage of imported taxonomies and discoveries.

Only the API process writes these tables; worker processes never open the database.
Timestamps are UTC ``datetime`` values; genomes are stored as JSON lists of floats, as many as
their capability model's genome has. ``model`` (sessions, discoveries, render specs) is the row's
capability model (:mod:`swarmatlas.store.model_column`: NULL = the paper's, as every row written
before models existed).
"""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any

from sqlalchemy import JSON, Column, ForeignKey, Integer, UniqueConstraint
from sqlmodel import Field, SQLModel


def utcnow() -> datetime:
    """Current UTC time (naive-free, with tzinfo)."""
    return datetime.now(UTC)


class Taxonomy(SQLModel, table=True):
    """A named, ordered set of behaviour labels that discoveries are saved into."""

    id: int | None = Field(default=None, primary_key=True)
    name: str = Field(index=True)
    labels: list[str] = Field(default_factory=list, sa_column=Column(JSON, nullable=False))
    created_at: datetime = Field(default_factory=utcnow)


class Discovery(SQLModel, table=True):
    """A saved behaviour: genome + seed + counts, its label and where it came from."""

    id: int | None = Field(default=None, primary_key=True)
    taxonomy_id: int = Field(foreign_key="taxonomy.id", index=True)
    genome: list[float] = Field(sa_column=Column(JSON, nullable=False))
    seed: int
    n_agents: int
    steps: int
    label: str = ""
    note: str = ""
    session_id: int | None = Field(default=None, index=True)
    mode: str | None = None
    generation: int | None = None
    tile: int | None = None
    created_at: datetime = Field(default_factory=utcnow)
    model: str | None = Field(default=None, description="model_column text; None = paper")


class DiscoverySession(SQLModel, table=True):
    """One discovery session and its full, JSON-serialised engine state."""

    __tablename__ = "discovery_session"

    id: int | None = Field(default=None, primary_key=True)
    mode: str = Field(index=True)
    seed: int
    taxonomy_id: int = Field(foreign_key="taxonomy.id")
    params: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    state: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    status: str = "running"
    error: str | None = None
    created_at: datetime = Field(default_factory=utcnow)
    updated_at: datetime = Field(default_factory=utcnow)
    model: str | None = Field(default=None, description="model_column text; None = paper")


class SessionRecord(SQLModel, table=True):
    """One stored record of a session: its ``kind`` and its ``number`` within that kind.

    Each kind has its own numbering (0-based) and its own payload (see
    :mod:`swarmatlas.store.records`): ``generation`` (an HIL-NS generation), ``node`` (a Swarm
    Chemistry tree node, number = node id), ``block`` (an Automated archive block) and
    ``representatives`` (an Automated page of representatives: 0 is the first clustering,
    each re-cluster adds one). Replaces ``generation_record``, whose one ``index`` meant all
    four (``init_db`` moves such rows here).
    """

    __tablename__ = "session_record"
    __table_args__ = (UniqueConstraint("session_id", "kind", "number"),)

    id: int | None = Field(default=None, primary_key=True)
    session_id: int = Field(foreign_key="discovery_session.id", index=True)
    kind: str
    number: int
    payload: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    created_at: datetime = Field(default_factory=utcnow)


class DecisionEvent(SQLModel, table=True):
    """One human decision: shown, saved, unsaved, selected, advanced, back, skipped, labelled..."""

    __tablename__ = "decision_event"

    id: int | None = Field(default=None, primary_key=True)
    session_id: int | None = Field(default=None, index=True)
    taxonomy_id: int | None = None
    kind: str = Field(index=True)
    generation: int | None = None
    tile: int | None = None
    discovery_id: int | None = None
    label: str | None = None
    since_shown_s: float | None = None
    detail: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    created_at: datetime = Field(default_factory=utcnow, index=True)


class RenderSpec(SQLModel, table=True):
    """What a content-addressed render key stands for, so a missing file can be re-rendered."""

    __tablename__ = "render_spec"

    key: str = Field(primary_key=True)
    genome: list[float] = Field(sa_column=Column(JSON, nullable=False))
    seed: int
    n_agents: int
    steps: int
    settings: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    created_at: datetime = Field(default_factory=utcnow)
    model: str | None = Field(default=None, description="model_column text; None = paper")


class BehaviourVector(SQLModel, table=True):
    """A run's behaviour vector in one representation, kept so it is computed once.

    ``key`` is a content address of (genome, seed, agents, steps, representation); the vector
    is a pure function of those, so a row never changes once written.
    """

    __tablename__ = "behaviour_vector"

    key: str = Field(primary_key=True)
    representation: str = Field(index=True)
    vector: list[float] = Field(sa_column=Column(JSON, nullable=False))
    created_at: datetime = Field(default_factory=utcnow)


class RenderUse(SQLModel, table=True):
    """Which session showed which render: a participant may fetch exactly these renders."""

    __tablename__ = "render_use"

    key: str = Field(primary_key=True)
    session_id: int = Field(primary_key=True, index=True)


class Study(SQLModel, table=True):
    """A user study: instructions, conditions (mode, options, budget, questionnaire), order.

    The definition never changes once created: every participant sees the same study.
    ``conditions`` holds the checked definition of each condition (JSON objects).
    """

    id: int | None = Field(default=None, primary_key=True)
    name: str = Field(index=True)
    instructions: str = ""
    order: str = "fixed"
    conditions: list[dict[str, Any]] = Field(
        default_factory=list, sa_column=Column(JSON, nullable=False)
    )
    labels: list[str] = Field(default_factory=list, sa_column=Column(JSON, nullable=False))
    show_gallery: bool = False
    own_suggestions: bool = False
    created_at: datetime = Field(default_factory=utcnow)


class Participant(SQLModel, table=True):
    """One participant of a study: a code (a pseudonym), a hashed token, an order of conditions
    and their own taxonomy. ``revoked_at`` set: the token no longer works."""

    __table_args__ = (
        UniqueConstraint("study_id", "code"),
        UniqueConstraint("study_id", "number"),
    )

    id: int | None = Field(default=None, primary_key=True)
    study_id: int = Field(foreign_key="study.id", index=True)
    number: int = Field(description="0-based, in order of creation; picks the Latin-square row")
    code: str
    token_hash: str = Field(unique=True, index=True)
    order: list[int] = Field(default_factory=list, sa_column=Column(JSON, nullable=False))
    taxonomy_id: int = Field(foreign_key="taxonomy.id")
    created_at: datetime = Field(default_factory=utcnow)
    joined_at: datetime | None = None
    revoked_at: datetime | None = None


class Participation(SQLModel, table=True):
    """A participant's work on one condition: its session, when it ended, the answers."""

    __tablename__ = "participation"
    __table_args__ = (UniqueConstraint("participant_id", "position"),)

    id: int | None = Field(default=None, primary_key=True)
    participant_id: int = Field(foreign_key="participant.id", index=True)
    position: int = Field(description="0-based place in the participant's order")
    condition: int = Field(description="0-based index into the study's conditions")
    session_id: int = Field(foreign_key="discovery_session.id", unique=True, index=True)
    created_at: datetime = Field(default_factory=utcnow)
    finished_at: datetime | None = None
    end_reason: str | None = None
    answers: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    answered_at: datetime | None = None


class LineageRecord(SQLModel, table=True):
    """Where an imported taxonomy or discovery came from (``discovery_id`` None: the taxonomy's
    own). ``steps`` is a list of :class:`swarmatlas.store.lineage.LineageStep` dicts, the most
    recent import first (an import of an import keeps the earlier steps). A new table, so
    ``init_db`` creates it in an older data folder; rows go with their taxonomy or discovery."""

    __tablename__ = "lineage"

    id: int | None = Field(default=None, primary_key=True)
    taxonomy_id: int = Field(
        sa_column=Column(
            Integer, ForeignKey("taxonomy.id", ondelete="CASCADE"), index=True, nullable=False
        )
    )
    discovery_id: int | None = Field(
        default=None,
        sa_column=Column(
            Integer, ForeignKey("discovery.id", ondelete="CASCADE"), index=True, unique=True
        ),
    )
    steps: list[dict[str, Any]] = Field(
        default_factory=list, sa_column=Column(JSON, nullable=False)
    )
    created_at: datetime = Field(default_factory=utcnow)
