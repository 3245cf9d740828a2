"""A robustness report: per condition, the share of runs that keep the behaviour, with its
95 % Wilson interval; JSON and CSV out.

JSON layout (``format: "swarmatlas-robustness"``, version 1)::

    {"format", "version", "discovery": {"id", "genome", "seed", "n_agents", "steps", "label"},
     "representation", "request": {seeds, sizes, noise, gain_spreads, delays},
     "judge": {"rule", "label", "reason", "labels", "threshold"}, "nominal_same": bool,
     "conditions": [{"n_agents", "false_positive", "false_negative", "gain_spread", "delay",
                     "runs", "same", "share", "low", "high"}, ...],
     "vectors": [[[D floats] x S] x C], "seconds": float}

``vectors`` keep every run's behaviour vector, so a changed taxonomy can judge them again
without running anything (:func:`rejudge`).
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.robustness.conditions import Condition, RobustnessRequest, wilson_interval
from swarmatlas.robustness.judge import Judge

REPORT_FORMAT = "swarmatlas-robustness"
REPORT_VERSION = 1
CSV_COLUMNS = (
    "n_agents",
    "false_positive",
    "false_negative",
    "gain_spread",
    "delay",
    "runs",
    "same",
    "share",
    "low",
    "high",
    "rule",
    "label",
)


@dataclass(frozen=True)
class ConditionResult:
    """One condition's runs: ``same`` of ``runs`` kept the behaviour; [low, high] is the 95 %
    Wilson interval of ``share = same / runs``."""

    condition: Condition
    runs: int
    same: int
    share: float
    low: float
    high: float

    def to_json(self) -> dict[str, Any]:
        return {
            **self.condition.to_json(),
            "runs": self.runs,
            "same": self.same,
            "share": self.share,
            "low": self.low,
            "high": self.high,
        }


@dataclass(frozen=True)
class RobustnessReport:
    """What :func:`swarmatlas.robustness.robustness` returns.

    Attributes:
        discovery: ``{"id", "genome", "seed", "n_agents", "steps", "label"}`` of the run judged.
        representation: the representation the judge compares runs in.
        request: the grid; judge: how "same behaviour" was decided (``Judge.to_json()``).
        nominal_same: whether the judge says the discovery's own run keeps its behaviour.
        results: one :class:`ConditionResult` per ``request.conditions``, in order.
        vectors: ``(C, S, D) float64`` every run's behaviour vector.
        seconds: wall-clock cost of the report.
    """

    discovery: dict[str, Any]
    representation: str
    request: RobustnessRequest
    judge: dict[str, Any]
    nominal_same: bool
    results: tuple[ConditionResult, ...]
    vectors: np.ndarray
    seconds: float = 0.0

    def to_json(self) -> dict[str, Any]:
        return {
            "format": REPORT_FORMAT,
            "version": REPORT_VERSION,
            "discovery": dict(self.discovery),
            "representation": self.representation,
            "request": self.request.to_json(),
            "judge": dict(self.judge),
            "nominal_same": self.nominal_same,
            "conditions": [r.to_json() for r in self.results],
            "vectors": self.vectors.tolist(),
            "seconds": self.seconds,
        }

    def to_csv(self) -> str:
        """One row per condition (:data:`CSV_COLUMNS`)."""
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(CSV_COLUMNS)
        for r in self.results:
            row = {**r.to_json(), "rule": self.judge["rule"], "label": self.judge["label"]}
            writer.writerow([row[c] for c in CSV_COLUMNS])
        return out.getvalue()

    def _repr_html_(self) -> str:
        """Jupyter shows the report as its heat map (an inline ``<svg>``) and the judge."""
        from html import escape

        from swarmatlas.robustness.figure import heat_map_svg  # the figure imports this module

        return f"<div><p>{escape(str(self.judge['reason']))}</p>{heat_map_svg(self)}</div>"

    def table(self) -> str:
        """A plain-text table for the terminal."""
        lines = [
            f"judge: {self.judge['reason']}",
            "    N    fp    fn  gain delay  same/runs  share  95% CI",
        ]
        for r in self.results:
            c = r.condition
            lines.append(
                f"{c.n_agents:5d} {c.false_positive:5.2f} {c.false_negative:5.2f} "
                f"{c.gain_spread:5.2f} {c.delay:5d} {r.same:5d}/{r.runs:<4d} {r.share:6.2f}  "
                f"[{r.low:.2f}, {r.high:.2f}]"
            )
        return "\n".join(lines)


def summarise(
    judge: Judge,
    request: RobustnessRequest,
    vectors: np.ndarray,
    *,
    discovery: dict[str, Any],
    representation: str,
    seconds: float = 0.0,
) -> RobustnessReport:
    """Judge every run of ``vectors (C, S, D)`` and count per condition."""
    results = []
    for cond, block in zip(request.conditions, vectors, strict=True):
        same = int(judge.same(block).sum())
        runs = int(block.shape[0])
        low, high = wilson_interval(same, runs)
        results.append(ConditionResult(cond, runs, same, same / runs, low, high))
    return RobustnessReport(
        discovery=dict(discovery),
        representation=representation,
        request=request,
        judge=judge.to_json(),
        nominal_same=bool(judge.same(judge.nominal[None, :])[0]),
        results=tuple(results),
        vectors=np.asarray(vectors, dtype=np.float64),
        seconds=float(seconds),
    )


def rejudge(report: RobustnessReport, judge: Judge) -> RobustnessReport:
    """The same runs judged by another judge (the taxonomy changed); nothing is simulated."""
    again = summarise(
        judge,
        report.request,
        report.vectors,
        discovery=report.discovery,
        representation=report.representation,
    )
    return replace(again, seconds=report.seconds)


def report_from_json(data: Any) -> RobustnessReport:
    """Read :meth:`RobustnessReport.to_json` back (a stored report)."""
    if not isinstance(data, dict) or data.get("format") != REPORT_FORMAT:
        raise InvalidInputError(f"not a robustness report (format {REPORT_FORMAT!r} expected)")
    if int(data.get("version", 0)) > REPORT_VERSION:
        raise InvalidInputError(
            f"robustness report version {data['version']} is newer than this SwarmAtlas reads "
            f"({REPORT_VERSION}); upgrade SwarmAtlas"
        )
    request = RobustnessRequest.from_json(data["request"])
    keys = {f for f in Condition.__dataclass_fields__}
    results = tuple(
        ConditionResult(
            Condition(**{k: c[k] for k in keys}),
            int(c["runs"]),
            int(c["same"]),
            float(c["share"]),
            float(c["low"]),
            float(c["high"]),
        )
        for c in data["conditions"]
    )
    return RobustnessReport(
        discovery=dict(data["discovery"]),
        representation=str(data["representation"]),
        request=request,
        judge=dict(data["judge"]),
        nominal_same=bool(data["nominal_same"]),
        results=results,
        vectors=np.asarray(data["vectors"], dtype=np.float64),
        seconds=float(data.get("seconds", 0.0)),
    )


__all__ = ["ConditionResult", "RobustnessReport", "rejudge", "report_from_json", "summarise"]
