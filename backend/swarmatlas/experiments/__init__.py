"""The paper's automated-discovery sweep (Table I): runs, clusterings, renders, sessions."""

from swarmatlas.experiments.plan import REPRESENTATIONS, PlanError, RunSpec, SweepConfig
from swarmatlas.experiments.sweep import run_sweep

__all__ = ["REPRESENTATIONS", "PlanError", "RunSpec", "SweepConfig", "run_sweep"]
