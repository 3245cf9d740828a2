"""Discovery power: how many of the paper's behaviours a simulated person finds in 150 shown.

A real ``swarmatlas serve`` is driven through its REST API by a frozen simulated person who
knows the 23 gallery behaviours plus "Random" (``SimulatedPerson``, defined here and nowhere
else). It sees a swarm in its own space: the 15 type-aware features of the run, and for each
behaviour the seed-to-seed spread of those features over seeds 0-19 (centre and per-feature
spread). It names a shown swarm with the behaviour whose spread contains it (every feature
within ``Z`` spreads of the centre; the nearest such behaviour when several do). What it cannot
name it marks "Random" one time in four, as a bored person would, and otherwise passes over. It
saves every swarm it can name, once per behaviour it has not saved yet.

For each mode and seeds 0-4 it prints the distinct behaviours found within 150 shown swarms
(mean and standard error) and the wall time: HIL-NS most-novel (the paper's), new-to-you,
learn_from_labels, both together, HIL-Rand (150), Automated (k-medoids, 20 representatives) and
Guided (rounds of 8: it saves what it names, marks "Random" one in four of the rest, then asks
for "something else"). Beside each it prints the CVT coverage of what was shown: the share of the
100 cells of a k-means of a random archive of 5,000 (seed 99, the person's type-aware features,
standardised) that the shown swarms fall in. Every session runs with suggestions off; the method
sees only what the person does.

    python benchmarks/bench_discovery.py [--seeds 0,1,2,3,4] [--modes ...] [--workers 2]
    python benchmarks/bench_discovery.py --representation NAME   # HIL-NS/Automated/Guided
    python benchmarks/bench_discovery.py --modes guided --chooser coverage  # Guided's other rule
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from bench_api_support import BenchServer  # noqa: E402

SHOWN = 150
PAPER_REPRESENTATION = "handcrafted-aware"
Z = 3.0  # spreads from a behaviour's centre that still look like it
KNOWN_SEEDS = range(20)
RANDOM = "Random"


class SimulatedPerson:
    """The frozen person: the gallery behaviours' spreads in the type-aware feature space."""

    def __init__(self, seed: int) -> None:
        from swarmatlas.gallery import gallery
        from swarmatlas.sim.simulate import simulate_batch

        self._simulate = simulate_batch
        items = gallery()
        self.names = [b.name for b in items]
        g = np.repeat(np.array([b.genome for b in items]), len(KNOWN_SEEDS), axis=0)
        s = np.tile(np.array(list(KNOWN_SEEDS), dtype=np.int64), len(items))
        aware = simulate_batch(g, s).aware.reshape(len(items), len(KNOWN_SEEDS), -1)
        self.centre = aware.mean(axis=1)
        floor = 0.05 * aware.reshape(-1, aware.shape[-1]).std(axis=0) + 1e-9
        self.spread = np.maximum(aware.std(axis=1), floor)
        self.rng = np.random.default_rng([seed, 4242])  # its boredom, repeatable

    def perceive(self, tiles: list[dict[str, Any]]) -> np.ndarray:
        """What the person sees of shown tiles: their type-aware features ``(T, 15)``."""
        by_size: dict[tuple[int, int], list[int]] = {}
        for i, t in enumerate(tiles):
            by_size.setdefault((t["n_agents"], t["steps"]), []).append(i)
        out = np.zeros((len(tiles), self.centre.shape[1]))
        for (n, steps), idx in by_size.items():
            g = np.array([tiles[i]["genome"] for i in idx])
            s = np.array([tiles[i]["seed"] for i in idx], dtype=np.int64)
            out[idx] = self._simulate(g, s, n_agents=n, steps=steps).aware
        return out

    def name(self, vector: np.ndarray) -> str | None:
        """The behaviour whose seed-to-seed spread contains it, or None."""
        z = np.abs(vector[None, :] - self.centre) / self.spread  # (23, 15)
        inside = np.flatnonzero(z.max(axis=1) <= Z)
        if inside.size == 0:
            return None
        return self.names[int(inside[np.argmin(z[inside].mean(axis=1))])]

    def bored(self) -> bool:
        return bool(self.rng.random() < 0.25)


@dataclass
class Run:
    found: set[str] = field(default_factory=set)
    seen: list[np.ndarray] = field(default_factory=list)  # what the person saw, (15,) each
    shown: int = 0
    randoms: int = 0
    seconds: float = 0.0


