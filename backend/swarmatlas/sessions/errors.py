"""Errors a session raises for a request it cannot honour; the API maps them to 4xx."""

from __future__ import annotations


class SessionError(ValueError):
    """A request that is invalid for this session (422) or not possible now (409)."""

    def __init__(self, message: str, *, status_code: int = 422) -> None:
        super().__init__(message)
        self.status_code = status_code


class UnavailableError(SessionError):
    """The operation needs an engine or a state that is not there yet (409)."""

    def __init__(self, message: str) -> None:
        super().__init__(message, status_code=409)
