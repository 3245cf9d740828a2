"""Guided discovery offline: distinct behaviours simulated people find in 150 shown (no server).

The session's explored pool is built as Guided builds it (random genomes from the discrete
domain, simulated at the paper's size; ``guided_pool.py``, cached), then rounds of 8 are played
with a simulated person until 150 were shown, the person's actions fed back as the session will
feed them: a save with a behaviour's name is interesting, "Random" and passes are not; everything
shown is seen. Every seed plays on its own random subset of the pool.

Methods (all choose among the same pool rows, in the same space):

- ``random``: 150 random pool members (HIL-Rand's equivalent);
- ``extremes``: greedily the member farthest from everything shown (HIL-NS-like extremes);
- ``typical``: :func:`swarmatlas.learning.guided.choose_round` with the interest model (Guided's
  ``chooser: "typical"``, the rule before coverage);
- ``coverage``: Guided's ``chooser: "coverage"``, played as the session plays it
  (:func:`swarmatlas.sessions.guided_pool.plan_round`: the interest model refit after each round
  from what was judged, the round's draws from the seed and the round).

It prints, per person (``ours``: ``bench_discovery.SimulatedPerson``; ``ssl`` and ``look``: two
people judging otherwise, see ``guided_pool.py``) and method, the distinct behaviours found
(mean ± s.e. over the seeds), the CVT coverage of the 150 shown (cells of a k-means, k=100, of
5,000 random members in the standardised hand-crafted aware space), and the p50 / max seconds of
one round (for ``typical`` plus the once-per-block :func:`prepare_pool` seconds).

    python benchmarks/bench_guided_offline.py [--seeds 0,1,2,3,4] [--space ssl] [--pool 15000]
        [--methods random,extremes,typical,coverage] [--cache /tmp/guided-cache]
    OPENBLAS_NUM_THREADS=1 python benchmarks/bench_guided_offline.py --timing [--timing-pool 30000]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import guided_pool  # noqa: E402
from swarmatlas.learning import guided, guided_cover  # noqa: E402
from swarmatlas.rng import Purpose, derive_rng  # noqa: E402
from swarmatlas.sessions.guided_pool import plan_round  # noqa: E402

SHOWN = 150
ROUND = 8
RANDOM = "Random"


def standardise(x: np.ndarray) -> np.ndarray:
    """What the session's scale does: zero mean, unit spread per number."""
    return (x - x.mean(axis=0)) / (x.std(axis=0) + 1e-12)


def space(p: dict[str, np.ndarray], name: str) -> np.ndarray:
    """The method's points: ``aware`` (15), ``ssl`` (32) or ``both`` (each block scaled to the
    same total spread, so neither dominates the distances)."""
    if name == "both":
        a, s = standardise(p["aware"]), standardise(p["ssl"])
        return np.hstack([a / np.sqrt(a.shape[1]), s / np.sqrt(s.shape[1])])
    return standardise(p[name])


@dataclass
class Play:
    """One session's record: the rows shown in order and what the person did."""

    shown: list[int] = field(default_factory=list)
    interesting: list[bool] = field(default_factory=list)
    found: set[str] = field(default_factory=set)
    seconds: list[float] = field(default_factory=list)


def judge(person: guided_pool.Person, play: Play, rows: list[int]) -> None:
    """The person looks at ``rows``: saves what it can name and has not saved, else may mark
    it Random (both are 'judged'; only a named save is interesting)."""
    for row in rows:
        play.shown.append(row)
        label = person.name(row)
        if label is None:
            person.bored()  # the same boredom draws as in bench_discovery
            play.interesting.append(False)
        elif label in play.found:
            play.interesting.append(False)
        else:
            play.found.add(label)
            play.interesting.append(True)


def play_random(pts: np.ndarray, person: guided_pool.Person, seed: int) -> Play:
    play = Play()
    rows = np.random.default_rng([seed, 7]).permutation(len(pts))[:SHOWN]
    judge(person, play, [int(r) for r in rows])
    return play


