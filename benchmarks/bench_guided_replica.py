"""Guided offline on the session's own pool: distinct behaviours three simulated people find in 150.

``bench_guided_offline.py`` plays on a pool of random genomes that exists whole from the first
round. A Guided session does not: its pool alternates blocks of a random reservoir and of a
novelty search in ``ssl-aware`` (``sessions/guided_pool.GuidedPool``, built here exactly as the
session builds it, cached in ``--cache``), and round r chooses among only the first 1 + r x
``--blocks-per-round`` blocks of 500 (``sessions/guided_options.blocks_for_round``; the
session's default is 1). This replica plays that: the
session's pool and schedule, its space (the representation standardised by the first block's
scale, ``sessions/guided_space.pool_scale``), and ``sessions/guided_pool.plan_round`` with the
judged tiles as the session passes them, for each chooser. The people are
``guided_pool.people`` (ours, ssl, look), each judging every pool member in its own view.

Besides the choosers it plays ``hil-rand`` (150 of the pool's random-reservoir members: the
same genomes HIL-Rand would draw) and ``pool-random`` (150 of the whole pool, novelty blocks
included). Building one seed's pool of 30,000 takes 1-5 minutes here (cached after).

    python benchmarks/bench_guided_replica.py [--seeds 0,...,9] [--methods typical,coverage]
        [--blocks-per-round 2]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import guided_pool  # noqa: E402
from bench_guided_offline import SHOWN, Play, judge  # noqa: E402
from swarmatlas.learning.guided import prepare_pool  # noqa: E402
from swarmatlas.sessions.guided_options import BLOCKS_PER_ROUND, blocks_for_round  # noqa: E402
from swarmatlas.sessions.guided_pool import GuidedPool, plan_round  # noqa: E402
from swarmatlas.sessions.guided_space import pool_scale  # noqa: E402

BLOCK, TOTAL, ROUND = 500, 60, 8  # the session's defaults: pool 30,000 in blocks of 500


def session_pool(seed: int, cache: Path) -> dict[str, np.ndarray]:
    """The pool a default Guided session of ``seed`` explores, in every person's view."""
    path = cache / f"session-pool-{seed}.npz"
    if path.exists():
        with np.load(path) as data:
            return {k: data[k] for k in data.files}
    pool = GuidedPool(
        seed, block=BLOCK, total=TOTAL, representation="ssl-aware", n_agents=24, steps=1000
    )
    parts: dict[str, list[np.ndarray]] = {k: [] for k in ("genomes", "seeds", "novelty")}
    views: dict[str, list[np.ndarray]] = {"aware": [], "ssl": [], "look": []}
    while not pool.done:
        genomes, seeds = pool.ask()
        novelty = pool.source(pool.blocks) != "random"
        seen = guided_pool.views(genomes, seeds)
        pool.tell(seen["ssl"])  # the ssl view is the session's ssl-aware vectors
        for k in views:
            views[k].append(seen[k])
        parts["genomes"].append(genomes)
        parts["seeds"].append(seeds)
        parts["novelty"].append(np.full(len(genomes), novelty))
    out = {k: np.concatenate(v) for k, v in {**parts, **views}.items()}
    cache.mkdir(parents=True, exist_ok=True)
    np.savez(path, **out)
    return out


def play(
    points: np.ndarray, person: guided_pool.Person, seed: int, chooser: str, per_round: int
) -> Play:
    """Rounds of 8 as the session chooses them until 150 were shown."""
    played, prepared = Play(), {}
    r = 0
    while len(played.shown) < SHOWN:
        size = blocks_for_round(r, TOTAL, per_round) * BLOCK
        if chooser == "typical" and size not in prepared:
            prepared[size] = prepare_pool(points[:size], seed=seed)
        plan = plan_round(
            points[:size],
            shown=played.shown,
            judged=list(zip(played.shown, played.interesting, strict=True)),
            focus=None,
            n=min(ROUND, SHOWN - len(played.shown)),
            seed=seed,
            chooser=chooser,  # type: ignore[arg-type]
            round_index=r,
            prepared=prepared.get(size),
        )
        judge(person, played, [p.index for p in plan.picks])
        r += 1
    return played


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", default="0,1,2,3,4,5,6,7,8,9")
    parser.add_argument("--methods", default="typical,coverage,hil-rand,pool-random")
    parser.add_argument("--cache", default="/tmp/guided-cache")
    parser.add_argument(
        "--blocks-per-round",
        type=int,
        default=BLOCKS_PER_ROUND,
        help=f"the schedule's new blocks per round (the session's default: {BLOCKS_PER_ROUND})",
    )
    args = parser.parse_args()
    cache = Path(args.cache)
    seeds = [int(s) for s in args.seeds.split(",")]
    methods = args.methods.split(",")
    found: dict[tuple[str, str], list[int]] = {}
    for seed in seeds:
        pool = session_pool(seed, cache)
        points = pool_scale(pool["ssl"][:BLOCK]).apply(pool["ssl"])
        for person in guided_pool.people(pool, cache):
            for method in methods:
                person.reset(seed)
                if method in ("hil-rand", "pool-random"):
                    rows = np.arange(len(points))
                    if method == "hil-rand":
                        rows = rows[~pool["novelty"]]
                    picked = np.random.default_rng([seed, 7]).permutation(rows)[:SHOWN]
                    played = Play()
                    judge(person, played, [int(i) for i in picked])
                else:
                    played = play(points, person, seed, method, args.blocks_per_round)
                found.setdefault((person.label, method), []).append(len(played.found))
    print(
        f"session pools of seeds {args.seeds}, {args.blocks_per_round} new block(s) a round: "
        f"distinct behaviours in {SHOWN} shown"
    )
    for (label, method), xs in found.items():
        se = statistics.stdev(xs) / len(xs) ** 0.5 if len(xs) > 1 else 0.0
        print(f"  {label:5s} {method:12s} {statistics.fmean(xs):5.2f} ± {se:.2f}  per seed {xs}")


if __name__ == "__main__":
    main()
