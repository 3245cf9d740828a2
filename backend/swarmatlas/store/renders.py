"""Render specs: what a content-addressed render key stands for, so a missing file can be
re-rendered. Keyword-only access; errors from :mod:`swarmatlas.store.errors`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NotRequired, TypedDict

from sqlmodel import Session, col, select

from swarmatlas.store.errors import NotFoundError
from swarmatlas.store.models import RenderSpec, RenderUse


class RenderSpecFields(TypedDict):
    """One render spec to save: its key and the run and picture settings it stands for."""

    key: str
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    settings: dict[str, Any]
    model: NotRequired[str | None]  # model_column text; absent or None: the paper's


def save_render_specs(db: Session, *, specs: Sequence[RenderSpecFields]) -> int:
    """Save the specs whose keys are new, in one transaction (one query finds the known keys).

    Returns:
        How many rows were added.
    """
    keys = list(dict.fromkeys(str(s["key"]) for s in specs))
    if not keys:
        return 0
    known = set(db.exec(select(RenderSpec.key).where(col(RenderSpec.key).in_(keys))).all())
    added = 0
    for spec in specs:
        key = str(spec["key"])
        if key in known:
            continue
        known.add(key)
        db.add(
            RenderSpec(
                key=key,
                genome=[float(x) for x in spec["genome"]],
                seed=int(spec["seed"]),
                n_agents=int(spec["n_agents"]),
                steps=int(spec["steps"]),
                settings=dict(spec["settings"]),
                model=spec.get("model"),
            )
        )
        added += 1
    db.commit()
    return added


def get_render_spec(db: Session, *, key: str) -> RenderSpec:
    spec = db.get(RenderSpec, key)
    if spec is None:
        raise NotFoundError(f"render {key} does not exist")
    return spec


def record_render_uses(db: Session, *, session_id: int, keys: Sequence[str]) -> int:
    """Note that a session shows these renders (the ones not noted yet); returns how many."""
    wanted = list(dict.fromkeys(keys))
    if not wanted:
        return 0
    known = set(
        db.exec(
            select(RenderUse.key).where(
                RenderUse.session_id == session_id, col(RenderUse.key).in_(wanted)
            )
        ).all()
    )
    new = [k for k in wanted if k not in known]
    for key in new:
        db.add(RenderUse(key=key, session_id=session_id))
    if new:
        db.commit()
    return len(new)


def render_used_by(db: Session, *, key: str, session_ids: Sequence[int]) -> bool:
    """Whether one of these sessions shows the render ``key``."""
    if not session_ids:
        return False
    return (
        db.exec(
            select(RenderUse.key).where(
                RenderUse.key == key, col(RenderUse.session_id).in_(list(session_ids))
            )
        ).first()
        is not None
    )
