"""Learning from the person's labels: suggestions, a learned metric, what to show next.

Pure functions on arrays (numpy and scikit-learn, no torch); the sessions supply the vectors.
"""

from swarmatlas.learning.choose import boring_mask, most_novel, new_to_you
from swarmatlas.learning.metric import Metric, fit_metric, identity_metric
from swarmatlas.learning.suggest import LabelModel, Scale, fit_label_model, pairwise

__all__ = [
    "LabelModel",
    "Metric",
    "Scale",
    "boring_mask",
    "fit_label_model",
    "fit_metric",
    "identity_metric",
    "most_novel",
    "new_to_you",
    "pairwise",
]
