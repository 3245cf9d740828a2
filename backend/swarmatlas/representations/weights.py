"""Which weights files the learned representations use: a value, never the process environment.

A server's :class:`~swarmatlas.config.Settings` (or a CLI command, at its start) turns its
settings into one :class:`WeightFiles`; it travels with every call that builds a
representation, across processes too (it is a small frozen, picklable dataclass), so two
servers in one process, or a worker serving both, never see each other's files.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

RESNET_ENV = "SWARMATLAS_RESNET_WEIGHTS"
LEARNED_ENV = "SWARMATLAS_LEARNED_WEIGHTS"
SSL_ENV = "SWARMATLAS_SSL_WEIGHTS"


def _path(value: str | os.PathLike[str] | None) -> str | None:
    if value is None or str(value) == "":
        return None
    return str(Path(value).resolve())


@dataclass(frozen=True)
class WeightFiles:
    """Absolute paths of the weights files; ``None``: the shipped file (learned, ssl) or none
    (resnet, which ships no weights).

    Attributes:
        resnet: a torchvision ResNet18 state-dict file (``.pth``).
        learned: the learned embedding's weights (``.npz``).
        ssl: both self-supervised networks' weights (``.npz``).
    """

    resnet: str | None = None
    learned: str | None = None
    ssl: str | None = None

    @classmethod
    def of(
        cls,
        *,
        resnet: str | os.PathLike[str] | None = None,
        learned: str | os.PathLike[str] | None = None,
        ssl: str | os.PathLike[str] | None = None,
    ) -> WeightFiles:
        """Paths made absolute (a worker may run in another folder); empty means unset."""
        return cls(_path(resnet), _path(learned), _path(ssl))

    @classmethod
    def from_environ(cls, environ: Mapping[str, str] | None = None) -> WeightFiles:
        """``$SWARMATLAS_RESNET_WEIGHTS``, ``$SWARMATLAS_LEARNED_WEIGHTS`` and
        ``$SWARMATLAS_SSL_WEIGHTS``: read once, where a command starts (the edge)."""
        env = os.environ if environ is None else environ
        return cls.of(
            resnet=env.get(RESNET_ENV), learned=env.get(LEARNED_ENV), ssl=env.get(SSL_ENV)
        )


#: The shipped learned and ssl weights, no ResNet18 file.
DEFAULT_WEIGHTS = WeightFiles()
