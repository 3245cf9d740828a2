"""Guided discovery: which explored swarms to show a person next, and why.

Pure (numpy and scikit-learn only). Every input is a point in one space: behaviour vectors
standardised by the session's scale and, once the person has labels, mapped by the metric learned
from them. The session (``sessions/guided.py``) owns the pool of explored swarms and what the
person did; this module only chooses and explains.

- :func:`fit_interest` fits the interest model: a kernel vote of what the person saved (a real
  label) against what they passed over or marked "Random".
- :func:`choose_round` picks ``n`` members of the pool greedily: typical members of dense regions
  (a member's density rank; not extremes) far from everything the person has seen (at the region
  scale ``r``), weighted by the interest model; with a ``focus`` ("more like this") only near it.

What a session caches (per explored block; all again when the space changes, e.g. a new learned
metric): ``ref = reference_sample(first pool, seed=)`` once, then ``member_density(block, ref)``
for each new block (row i depends only on member i and ``ref``), appended into
``PreparedPool(density, region_scale(ref))``, passed as ``choose_round(..., prepared=)``. A round
then costs two matrix products of the pool against what was seen and judged (about 100 ms of one
core for 50,000 x 32 with 150 seen, and about as much for ``InterestModel.predict``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from swarmatlas.learning.suggest import pairwise
from swarmatlas.rng import Purpose, derive_rng

#: Why a tile is shown: the centre of a region far from everything the person has seen.
REASON_UNEXPLORED = "unexplored"
#: Near a behaviour the person saved and asked more of ("more like this").
REASON_NEAR_SAVED = "near-saved"
#: The interest model rates it more likely than most to interest this person.
REASON_INTEREST = "interest"
REASONS: tuple[str, ...] = (REASON_UNEXPLORED, REASON_NEAR_SAVED, REASON_INTEREST)

#: Neighbours that define a member's local density.
DENSITY_NEIGHBOURS = 10
#: Densities are measured against a seeded reference subsample of at most this many members.
DENSITY_SAMPLE = 4000
#: The region scale ``r`` in neighbour distances (see :class:`PreparedPool`); of 0.5-16 measured
#: with three simulated people (``benchmarks/bench_guided_offline.py``), 8 and above were best
#: (above 12 the picks no longer change: the distance term is then ``(d / r)**2``).
REGION_FACTOR = 8.0
#: How strongly typical (dense) members are preferred over sparse ones (0: not at all).
TYPICAL_POWER = 1.0
#: Around a focus ("more like this") picks stay within about this many neighbour spacings
#: (``r / REGION_FACTOR``) of it.
FOCUS_SCALE = 2.0
#: The interest model's kernel width, in the judged swarms' median nearest-neighbour spacing
#: (4 measured a little better than 1 and 2 for the three simulated people).
INTEREST_BANDWIDTH = 4.0
#: Votes of 0.5 every point gets before any judgement (regions nobody judged stay at 0.5).
INTEREST_PRIOR = 1.0


@dataclass(frozen=True)
class Pick:
    """One chosen pool member: its row, why it is shown (one of :data:`REASONS`), a sentence
    for the person, and the score it won with."""

    index: int
    reason: str
    detail: str
    score: float


@dataclass(frozen=True)
class InterestModel:
    """A kernel estimate of how likely a swarm is to interest this person.

    ``predict(points (P, D)) -> (P,)`` in (0, 1): every judged swarm votes 1 (saved with a
    label) or 0 (passed over, or marked "Random") with weight ``exp(-(d / bandwidth)**2 / 2)``,
    plus :data:`INTEREST_PRIOR` votes of 0.5, so regions like what was passed over go down,
    neighbours of saves go up and regions nobody judged stay at 0.5. (A linear classifier was
    measured worse: it raises a whole half-space around the first saves, which is where their
    duplicates are.) Refit from the judged swarms, it is the same bytes: nothing else to keep.
    """

    points: np.ndarray  # (N, D) the judged swarms
    votes: np.ndarray  # (N,) 1.0 interesting, 0.0 not
    bandwidth: float

    def predict(self, points: np.ndarray) -> np.ndarray:
        p = np.asarray(points, dtype=np.float64)
        out = np.empty(len(p))
        q_sq = (self.points * self.points).sum(axis=1)
        for a in range(0, len(p), 8192):  # bounded memory: 8192 x N at a time
            x = p[a : a + 8192]
            d2 = np.maximum((x * x).sum(axis=1)[:, None] + q_sq - 2.0 * (x @ self.points.T), 0)
            w = np.exp(-0.5 * d2 / self.bandwidth**2)
            out[a : a + 8192] = (0.5 * INTEREST_PRIOR + w @ self.votes) / (
                INTEREST_PRIOR + w.sum(axis=1)
            )
        return out


def fit_interest(points: np.ndarray, interesting: np.ndarray, *, seed: int) -> InterestModel | None:
    """Fit the interest model on what the person judged.

    Args:
        points: ``(N, D)`` the judged swarms.
        interesting: ``(N,)`` bool, True for a save with a real label.
        seed: kept for the contract (the fit draws nothing).

    Returns None until two swarms were judged (no spacing to set the kernel width).
    """
    del seed
    p = np.asarray(points, dtype=np.float64)
    y = np.asarray(interesting, dtype=bool)
    if len(p) < 2:
        return None
    spacing = float(np.median(_nearest_other(p)))
    width = INTEREST_BANDWIDTH * (spacing if spacing > 0 else 1.0)
    return InterestModel(p.copy(), y.astype(np.float64), width)


def _nearest_other(p: np.ndarray) -> np.ndarray:
    """``(N,)`` each row's distance to the nearest other row."""
    d = pairwise(p, p)
    np.fill_diagonal(d, np.inf)
    return d.min(axis=1)