def play_extremes(pts: np.ndarray, person: guided_pool.Person, seed: int) -> Play:
    play = Play()
    centre = pts.mean(axis=0)
    nearest = np.linalg.norm(pts - centre, axis=1)  # the first is the most unusual
    while len(play.shown) < SHOWN:
        i = int(np.argmax(nearest))
        judge(person, play, [i])
        nearest = np.minimum(nearest, np.linalg.norm(pts - pts[i], axis=1))
        nearest[i] = -1.0
    return play


def play_typical(pts: np.ndarray, person: guided_pool.Person, seed: int, **kw: object) -> Play:
    play = Play()
    t0 = time.perf_counter()
    prepared = guided.prepare_pool(pts, seed=seed)
    play.seconds.append(time.perf_counter() - t0)
    model = None
    allowed = np.ones(len(pts), dtype=bool)
    while len(play.shown) < SHOWN:
        interest = None if model is None else model.predict(pts)
        t0 = time.perf_counter()
        picks = guided.choose_round(
            pts,
            pts[play.shown],
            n=min(ROUND, SHOWN - len(play.shown)),
            interest=interest,
            allowed=allowed,
            seed=seed,
            prepared=prepared,
            **kw,  # type: ignore[arg-type]
        )
        play.seconds.append(time.perf_counter() - t0)
        rows = [p.index for p in picks]
        allowed[rows] = False
        judge(person, play, rows)
        model = guided.fit_interest(pts[play.shown], np.array(play.interesting), seed=seed)
    return play


def play_coverage(pts: np.ndarray, person: guided_pool.Person, seed: int) -> Play:
    play = Play()
    play.seconds.append(0.0)  # nothing prepared once per pool
    while len(play.shown) < SHOWN:
        t0 = time.perf_counter()
        plan = plan_round(
            pts,
            shown=play.shown,
            judged=list(zip(play.shown, play.interesting, strict=True)),
            focus=None,
            n=min(ROUND, SHOWN - len(play.shown)),
            seed=seed,
            chooser="coverage",
            round_index=len(play.shown) // ROUND,
        )
        play.seconds.append(time.perf_counter() - t0)
        judge(person, play, [p.index for p in plan.picks])
    return play


def timing(pool_size: int = 30_000, dim: int = 32, rounds: int = 10) -> None:
    """CPU seconds (``time.process_time``: the machine is shared, so not the wall clock) of one
    round on a pool of ``pool_size`` x ``dim`` with 150 seen, and of the once-per-pool parts.
    Run with ``OPENBLAS_NUM_THREADS=1`` for one core."""
    rng = np.random.default_rng(0)
    pts = rng.standard_normal((pool_size, dim))
    t0 = time.process_time()
    prepared = guided.prepare_pool(pts, seed=0)
    prep = time.process_time() - t0
    ref = guided.reference_sample(pts, seed=0)
    t0 = time.process_time()
    guided.member_density(pts[:1000], ref)
    block = time.process_time() - t0
    seen = pts[rng.choice(pool_size, 150, replace=False)]
    model = guided.fit_interest(seen, rng.random(150) < 0.05, seed=0)
    assert model is not None
    fit, predict, choose, cover = [], [], [], []
    for r in range(rounds):
        t0 = time.process_time()
        model = guided.fit_interest(seen, rng.random(150) < 0.05, seed=0)
        t1 = time.process_time()
        assert model is not None
        interest = model.predict(pts)
        t2 = time.process_time()
        guided.choose_round(pts, seen, n=ROUND, interest=interest, seed=r, prepared=prepared)
        t3 = time.process_time()
        guided_cover.cover_round(
            pts, seen, n=ROUND, rng=derive_rng(0, Purpose.GUIDED_COVERAGE, r), weight=interest
        )
        cover.append(time.process_time() - t3)
        fit.append(t1 - t0)
        predict.append(t2 - t1)
        choose.append(t3 - t2)
    ms = lambda xs: f"{statistics.median(xs) * 1e3:.0f} ms"  # noqa: E731
    print(
        f"pool {pool_size} x {dim}, 150 seen, CPU time: cover_round p50 {ms(cover)}, "
        f"choose_round p50 {ms(choose)}, "
        f"interest fit {ms(fit)} + predict {ms(predict)}; once per pool (typical): prepare_pool "
        f"{prep:.2f} s, a block of 1,000 members' density {block * 1e3:.0f} ms"
    )


