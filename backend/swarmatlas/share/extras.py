"""What a report adds beside each discovery (the ``robustness/`` section).

:func:`report_extras` is the one place a report asks for them: the latest robustness report
stored for the discovery (``store.robustness.latest_robustness``), as its heat map (SVG, shown
inline), its JSON and its CSV, which the report writes under ``robustness/`` and links from the
discovery's card. A discovery whose robustness was never computed has none.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Literal

from sqlmodel import Session

from swarmatlas.robustness import heat_map_svg, report_from_json
from swarmatlas.store.robustness import latest_robustness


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
    """The robustness files computed for a discovery: ``[]`` when none was computed."""
    row = latest_robustness(db, discovery_id)
    if row is None:
        return []
    report = report_from_json(row.report)
    return [
        ReportExtra(
            "robustness.svg",
            heat_map_svg(report).encode(),
            "Robustness: the share of runs that keep the behaviour, per condition",
            "image",
        ),
        ReportExtra("robustness.json", json.dumps(row.report, indent=1).encode(), "JSON"),
        ReportExtra("robustness.csv", report.to_csv().encode(), "CSV"),
    ]
