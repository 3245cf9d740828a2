"""Who am I (``GET /api/auth``), log in (the browser's token cookie) and log out. Public."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Request, Response
from pydantic import BaseModel, Field

from swarmatlas.api.auth import COOKIE, MAX_TOKEN, OptionalCallerDep, identify
from swarmatlas.api.deps import DbDep, StateDep
from swarmatlas.api.errors import responses
from swarmatlas.api.fields import Strict
from swarmatlas.store import studies as study_rows

router = APIRouter(tags=["auth"])

#: How long the browser keeps the cookie: a researcher's day, a participant's study.
ADMIN_COOKIE_S = 12 * 3600
PARTICIPANT_COOKIE_S = 30 * 24 * 3600


class AuthPublic(BaseModel):
    """Who the request is from, as far as the server can tell."""

    role: Literal["owner", "admin", "participant", "anonymous"] = Field(
        description="owner: single-user mode (no token needed); anonymous: a token is needed"
    )
    token_required: bool = Field(description="an admin token is configured")
    code: str | None = Field(default=None, description="a participant's code")
    study_id: int | None = None
    detail: str | None = Field(default=None, description="anonymous: why (e.g. a revoked link)")


class LoginRequest(Strict):
    token: Annotated[str, Field(min_length=1, max_length=MAX_TOKEN)] = Field(
        description="the admin token or a participant's token"
    )


def auth_public(state: StateDep, caller: OptionalCallerDep, detail: str | None) -> AuthPublic:
    required = state.admin_secret is not None
    if caller is None:
        return AuthPublic(role="anonymous", token_required=required, detail=detail)
    return AuthPublic(
        role=caller.role, token_required=required, code=caller.code, study_id=caller.study_id
    )


@router.get("/auth", response_model=AuthPublic)
def read_auth(request: Request, state: StateDep, caller: OptionalCallerDep) -> AuthPublic:
    """Whether a token is needed and whose this request's token is (reads only)."""
    return auth_public(state, caller, request.scope.get("swarmatlas.auth_error"))


@router.post(
    "/login",
    response_model=AuthPublic,
    responses=responses(401, 422, e401="the token is neither the admin token nor a valid link's"),
)
def login(
    body: LoginRequest, request: Request, response: Response, state: StateDep, db: DbDep
) -> AuthPublic:
    """Keep a token in the browser: an HttpOnly, SameSite=Strict cookie (no script and no other
    site's page can use it). A participant's first login marks them joined."""
    caller = identify(state, body.token)  # 401 when it is not a token of ours
    if caller.participant_id is not None:
        study_rows.mark_joined(db, participant_id=caller.participant_id)
    response.set_cookie(
        COOKIE,
        body.token,
        max_age=PARTICIPANT_COOKIE_S if caller.is_participant else ADMIN_COOKIE_S,
        path="/",
        httponly=True,
        samesite="strict",
        secure=request.url.scheme == "https",
    )
    return auth_public(state, caller, None)


@router.post("/logout", status_code=204, response_class=Response)
def logout() -> Response:
    """Forget the browser's token (its cookie)."""
    response = Response(status_code=204)
    response.delete_cookie(COOKIE, path="/", httponly=True, samesite="strict")
    return response
