"""The store's errors, each one of SwarmAtlas's error kinds (:mod:`swarmatlas.errors`)."""

from __future__ import annotations

from swarmatlas.errors import ConflictError, InvalidInputError, NotFoundError

__all__ = [
    "FullError",
    "InUseError",
    "MissingLabelError",
    "NameTakenError",
    "NotFoundError",
    "StoreError",
]


class StoreError(InvalidInputError):
    """A request that the stored data does not allow (a label that is not there...)."""


class NameTakenError(ConflictError):
    """A name that is already taken (renaming a label to one the taxonomy has)."""


class FullError(ConflictError):
    """A taxonomy that holds as many labels as it may."""


class MissingLabelError(ConflictError):
    """A request body naming labels the taxonomy does not have (the path's taxonomy exists:
    the body does not fit its current state)."""


class InUseError(ConflictError):
    """Deleting something still in use (a label that discoveries carry)."""
