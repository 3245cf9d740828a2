"""The kinds of error SwarmAtlas raises for a request it cannot honour.

Every layer below the API raises one of these (or a subclass named for its module); the API maps
each kind to one HTTP status in :mod:`swarmatlas.api.errors`, and the command line prints the
message and exits with code 2. (:class:`NotAuthenticatedError`, 401, is raised by the API's
access layer only.) The message is a sentence a person can act on: what was wrong,
and what is allowed.
"""

from __future__ import annotations


class SwarmAtlasError(Exception):
    """Base of the request errors below."""


class InvalidInputError(SwarmAtlasError, ValueError):
    """A value that is not allowed (HTTP 422). ``field`` names it when one field is to blame."""

    def __init__(self, message: str, *, field: str | None = None) -> None:
        super().__init__(message)
        self.field = field


class NotFoundError(SwarmAtlasError, LookupError):
    """An id or a name that does not exist (HTTP 404)."""

    def __str__(self) -> str:  # LookupError would quote the message
        return str(self.args[0]) if self.args else ""


class ConflictError(SwarmAtlasError):
    """A request the current state does not allow: an action this mode does not have, a name
    already taken, a session that failed (HTTP 409)."""


class NotAuthenticatedError(SwarmAtlasError):
    """A request without a valid token where one is needed (HTTP 401): no token, a wrong one,
    or a revoked participant link."""