class Driver:
    """One simulated person working one session through the API."""

    def __init__(self, c: httpx.Client, person: SimulatedPerson, sid: int, tax: int) -> None:
        self.c, self.person, self.sid, self.tax = c, person, sid, tax
        self.run = Run()

    def state(self) -> dict[str, Any]:
        r = self.c.get(f"/api/sessions/{self.sid}")
        r.raise_for_status()
        body: dict[str, Any] = r.json()
        if body["status"] == "failed":
            raise RuntimeError(f"session {self.sid} failed: {body['error']}")
        return body

    def current(self, timeout: float = 900.0) -> dict[str, Any]:
        deadline = time.monotonic() + timeout
        while True:
            body = self.state()
            if body["current"] is not None:
                return body
            if time.monotonic() > deadline:
                raise TimeoutError(f"session {self.sid} showed nothing within {timeout} s")
            time.sleep(0.05)

    def look(self, body: dict[str, Any], limit: int) -> None:
        """Look at the shown tiles (at most ``limit`` of them) and save what deserves it."""
        generation = body["generation"]
        tiles = body["current"]["tiles"][:limit]
        self.c.post(
            f"/api/sessions/{self.sid}/events", json={"kind": "shown", "generation": generation}
        )
        for tile, vector in zip(tiles, self.person.perceive(tiles), strict=True):
            self.run.shown += 1
            self.run.seen.append(vector)
            label = self.person.name(vector)
            if label is None:
                if not self.person.bored():
                    continue
                label = RANDOM
                self.run.randoms += 1
            elif label in self.run.found:
                continue
            r = self.c.post(
                f"/api/taxonomies/{self.tax}/discoveries",
                json={
                    "session_id": self.sid,
                    "generation": generation,
                    "tile": tile["tile"],
                    "label": label,
                },
            )
            r.raise_for_status()
            if label != RANDOM:
                self.run.found.add(label)