@dataclass(frozen=True)
class PreparedPool:
    """Per-member quantities of a pool, computed once per explored block (and again when the
    space changes, e.g. a new learned metric), so a round costs only the greedy picks.

    Attributes:
        density: ``(P,)`` each member's log density: minus the log of its mean distance to its
            :data:`DENSITY_NEIGHBOURS` nearest members of the reference (a member itself in the
            reference is skipped). Per member: a new block's members are measured against the
            same reference and appended (:func:`member_density`).
        scale: the region scale ``r``: :data:`REGION_FACTOR` x the reference's median distance
            to its :data:`DENSITY_NEIGHBOURS`-th neighbour; picks closer than about ``r`` to a
            seen point look like it.
    """

    density: np.ndarray
    scale: float


def reference_sample(points: np.ndarray, *, seed: int) -> np.ndarray:
    """``(min(P, DENSITY_SAMPLE), D)`` a seeded subsample of the pool that densities are
    measured against (keep it fixed for a session's blocks)."""
    p = np.asarray(points, dtype=np.float64)
    if len(p) <= DENSITY_SAMPLE:
        return p
    rows = derive_rng(seed, Purpose.GUIDED_DENSITY_REFERENCE).choice(
        len(p), DENSITY_SAMPLE, replace=False
    )
    return p[np.sort(rows)]


