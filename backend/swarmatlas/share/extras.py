"""What a report adds beside each discovery (the ``robustness/`` section).

**Hook for the robustness reports**: :func:`report_extras` is the one place a report asks for
them. It returns nothing until robustness reports are stored; then it returns each computed
report of the discovery (figure, JSON, CSV) as :class:`ReportExtra` files, which the report
writes under ``robustness/`` and links from the discovery's card.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from sqlmodel import Session


@dataclass(frozen=True)
class ReportExtra:
    """One file of a discovery's extras.

    Attributes:
        name: the file name, unique per discovery (e.g. ``"heatmap.png"``); written as
            ``robustness/discovery-<id>/<name>``.
        data: the file's bytes.
        title: what a person sees as the link (or the figure's caption).
        kind: ``"image"`` is shown inline, ``"file"`` linked.
    """

    name: str
    data: bytes
    title: str
    kind: Literal["image", "file"] = "file"


def report_extras(db: Session, discovery_id: int) -> list[ReportExtra]:
    """The robustness files computed for a discovery (none yet: nothing stores them so far)."""
    del db, discovery_id
    return []
