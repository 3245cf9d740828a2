"""Settings of the server (``SWARMATLAS_*`` environment variables) and the documented limits.

Nothing here builds an engine or a pool: :func:`swarmatlas.api.app.create_app` does that from a
:class:`Settings` instance, so tests can pass their own.
"""

from __future__ import annotations

import ipaddress
import os
import re
import stat
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from swarmatlas.genome import MAX_AGENTS, MAX_STEPS

if TYPE_CHECKING:
    from swarmatlas.representations.weights import WeightFiles


@dataclass(frozen=True)
class Limits:
    """Every bound the API enforces, in one place (docs/reference/rest-api.md and OpenAPI)."""

    population: tuple[int, int] = (2, 1000)
    generations: tuple[int, int] = (1, 500)
    steps: tuple[int, int] = (1, MAX_STEPS)
    agents: tuple[int, int] = (2, MAX_AGENTS)
    k: tuple[int, int] = (2, 100)
    samples: tuple[int, int] = (1, 100_000)
    novelty_k: tuple[int, int] = (1, 100)
    seed: tuple[int, int] = (0, 2**32 - 1)
    lookahead: tuple[int, int] = (0, 5)
    page_size: tuple[int, int] = (1, 64)
    top: tuple[int, int] = (1, 20)
    label_length: int = 80
    note_length: int = 2000
    name_length: int = 120
    labels_per_taxonomy: int = 500


LIMITS = Limits()

#: The 23 behaviours of the paper's website (reference spec §12.5) plus "Random".
PAPER_LABELS: tuple[str, ...] = (
    "Nested Cycles",
    "Eye",
    "Flower",
    "Spiral",
    "Nucleus",
    "Flail",
    "Containment",
    "Dipole",
    "Snake",
    "Hurricane",
    "Geometric Warp",
    "Perimeter",
    "Milling + Disp.",
    "Aggregation + Disp.",
    "Cyclic + Disp.",
    "Segments",
    "Site Traversal",
    "Mill-Followers",
    "Aggregation",
    "Dispersal",
    "Cyclic Pursuit",
    "Wall-Following",
    "Milling",
    "Random",
)

_SCHEDULER = re.compile(r"(?:local:[1-9][0-9]{0,2}|(?:tcp|tls|ws|wss)://[^\s/:]+(?::[0-9]{1,5})?)")


def check_scheduler(text: str) -> str:
    """A Dask scheduler choice: ``tcp://HOST:PORT`` (or tls://, ws://, wss://) of a running
    scheduler, or ``local:N`` for a LocalCluster of N worker processes; returned stripped."""
    value = text.strip()
    if not _SCHEDULER.fullmatch(value):
        raise ValueError(
            "the Dask scheduler is tcp://HOST:PORT (a running `dask scheduler`) or local:N "
            f"(a LocalCluster of N worker processes, 1 <= N <= 999), got {text!r}"
        )
    return value


#: The shortest admin token accepted (a guessable word is not a token).
MIN_ADMIN_TOKEN = 16
#: Host names every server answers to: the loopback ones.
LOOPBACK_NAMES: tuple[str, ...] = ("localhost", "127.0.0.1", "::1")


class AdminTokenError(ValueError):
    """The admin token setting cannot be used (the message says why and what to do)."""


def is_loopback(host: str) -> bool:
    """Whether binding ``host`` keeps the server on this machine (127.0.0.0/8, ::1, localhost)."""
    name = host.strip().strip("[]").lower()
    if name == "localhost":
        return True
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False  # a host name may resolve to any address


def read_token_file(path: Path) -> str:
    """The token in ``path``, which must be a regular file only its owner can read.

    Raises:
        AdminTokenError: missing, not a file, not owned by this user, readable or writable by
            others, or holding too short a token.
    """
    try:
        info = path.stat()
    except OSError as exc:
        raise AdminTokenError(f"admin token file {path}: {exc.strerror or exc}") from None
    if not stat.S_ISREG(info.st_mode):
        raise AdminTokenError(f"admin token file {path} is not a regular file")
    if hasattr(os, "getuid") and info.st_uid != os.getuid():
        raise AdminTokenError(f"admin token file {path} is not owned by the user running this")
    if info.st_mode & 0o077:
        raise AdminTokenError(
            f"admin token file {path} can be read or changed by others "
            f"(mode {stat.S_IMODE(info.st_mode):o}); make it owner-only: chmod 600 {path}"
        )
    return path.read_text(encoding="utf-8").strip()


def check_token(token: str, *, where: str) -> str:
    if len(token) < MIN_ADMIN_TOKEN:
        raise AdminTokenError(
            f"{where} must be at least {MIN_ADMIN_TOKEN} characters; make one with "
            "python -c 'import secrets; print(secrets.token_urlsafe(32))'"
        )
    return token


def _comma_list(value: object) -> object:
    if isinstance(value, str):
        return [part.strip() for part in value.split(",") if part.strip()]
    return value