def member_density(points: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``(P,)`` log density of each point against ``reference (R, D)`` (see
    :class:`PreparedPool`); a distance of exactly 0 (the point itself, or a twin) is skipped.
    Row i depends only on point i and the reference, so blocks can be computed apart."""
    p = np.asarray(points, dtype=np.float64)
    ref = np.asarray(reference, dtype=np.float64)
    if len(p) == 0 or len(ref) == 0:
        return np.zeros(len(p))
    k = min(DENSITY_NEIGHBOURS + 1, len(ref))
    dist = _knn_distances(p, ref, k)
    own = dist[:, 0] <= 1e-12  # the point itself (or a twin) is not its own neighbour
    kept = np.where(own[:, None], np.roll(dist, -1, axis=1), dist)[:, : max(k - 1, 1)]
    return -np.log(kept.mean(axis=1) + 1e-12)


def _knn_distances(p: np.ndarray, ref: np.ndarray, k: int) -> np.ndarray:
    """``(P, k)`` distances of each point to its ``k`` nearest reference rows, nearest first
    (brute force, 1024 points per matrix product: faster than a tree in 15-32 dims)."""
    ref_sq = (ref * ref).sum(axis=1)
    dist = np.empty((len(p), k))
    for a in range(0, len(p), 1024):
        x = p[a : a + 1024]
        d2 = (x * x).sum(axis=1)[:, None] + ref_sq[None, :] - 2.0 * (x @ ref.T)
        dist[a : a + 1024] = np.sqrt(np.maximum(_k_smallest(d2, k), 0.0))
    return dist


@njit(cache=True)
def _k_smallest(d2: np.ndarray, k: int) -> np.ndarray:  # pragma: no cover - compiled
    """``(n, k)`` the ``k`` smallest values of each row of ``d2 (n, m)``, ascending (``k <=
    m``): one pass with a sorted buffer, 4-5x faster than ``argpartition`` and a sort, and the
    same values (the k smallest of a row are one multiset, whichever of equal values is kept)."""
    n, m = d2.shape
    out = np.empty((n, k))
    for i in range(n):
        buf = np.full(k, np.inf)
        for j in range(m):
            v = d2[i, j]
            if v < buf[k - 1]:
                pos = k - 1
                while pos > 0 and buf[pos - 1] > v:
                    buf[pos] = buf[pos - 1]
                    pos -= 1
                buf[pos] = v
        out[i] = buf
    return out


def warm_up() -> None:
    """Load what a Guided round needs before it is asked for: :func:`_k_smallest` from numba's
    cache (compiled when the cache is cold: a few seconds, once per install) and scikit-learn's
    NCA, which the learned metric fits once the person has labels (about 2 s to import the
    first time in a process). The set-up script and a Guided session's start call it, so no
    round waits for a compiler or an import."""
    from sklearn.neighbors import NeighborhoodComponentsAnalysis  # noqa: F401

    _k_smallest(np.zeros((1, 2)), 1)


def region_scale(reference: np.ndarray) -> float:
    """The region scale ``r`` of :class:`PreparedPool` (1.0 when undefined)."""
    ref = np.asarray(reference, dtype=np.float64)
    if len(ref) < 2:
        return 1.0
    k = min(DENSITY_NEIGHBOURS + 1, len(ref))
    dist = _knn_distances(ref, ref, k)
    r = float(np.median(dist[:, -1]))
    return REGION_FACTOR * r if r > 0 else 1.0


def prepare_pool(points: np.ndarray, *, seed: int) -> PreparedPool:
    """The per-member quantities of ``points (P, D)`` (see :class:`PreparedPool`)."""
    ref = reference_sample(points, seed=seed)
    return PreparedPool(member_density(points, ref), region_scale(ref))


def typicality(density: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """``(P,)`` in (0, 1]: each member's density rank among the allowed ones (the densest 1),
    so the trade-off with distance does not depend on the dimension."""
    out = np.zeros(len(density))
    rows = np.flatnonzero(ok)
    order = np.argsort(density[rows], kind="stable")
    out[rows[order]] = (np.arange(len(rows)) + 1.0) / len(rows)
    return out


def choose_round(
    points: np.ndarray,
    seen: np.ndarray,
    *,
    n: int = 8,
    interest: np.ndarray | None = None,
    focus: np.ndarray | None = None,
    allowed: np.ndarray | None = None,
    seed: int = 0,
    prepared: PreparedPool | None = None,
) -> list[Pick]:
    """Greedily ``n`` pool members to show next.

    Args:
        points: ``(P, D)`` the explored pool.
        seen: ``(S, D)`` everything the person was shown, saved or marked (may be empty).
        n: how many to pick.
        interest: ``(P,)`` the interest model's probabilities, or None (no model yet).
        focus: ``(F, D)`` points to look near ("more like this"), or None.
        allowed: ``(P,)`` bool, which members may be picked (default all).
        seed: the seed of the density reference (when ``prepared`` is None).
        prepared: :func:`prepare_pool` of these points (computed here when None).

    Each pick maximises ``typical**TYPICAL_POWER * weight * (1 - exp(-(d / r)**2))``:
    ``typical`` the member's density rank among the allowed (the densest 1: emergent behaviours
    are attractors, so the middle of a dense region is a typical exemplar, an extreme is not),
    ``weight`` the interest probability (0.5 without a model), ``d`` its distance to the nearest
    seen point or earlier pick, ``r`` the region scale. With a focus, the score is multiplied
    by ``exp(-(f / (s * FOCUS_SCALE))**2)``, ``f`` the distance to the nearest focus point, and
    ``d`` is measured in the neighbours' spacing ``s = r / REGION_FACTOR`` instead of ``r`` (the
    focus's own region is searched, its near-duplicates avoided). Ties go to the lower row.
    Fewer than ``n`` allowed members: all of them.
    """
    p = np.asarray(points, dtype=np.float64)
    ok = np.ones(len(p), dtype=bool) if allowed is None else np.asarray(allowed, dtype=bool).copy()
    if not ok.any() or n <= 0:
        return []
    prep = prepare_pool(p, seed=seed) if prepared is None else prepared
    r = prep.scale
    seen_pts = np.asarray(seen, dtype=np.float64).reshape(-1, p.shape[1])
    p_sq = (p * p).sum(axis=1)
    nearest = _nearest(p, seen_pts, p_sq)
    weight = np.full(len(p), 0.5) if interest is None else np.asarray(interest, dtype=np.float64)
    base = typicality(prep.density, ok) ** TYPICAL_POWER * weight
    reason, r_far = REASON_UNEXPLORED, r
    if focus is not None and len(focus):
        # near the focus (within about FOCUS_SCALE spacings), kept apart from what was seen only
        # at the neighbours' spacing: a region's variations, not its duplicates
        r_far = r / REGION_FACTOR
        f = _nearest(p, np.asarray(focus, dtype=np.float64).reshape(-1, p.shape[1]), p_sq)
        base, reason = base * np.exp(-((f / (r_far * FOCUS_SCALE)) ** 2)), REASON_NEAR_SAVED
    picks: list[Pick] = []
    for _ in range(min(n, int(ok.sum()))):
        far = 1.0 - np.exp(-((nearest / r_far) ** 2))
        score = np.where(ok, base * far, -np.inf)
        i = int(np.argmax(score))
        why = reason
        if interest is not None and reason == REASON_UNEXPLORED and weight[i] > 0.5:
            why = REASON_INTEREST
        picks.append(Pick(i, why, _detail(why, nearest[i], r_far, weight[i]), float(score[i])))
        ok[i] = False
        nearest = np.minimum(nearest, _nearest(p, p[i : i + 1], p_sq))
    return picks


def _nearest(p: np.ndarray, q: np.ndarray, p_sq: np.ndarray | None = None) -> np.ndarray:
    """``(P,)`` distance of each row of ``p`` to the nearest row of ``q`` (inf when empty).

    One matrix product per 512 rows of ``q``: ``|x - y|^2 = |x|^2 + min_y(|y|^2 - 2 x.y)``, the
    square root taken once per row (``p_sq``: ``|x|^2`` when the caller has it)."""
    if len(q) == 0:
        return np.full(len(p), np.inf)
    sq = (p * p).sum(axis=1) if p_sq is None else p_sq
    best = np.full(len(p), np.inf)
    for a in range(0, len(q), 512):
        part = q[a : a + 512]
        best = np.minimum(
            best, ((part * part).sum(axis=1)[None, :] - 2.0 * (p @ part.T)).min(axis=1)
        )
    return np.sqrt(np.maximum(sq + best, 0.0))


def _detail(reason: str, nearest: float, d0: float, weight: float) -> str:
    """A sentence for the person; ``d0`` the scale ``nearest`` is measured in (a region, or with
    a focus the neighbours' spacing)."""
    if not np.isfinite(nearest):
        far = "nothing seen yet"
    elif reason == REASON_NEAR_SAVED:
        far = f"{nearest / d0:.1f} neighbour spacings"
    else:
        far = f"{nearest / d0:.1f} regions away"
    if reason == REASON_NEAR_SAVED:
        return f"near the swarm you asked more of; {far} from what you have seen"
    if reason == REASON_INTEREST:
        return f"the interest model rates it {weight:.0%}; {far} from what you have seen"
    return f"the centre of a region you have not seen ({far})"
