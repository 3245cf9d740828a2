"""Settings of the server (``SWARMATLAS_*`` environment variables) and the documented limits.

Nothing here builds an engine or a pool: :func:`swarmatlas.api.app.create_app` does that from a
:class:`Settings` instance, so tests can pass their own.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from swarmatlas.genome import MAX_AGENTS, MAX_STEPS


@dataclass(frozen=True)
class Limits:
    """Every bound the API enforces, in one place (documented in the README and OpenAPI)."""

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

    @field_validator("resnet_weights", "learned_weights", mode="before")
    @classmethod
    def _empty_is_unset(cls, value: object) -> object:
        return None if value == "" else value

    @field_validator("dask_scheduler", mode="before")
    @classmethod
    def _scheduler(cls, value: object) -> object:
        if value is None or (isinstance(value, str) and not value.strip()):
            return None
        return check_scheduler(value) if isinstance(value, str) else value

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

    def weights_environ(self) -> dict[str, str]:
        """The weights settings that are set, as the environment variables the representation
        modules (and the spawned workers) read: ``{"SWARMATLAS_RESNET_WEIGHTS": "/abs/path"}``."""
        pairs = (
            ("SWARMATLAS_RESNET_WEIGHTS", self.resnet_weights),
            ("SWARMATLAS_LEARNED_WEIGHTS", self.learned_weights),
        )
        return {name: str(path.resolve()) for name, path in pairs if path is not None}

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