def coverage(aware: np.ndarray, shown: list[int], centres: np.ndarray) -> int:
    """CVT cells (nearest k-means centre) the shown rows fall in."""
    d = ((aware[shown][:, None, :] - centres[None]) ** 2).sum(axis=2)
    return len(set(d.argmin(axis=1).tolist()))


def mean_se(xs: list[float]) -> str:
    m = statistics.fmean(xs)
    se = statistics.stdev(xs) / len(xs) ** 0.5 if len(xs) > 1 else 0.0
    return f"{m:5.2f} ± {se:.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", default="0,1,2,3,4")
    parser.add_argument("--space", default="ssl", choices=("aware", "ssl", "both"))
    parser.add_argument("--pool", type=int, default=15000, help="members per seed's pool")
    parser.add_argument("--built", type=int, default=20000, help="genomes simulated (cached)")
    parser.add_argument("--methods", default="random,extremes,typical,coverage")
    parser.add_argument("--cache", default="/tmp/guided-cache")
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override one of learning/guided.py's or guided_cover.py's constants",
    )
    parser.add_argument("--timing", action="store_true", help="only the cost of one round")
    parser.add_argument("--timing-pool", type=int, default=30_000, help="--timing's pool size")
    args = parser.parse_args()
    if args.timing:
        timing(args.timing_pool)
        return
    for item in args.set:
        name, _, value = item.partition("=")
        module = guided_cover if hasattr(guided_cover, name) else guided
        setattr(module, name, type(getattr(module, name))(float(value)))
    from sklearn.cluster import KMeans

    cache = Path(args.cache)
    full = guided_pool.pool(args.built, cache)
    everyone = guided_pool.people(full, cache)
    aware_all = standardise(full["aware"])
    centres = KMeans(100, n_init=1, random_state=0).fit(aware_all[:5000]).cluster_centers_
    players = {
        "random": play_random,
        "extremes": play_extremes,
        "typical": play_typical,
        "coverage": play_coverage,
    }
    methods = [m for m in args.methods.split(",") if m]
    seeds = [int(s) for s in args.seeds.split(",")]
    print(f"pool {args.pool} of {args.built}, space {args.space}, seeds {args.seeds} {args.set}")
    for person in everyone:
        print(f"person {person.label}: the whole pool names {len(set(person.codes) - {-1})}")
    results: dict[tuple[str, str], list[Play]] = {}
    for seed in seeds:
        rows = np.sort(np.random.default_rng([seed, 99]).permutation(args.built)[: args.pool])
        sub = {k: v[rows] for k, v in full.items()}
        pts = space(sub, args.space)
        for person in everyone:
            view = guided_pool.Person(person.label, person.names, person.codes[rows])
            for method in methods:
                view.reset(seed)
                play = players[method](pts, view, seed)
                play.shown = [int(rows[i]) for i in play.shown]
                results.setdefault((person.label, method), []).append(play)
    print(f"\ndistinct behaviours found in {SHOWN} shown (mean ± s.e.), CVT cells of 100:")
    for (label, method), plays in results.items():
        found = [float(len(p.found)) for p in plays]
        cells = [float(coverage(aware_all, p.shown, centres)) for p in plays]
        line = f"  {label:5s} {method:9s} {mean_se(found)}  cells {mean_se(cells)}"
        line += f"  per seed {[len(p.found) for p in plays]}"
        rounds = [s for p in plays for s in p.seconds[1:]]
        if rounds:
            prep = max(p.seconds[0] for p in plays)
            line += f"  round p50 {statistics.median(rounds) * 1e3:.0f} ms"
            line += f" max {max(rounds) * 1e3:.0f} ms, prepare {prep:.2f} s"
        print(line)


if __name__ == "__main__":
    main()