def drive(
    c: httpx.Client,
    person: SimulatedPerson,
    mode: str,
    seed: int,
    rep: str | None,
    chooser: str | None = None,
    blocks_per_round: int | None = None,
) -> Run:
    """One session of ``mode`` worked to 150 shown (``rep`` None: the mode's default; for
    HIL-NS and Automated the hand-crafted aware representation; ``chooser`` and
    ``blocks_per_round``: Guided's, None its default)."""
    from swarmatlas.sessions.guided_options import DEFAULT_GUIDED_REPRESENTATION

    tax = c.post("/api/taxonomies", json={"name": f"{mode} seed {seed}", "labels": []}).json()["id"]
    body: dict[str, Any] = {"seed": seed, "taxonomy_id": tax, "suggestions": "off"}
    if mode == "guided":
        # 150 shown take 19 rounds, which choose among the first 19 blocks of 500 (the default
        # schedule; 37 at two blocks a round): a pool of 20,000 gives the rounds the default
        # pool of 30,000 gives, sooner
        body |= {"mode": "guided", "pool_size": 20_000}
        body["representation"] = rep or DEFAULT_GUIDED_REPRESENTATION
        if chooser is not None:
            body["chooser"] = chooser
        if blocks_per_round is not None:
            body["blocks_per_round"] = blocks_per_round
    elif mode.startswith("hil-ns"):
        # the budget is 150 shown swarms: the paper's 3 a generation take 50 generations; a
        # session that hides some (as like "Random") may go on for more to show its 150
        rep = rep or PAPER_REPRESENTATION
        body |= {"mode": "hil-ns", "representation": rep, "generations": 2 * SHOWN // 3}
        body["show"] = "new-to-you" if "new" in mode else "most-novel"
        body["learn_from_labels"] = "learn" in mode
    elif mode == "hil-rand":
        body |= {"mode": "hil-rand", "samples": SHOWN}
    else:
        body |= {
            "mode": "automated",
            "source": "novelty",
            "clustering": "kmedoids",
            "k": 20,
            "representation": rep or PAPER_REPRESENTATION,
        }
    t0 = time.perf_counter()
    sid = c.post("/api/sessions", json=body).json()["id"]
    d = Driver(c, person, sid, tax)
    while d.run.shown < SHOWN:
        state = d.current()
        d.look(state, SHOWN - d.run.shown)
        if mode == "automated" or d.run.shown >= SHOWN:
            break
        r = c.post(f"/api/sessions/{sid}/next")
        if r.status_code == 409:  # the last generation (or page)
            break
        r.raise_for_status()
    d.run.seconds = time.perf_counter() - t0
    return d.run


MODES = (
    "hil-ns",
    "hil-ns new-to-you",
    "hil-ns learn",
    "hil-ns learn+new-to-you",
    "hil-rand",
    "automated",
    "guided",
)
CVT_CELLS = 100
CVT_SAMPLES = 5000
CVT_SEED = 99  # not a session seed: Guided's reservoir is the random archive of its seed


class Coverage:
    """CVT cells: a k-means of a random archive in the person's (standardised) feature space."""

    def __init__(self, person: SimulatedPerson) -> None:
        from sklearn.cluster import KMeans

        from swarmatlas.search.random_archive import random_samples

        g, s = random_samples(CVT_SEED, CVT_SAMPLES)
        aware = person._simulate(g, s).aware
        self.mean, self.std = aware.mean(axis=0), aware.std(axis=0) + 1e-12
        km = KMeans(n_clusters=CVT_CELLS, n_init=3, random_state=0)
        self.kmeans = km.fit((aware - self.mean) / self.std)

    def share(self, seen: list[np.ndarray]) -> float:
        """Share of the cells the seen vectors ``(T, 15)`` fall in."""
        cells = self.kmeans.predict((np.asarray(seen) - self.mean) / self.std)
        return len(set(cells.tolist())) / CVT_CELLS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", default="0,1,2,3,4")
    parser.add_argument("--modes", default=",".join(MODES))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--representation",
        default=None,
        help="default: handcrafted-aware for HIL-NS and Automated, Guided's own default",
    )
    parser.add_argument(
        "--lookahead",
        type=int,
        default=0,
        help="HIL-NS generations computed ahead (0: each generation waits for the person, so "
        "the labels of one reach the next and every figure is repeatable; the app's default is 2)",
    )
    parser.add_argument(
        "--chooser",
        default=None,
        choices=("coverage", "typical"),
        help="Guided's chooser (default: the session's default, typical)",
    )
    parser.add_argument(
        "--blocks-per-round",
        type=int,
        default=None,
        help="Guided's new exploration blocks per round (default: the session's default, 1)",
    )
    parser.add_argument("--json", default=None, help="also write the results to this file")
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]

    person = SimulatedPerson(0)
    coverage = Coverage(person)
    data = Path(tempfile.mkdtemp(prefix="swarmatlas-discovery-"))
    small = {
        "SWARMATLAS_RENDER_SIZE": "64",
        "SWARMATLAS_RENDER_FRAME_EVERY": "20",
        "SWARMATLAS_HIL_NS_LOOKAHEAD": str(args.lookahead),
    }
    server = BenchServer(data / "data", args.workers, env=small)
    results: dict[str, list[dict[str, Any]]] = {}
    try:
        with httpx.Client(base_url=server.url, timeout=600) as c:
            for mode in modes:
                for seed in seeds:
                    person.rng = np.random.default_rng([seed, 4242])  # the same person each run
                    run = drive(
                        c,
                        person,
                        mode,
                        seed,
                        args.representation,
                        args.chooser,
                        args.blocks_per_round,
                    )
                    results.setdefault(mode, []).append(
                        {
                            "seed": seed,
                            "found": sorted(run.found),
                            "shown": run.shown,
                            "randoms": run.randoms,
                            "coverage": coverage.share(run.seen),
                            "seconds": round(run.seconds, 1),
                        }
                    )
                    print(
                        f"{mode} seed {seed}: {len(run.found)} behaviours in {run.shown} shown "
                        f"({run.randoms} marked Random), CVT coverage "
                        f"{results[mode][-1]['coverage']:.2f}, {run.seconds:.0f} s",
                        flush=True,
                    )
    finally:
        server.stop()
    print(
        f"\nrepresentation {args.representation or 'each mode default'}, Guided chooser "
        f"{args.chooser or 'default'}, blocks per round "
        f"{args.blocks_per_round or 'default'}, lookahead "
        f"{args.lookahead}; distinct "
        f"behaviours found within {SHOWN} shown, seeds {args.seeds}:"
    )
    for mode, runs in results.items():
        counts = [len(r["found"]) for r in runs]
        mean = statistics.fmean(counts)
        se = statistics.stdev(counts) / len(counts) ** 0.5 if len(counts) > 1 else 0.0
        wall = statistics.fmean(r["seconds"] for r in runs)
        cover = [r["coverage"] for r in runs]
        cse = statistics.stdev(cover) / len(cover) ** 0.5 if len(cover) > 1 else 0.0
        print(
            f"  {mode:26s} {mean:5.2f} ± {se:.2f}   CVT coverage {statistics.fmean(cover):.3f} "
            f"± {cse:.3f}   (per seed {counts}; {wall:.0f} s a run)"
        )
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
