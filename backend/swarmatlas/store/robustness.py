"""Stored robustness reports: computed once, read after a second request or a restart.

One row per report. ``key`` is the content address of what was run (the discovery's run, the
representation and the grid: :func:`robustness_key`); ``judge_version`` names the taxonomy's
labelled discoveries that judged it, so a changed taxonomy judges the stored runs again (no
simulation) and writes a new row. The row keeps the report's JSON (``RobustnessReport.to_json``,
with every run's vector). Keyword-only access, except :func:`latest_robustness`'s id.
"""

from __future__ import annotations

import hashlib
import json
from datetime import datetime
from typing import Any

from sqlalchemy import JSON, Column
from sqlmodel import Field, Session, SQLModel, col, select

from swarmatlas.store.models import utcnow


class RobustnessRow(SQLModel, table=True):
    """One robustness report of a discovery (``init_db`` creates the table in any folder)."""

    __tablename__ = "robustness_report"

    id: int | None = Field(default=None, primary_key=True)
    discovery_id: int = Field(index=True)
    key: str = Field(index=True)
    judge_version: str
    report: dict[str, Any] = Field(default_factory=dict, sa_column=Column(JSON, nullable=False))
    created_at: datetime = Field(default_factory=utcnow)


def robustness_key(run: dict[str, Any], representation: str, request: dict[str, Any]) -> str:
    """Content address (32 hex digits) of a discovery's run, a representation and a grid."""
    blob = json.dumps(
        [
            [repr(float(x)) for x in run["genome"]],
            int(run["seed"]),
            int(run["n_agents"]),
            int(run["steps"]),
            representation,
            request,
        ],
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


def judge_version(version: object) -> str:
    """A short name of the labelled examples that judged (``Examples.version`` of knowledge)."""
    return hashlib.sha256(json.dumps(version, default=str).encode()).hexdigest()[:16]


def save_robustness(
    db: Session, *, discovery_id: int, key: str, judge_version: str, report: dict[str, Any]
) -> RobustnessRow:
    """Store a report (one transaction); returns its row."""
    row = RobustnessRow(
        discovery_id=discovery_id, key=key, judge_version=judge_version, report=report
    )
    db.add(row)
    db.commit()
    db.refresh(row)
    return row


def find_robustness(db: Session, *, discovery_id: int, key: str) -> list[RobustnessRow]:
    """The discovery's reports of this grid, newest first."""
    rows = db.exec(
        select(RobustnessRow)
        .where(RobustnessRow.discovery_id == discovery_id, RobustnessRow.key == key)
        .order_by(col(RobustnessRow.id).desc())
    ).all()
    return list(rows)


def latest_robustness(db: Session, discovery_id: int) -> RobustnessRow | None:
    """The discovery's newest report (None when none was computed). ``row.report`` is the
    report's JSON (``swarmatlas.robustness.report_from_json`` reads it)."""
    return db.exec(
        select(RobustnessRow)
        .where(RobustnessRow.discovery_id == discovery_id)
        .order_by(col(RobustnessRow.id).desc())
        .limit(1)
    ).first()