class Settings(BaseSettings):
    """Server settings; each field can be set as ``SWARMATLAS_<FIELD>``, e.g. SWARMATLAS_PORT."""

    model_config = SettingsConfigDict(env_prefix="SWARMATLAS_", extra="ignore")

    data_dir: Path = Field(default=Path("data"), description="folder for the database and renders")
    database_url: str | None = Field(
        default=None, description="SQLAlchemy URL; default sqlite:///<data_dir>/swarmatlas.db"
    )
    workers: int = Field(default=2, ge=0, le=64, description="worker processes; 0 = in-process")
    dask_scheduler: str | None = Field(
        default=None,
        description="Dask scheduler (tcp://HOST:PORT or local:N) for searches running ahead; "
        "renders and interactive simulations stay in the local workers",
    )
    host: str = "127.0.0.1"
    port: int = Field(default=8000, ge=0, le=65535)
    render_size: int = Field(default=300, ge=32, le=1000, description="GIF/PNG side in pixels")
    render_frame_every: int = Field(default=10, ge=1, le=1000, description="ticks per GIF frame")
    hil_ns_lookahead: int = Field(
        default=2, ge=0, le=5, description="HIL-NS generations computed ahead of the person"
    )
    background_searches: int = Field(
        default=2,
        ge=1,
        le=64,
        description="background searches (HIL-NS running ahead, Automated archives) computing "
        "at once; the others wait their turn (a generation a person waits for never waits)",
    )
    static_dir: Path | None = Field(
        default=None, description="built frontend; default the package's static/ folder"
    )
    resume_sessions: bool = Field(
        default=True, description="resume unfinished sessions at start-up"
    )
    resnet_weights: Path | None = Field(
        default=None,
        description="torchvision ResNet18 state-dict file; the resnet representations need it",
    )
    learned_weights: Path | None = Field(
        default=None, description="learned-embedding weights (.npz); default the shipped file"
    )
    ssl_weights: Path | None = Field(
        default=None, description="ssl-embedding weights (.npz); default the shipped file"
    )

    admin_token: SecretStr | None = Field(
        default=None,
        description="the researcher's token (SWARMATLAS_ADMIN_TOKEN); with one, every route but "
        "a participant's own needs it, and studies can be run",
    )
    admin_token_file: Path | None = Field(
        default=None, description="a file holding the admin token, readable by its owner only"
    )
    allowed_hosts: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="host names (comma-separated) the server answers to besides the loopback "
        "names, the bound address and public_url's host; * answers any (no DNS-rebinding check)",
    )
    cors_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="origins (comma-separated) other sites' pages may call the API from; "
        "default none (CORS off)",
    )
    public_url: str | None = Field(
        default=None,
        description="the address participants open (e.g. http://lab-pc.local:8000); their links "
        "start with it; default the address a request came to",
    )
    published_on_loopback: bool = Field(
        default=False,
        description="the one opt-out of the no-token rule: the server binds a non-loopback "
        "address only inside a container whose port is published on 127.0.0.1 (docker-compose)",
    )
    max_request_bytes: int = Field(
        default=16 * 2**20, ge=1024, le=2**30, description="largest request body accepted"
    )

    @field_validator(
        "resnet_weights", "learned_weights", "ssl_weights", "admin_token_file", mode="before"
    )
    @classmethod
    def _empty_is_unset(cls, value: object) -> object:
        return None if value == "" else value

    @field_validator("dask_scheduler", mode="before")
    @classmethod
    def _scheduler(cls, value: object) -> object:
        if value is None or (isinstance(value, str) and not value.strip()):
            return None
        return check_scheduler(value) if isinstance(value, str) else value

    @field_validator("admin_token", mode="before")
    @classmethod
    def _empty_token_is_unset(cls, value: object) -> object:
        return None if value == "" else value

    @field_validator("allowed_hosts", "cors_origins", mode="before")
    @classmethod
    def _split(cls, value: object) -> object:
        return _comma_list(value)

    def admin_secret(self) -> str | None:
        """The admin token, from ``admin_token`` or ``admin_token_file`` (None: single-user).

        Raises:
            AdminTokenError: both are set, the file is not owner-only, or the token is short.
        """
        if self.admin_token is not None and self.admin_token_file is not None:
            raise AdminTokenError("set SWARMATLAS_ADMIN_TOKEN or an admin token file, not both")
        if self.admin_token is not None:
            return check_token(self.admin_token.get_secret_value().strip(), where="the admin token")
        if self.admin_token_file is not None:
            token = read_token_file(self.admin_token_file)
            return check_token(token, where=f"the token in {self.admin_token_file}")
        return None

    def served_hosts(self) -> set[str] | None:
        """The host names requests may name (Host header, without port); None: any."""
        if "*" in self.allowed_hosts:
            return None
        names = {*LOOPBACK_NAMES, *(h.lower().strip("[]") for h in self.allowed_hosts)}
        bound = self.host.strip("[]").lower()
        if bound not in {"0.0.0.0", "::", ""}:
            names.add(bound)
        else:  # every interface: the machine's own name is one a lab would use
            import socket

            machine = socket.gethostname().lower()
            names.update({machine, f"{machine}.local"})
        if self.public_url:
            from urllib.parse import urlsplit

            public = urlsplit(self.public_url).hostname
            if public:
                names.add(public.lower())
        return names

    @property
    def db_url(self) -> str:
        """The database URL actually used."""
        if self.database_url:
            return self.database_url
        return f"sqlite:///{(self.data_dir / 'swarmatlas.db').resolve()}"

    @property
    def renders_dir(self) -> Path:
        """Content-addressed render files live here."""
        return self.data_dir / "renders"

    def weight_files(self) -> WeightFiles:
        """The weights files this server's representations are built from (absolute paths,
        handed to its pools and their workers as a value)."""
        from swarmatlas.representations.weights import WeightFiles

        return WeightFiles.of(
            resnet=self.resnet_weights, learned=self.learned_weights, ssl=self.ssl_weights
        )

    @property
    def frontend_dir(self) -> Path:
        """Where the built frontend is served from."""
        if self.static_dir is not None:
            return self.static_dir
        return Path(__file__).parent / "static"


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """Settings from the environment, read once per process."""
    return Settings()
