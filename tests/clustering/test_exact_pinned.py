"""The exact methods give the same bytes as before the large-archive variants existed.

The hashes and representatives below were computed with the clustering code of commit 1d18a7c
(before the scalable variants), on :func:`fixed_archive` with k = 20. A change here means the
paper-size results changed: that is a regression, not a test to update.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from swarmatlas.clustering import cluster, representatives
from tests.clustering.fixtures import fixed_archive

PINNED = {
    ("kmedoids", 0): (
        "68e169ab6ab987a7f009c912d431cd5ae9ca6c65214b837e95f0373f312ccbef",
        "0 19 191 95 342 318 228 102 57 264 51 78 445 54 167 43 206 440 225 246",
    ),
    ("kmedoids", 1): (
        "68e169ab6ab987a7f009c912d431cd5ae9ca6c65214b837e95f0373f312ccbef",
        "0 19 191 95 342 318 228 102 57 264 51 78 445 54 167 43 206 440 225 246",
    ),
    ("hierarchical", 0): (
        "095353095214af415109998324a582c7f0bd2c820fe70eafb1a5193d96cf3e99",
        "0 181 191 463 342 54 347 102 459 435 146 15 279 57 43 37 80 162 225 132",
    ),
    ("hierarchical", 1): (
        "095353095214af415109998324a582c7f0bd2c820fe70eafb1a5193d96cf3e99",
        "0 181 191 463 342 54 347 102 459 435 146 15 279 57 43 37 80 162 225 132",
    ),
    ("spectral", 0): (
        "0f0ad43b9b0b530f07762ec3b84b7dcb73381cb6fd287717dd09e17a79915d92",
        "228 65 175 463 342 229 54 102 276 355 39 310 445 331 262 264 53 198 63 167",
    ),
    ("spectral", 1): (
        "ac631cf2c64070e232b8d61d53a81c0f4b609647f57e2e192ae29f9e32b137ee",
        "228 65 175 463 342 229 54 102 57 355 39 310 445 331 262 264 53 198 63 167",
    ),
}


@pytest.mark.parametrize(("method", "seed"), sorted(PINNED))
def test_default_methods_give_the_pinned_labels_and_representatives(method, seed) -> None:
    x = fixed_archive()
    result = cluster(x, method, k=20, seed=seed)
    digest = hashlib.sha256(result.labels.astype("<i8").tobytes()).hexdigest()
    reps = " ".join(str(r.index) for r in representatives(x, result))
    assert (digest, reps) == PINNED[(method, seed)]
    if method == "kmedoids":
        assert result.medoids is not None and " ".join(map(str, result.medoids)) == reps
    assert np.unique(result.labels).size == 20
