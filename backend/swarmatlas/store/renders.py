"""Render specs: what a content-addressed render key stands for, so a missing file can be
re-rendered. Keyword-only access; errors from :mod:`swarmatlas.store.errors`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, TypedDict

from sqlmodel import Session, col, select

from swarmatlas.store.errors import NotFoundError
from swarmatlas.store.models import RenderSpec


class RenderSpecFields(TypedDict):
    """One render spec to save: its key and the run and picture settings it stands for."""

    key: str
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    settings: dict[str, Any]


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
