"""Participants: their links (a code and a secret token), their own taxonomy and order, and the
researcher's view of a study and its participants.

A token is 256 random bits (``secrets.token_urlsafe(32)``), handed out once inside the link and
stored only as its SHA-256: a stolen database reveals no working link. (A fast hash is enough
for a secret this long; password hashing is for guessable secrets.) A code is a pseudonym of 8
characters from an alphabet without look-alikes; it is not a secret.
"""

from __future__ import annotations

import hashlib
import secrets
import threading
from collections.abc import Sequence

from sqlmodel import Session

from swarmatlas.store import studies as rows
from swarmatlas.store import taxonomies
from swarmatlas.store.models import Participant, Participation, Study
from swarmatlas.studies.order import participant_order
from swarmatlas.studies.progress import condition_public, locate
from swarmatlas.studies.vocabulary import (
    ConditionPublic,
    ParticipantLink,
    ParticipantPublic,
    StudyPublic,
)

TOKEN_BYTES = 32
CODE_ALPHABET = "ABCDEFGHJKMNPQRSTVWXYZ23456789"  # no 0/O, 1/I/L, U/V pairs to misread
CODE_LENGTH = 8
#: At most this many participants are added by one request.
MAX_ADD = 200
#: Adding participants numbers them in turn: two requests at once must not take one number.
_ADDING = threading.Lock()


def new_token() -> str:
    """A fresh participant token: 256 random bits, URL-safe (43 characters)."""
    return secrets.token_urlsafe(TOKEN_BYTES)


def hash_token(token: str) -> str:
    """What the database keeps of a token (hex SHA-256)."""
    return hashlib.sha256(token.encode("utf-8", "surrogatepass")).hexdigest()


def new_code(taken: set[str]) -> str:
    """A code like ``K7Q2-MX9A`` not in ``taken``."""
    while True:
        raw = "".join(secrets.choice(CODE_ALPHABET) for _ in range(CODE_LENGTH))
        code = f"{raw[:4]}-{raw[4:]}"
        if code not in taken:
            return code


def join_url(base_url: str, code: str, token: str) -> str:
    """The link a participant opens: the token is in the fragment, which browsers never send
    to the server (so it stays out of access logs and Referer headers)."""
    return f"{base_url.rstrip('/')}/join/{code}#{token}"


def taxonomy_name(study: Study, code: str) -> str:
    return f"{study.name[:100]} · {code}"


def add_participants(
    db: Session, *, study: Study, count: int, base_url: str
) -> list[ParticipantLink]:
    """``count`` new participants (one transaction): each with a code, a token, the next row of
    the study's order and their own taxonomy starting with the study's labels."""
    if not 1 <= count <= MAX_ADD:
        raise ValueError(f"count must be in [1, {MAX_ADD}], got {count}")
    with _ADDING:
        return _add(db, study=study, count=count, base_url=base_url)


def _add(db: Session, *, study: Study, count: int, base_url: str) -> list[ParticipantLink]:
    assert study.id is not None
    start = rows.count_participants(db, study_id=study.id)
    taken = rows.study_codes(db, study_id=study.id)
    made: list[tuple[Participant, str]] = []
    for number in range(start, start + count):
        code = new_code(taken)
        taken.add(code)
        token = new_token()
        tax = taxonomies.create_taxonomy(
            db, name=taxonomy_name(study, code), labels=list(study.labels), commit=False
        )
        assert tax.id is not None
        row = rows.add_participant(
            db,
            study_id=study.id,
            number=number,
            code=code,
            token_hash=hash_token(token),
            order=participant_order(study.order, len(study.conditions), number),
            taxonomy_id=tax.id,
        )
        made.append((row, token))
    db.commit()
    out = []
    for row, token in made:
        db.refresh(row)
        assert row.id is not None
        out.append(
            ParticipantLink(
                participant_id=row.id,
                code=row.code,
                token=token,
                url=join_url(base_url, row.code, token),
            )
        )
    return out


def new_link(db: Session, *, study: Study, participant_id: int, base_url: str) -> ParticipantLink:
    """A new token for a participant who lost their link (or was revoked): the old one stops
    working, their work continues."""
    assert study.id is not None
    rows.get_participant(db, participant_id=participant_id, study_id=study.id)
    token = new_token()
    row = rows.set_token(db, participant_id=participant_id, token_hash=hash_token(token))
    return ParticipantLink(
        participant_id=participant_id,
        code=row.code,
        token=token,
        url=join_url(base_url, row.code, token),
    )


def participant_public(
    study: Study, participant: Participant, parts: Sequence[Participation]
) -> ParticipantPublic:
    place = locate(study, participant, parts)
    assert participant.id is not None
    done = sum(1 for p in range(len(participant.order)) if place.is_done(p))
    return ParticipantPublic(
        id=participant.id,
        study_id=participant.study_id,
        code=participant.code,
        number=participant.number,
        order=list(participant.order),
        created_at=rows.as_utc(participant.created_at),
        joined_at=None if participant.joined_at is None else rows.as_utc(participant.joined_at),
        revoked=participant.revoked_at is not None,
        revoked_at=None if participant.revoked_at is None else rows.as_utc(participant.revoked_at),
        stage=place.stage,
        position=place.position,
        done=done,
        total=len(participant.order),
        session_id=place.participation.session_id
        if place.stage == "working" and place.participation is not None
        else None,
    )


def list_participants_public(db: Session, *, study: Study) -> list[ParticipantPublic]:
    assert study.id is not None
    by_participant: dict[int, list[Participation]] = {}
    for part in rows.study_participations(db, study_id=study.id):
        by_participant.setdefault(part.participant_id, []).append(part)
    return [
        participant_public(study, p, by_participant.get(p.id or 0, []))
        for p in rows.list_participants(db, study_id=study.id)
    ]


def conditions_public(study: Study) -> list[ConditionPublic]:
    return [condition_public(i, c) for i, c in enumerate(study.conditions)]


def study_public(db: Session, study: Study) -> StudyPublic:
    people = list_participants_public(db, study=study)
    assert study.id is not None
    return StudyPublic(
        id=study.id,
        name=study.name,
        instructions=study.instructions,
        order=study.order,  # type: ignore[arg-type]
        conditions=conditions_public(study),
        labels=list(study.labels),
        show_gallery=study.show_gallery,
        own_suggestions=study.own_suggestions,
        created_at=rows.as_utc(study.created_at),
        participants=len(people),
        finished=sum(1 for p in people if p.stage == "done"),
    )
