"""Behaviour vectors of runs, by content address (computed once, then read).

Keyword-only access. The key is :func:`vector_key` of (genome, seed, agents, steps,
representation); :func:`save_vectors` writes new keys in one transaction and never overwrites.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Mapping, Sequence
from contextlib import AbstractContextManager

from sqlalchemy.exc import IntegrityError
from sqlmodel import Session, col, select

from swarmatlas.store.models import BehaviourVector


def vector_key(
    genome: Sequence[float], seed: int, n_agents: int, steps: int, representation: str
) -> str:
    """The content address of a run's vector in a representation (32 hex digits)."""
    blob = json.dumps(
        [[repr(float(x)) for x in genome], int(seed), int(n_agents), int(steps), representation]
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


def get_vectors(db: Session, *, keys: Sequence[str]) -> dict[str, list[float]]:
    """The stored vectors of those keys that exist: key -> vector."""
    unique = list(dict.fromkeys(keys))
    if not unique:
        return {}
    rows = db.exec(select(BehaviourVector).where(col(BehaviourVector.key).in_(unique))).all()
    return {row.key: list(row.vector) for row in rows}


def save_vectors(
    db: Session, *, representation: str, vectors: Mapping[str, Sequence[float]]
) -> int:
    """Store the vectors of new keys (one transaction); returns how many rows were added."""
    known = set(get_vectors(db, keys=list(vectors)))
    added = 0
    for key, vector in vectors.items():
        if key in known:
            continue
        db.add(
            BehaviourVector(
                key=key, representation=representation, vector=[float(x) for x in vector]
            )
        )
        known.add(key)
        added += 1
    db.commit()
    return added


def save_vectors_racing(
    db: Callable[[], AbstractContextManager[Session]],
    *,
    representation: str,
    vectors: Mapping[str, Sequence[float]],
    tries: int = 3,
) -> bool:
    """:func:`save_vectors` in a session of its own from ``db()``, when another writer (a
    session of the same seed, the knowledge service) may be adding the same keys: a lost race
    is retried (the rows then exist). False: every try lost (they are computed again later)."""
    for _ in range(tries):
        try:
            with db() as session:
                save_vectors(session, representation=representation, vectors=vectors)
            return True
        except IntegrityError:
            continue
    return False
