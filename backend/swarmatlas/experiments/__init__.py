"""The paper's automated-discovery sweep (Table I): runs, clusterings, renders, sessions."""

from swarmatlas.experiments.driver import run_sweep
from swarmatlas.experiments.plan import REPRESENTATIONS, PlanError, RunSpec, SweepConfig

__all__ = ["REPRESENTATIONS", "PlanError", "RunSpec", "SweepConfig", "run_sweep"]
