"""Robustness: will a discovered behaviour survive other seeds, swarm sizes, sensor noise,
per-robot wheel gains and actuation delay? See ``docs/robustness.md``."""

from swarmatlas.robustness.conditions import (
    LIMITS,
    Condition,
    NoiseLevel,
    RobustnessLimits,
    RobustnessRequest,
    check_request,
    wilson_interval,
)
from swarmatlas.robustness.evaluate import LabelledRun, gallery_taxonomy, robustness, taxonomy_runs
from swarmatlas.robustness.figure import heat_map_svg
from swarmatlas.robustness.judge import Judge, make_judge
from swarmatlas.robustness.report import ConditionResult, RobustnessReport, report_from_json

__all__ = [
    "LIMITS",
    "Condition",
    "ConditionResult",
    "Judge",
    "LabelledRun",
    "NoiseLevel",
    "RobustnessLimits",
    "RobustnessReport",
    "RobustnessRequest",
    "check_request",
    "gallery_taxonomy",
    "heat_map_svg",
    "make_judge",
    "report_from_json",
    "robustness",
    "taxonomy_runs",
    "wilson_interval",
]
