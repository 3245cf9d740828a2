"""Interactive work under background load, against a real server (prints figures; asserts nothing).

Ten HIL-NS sessions of population 1000 run ahead of their people (a thread presses Next on each
whenever its next generation is ready, so every search keeps computing), and meanwhile:

1. ``POST /api/simulations`` (the playground: a random genome, 24 agents x 1200 ticks): response
   time p50 / p90 (goal p50 < 0.5 s);
2. Swarm Chemistry ``advance`` until all 8 new GIFs are fetchable: p50 / p90 (goal p50 < 1.5 s).

Run: ``python benchmarks/bench_interactive.py [--workers 2] [--sessions 10] [--population 1000]
[--rounds 20]``. For the before/after figures, run it with ``PYTHONPATH=CHECKOUT/backend`` of a
checkout from before the session layer (the server it starts inherits the environment; the
script reads the older state shape too).
"""

from __future__ import annotations

import argparse
import os
import random
import sys
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any

import httpx

sys.path.insert(0, str(Path(__file__).parent))
from bench_api import fetch_all  # noqa: E402
from bench_api_support import BenchServer, summary  # noqa: E402


def random_genome(rng: random.Random) -> list[float]:
    return [round(rng.uniform(-1, 1), 2) for _ in range(8)] + [rng.choice([0.5, 1 / 3, 0.25])]


class People(threading.Thread):
    """Presses Next on every HIL-NS session whose next generation is computed (never waits)."""

    def __init__(self, url: str, sids: list[int]) -> None:
        super().__init__(daemon=True)
        self.url, self.sids, self.stop = url, sids, threading.Event()
        self.phases: Counter[str] = Counter()

    def run(self) -> None:
        with httpx.Client(base_url=self.url, timeout=120) as c:
            while not self.stop.is_set():
                for sid in self.sids:
                    s = c.get(f"/api/sessions/{sid}").json()
                    progress = _progress(s)
                    self.phases[progress["phase"]] += 1
                    if progress["generations_done"] > s["generation"] + 1:
                        c.post(f"/api/sessions/{sid}/next")
                self.stop.wait(1.0)


def _progress(state: dict[str, Any]) -> dict[str, Any]:
    """A HIL-NS state's progress (older servers kept its fields at the top level)."""
    if isinstance(state.get("progress"), dict):
        return dict(state["progress"])
    return {
        "phase": state.get("phase", "unknown"),
        "generations_done": state.get("generations_done", 0),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--sessions", type=int, default=10)
    parser.add_argument("--population", type=int, default=1000)
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--warmup", type=float, default=10.0, help="seconds of load first")
    parser.add_argument("--data", default=None, help="data folder (default: a temporary one)")
    args = parser.parse_args()

    import tempfile

    data = Path(args.data or tempfile.mkdtemp(prefix="swarmatlas-bench-"))
    server = BenchServer(data / "data", args.workers)
    rng = random.Random(0)
    try:
        with httpx.Client(base_url=server.url, timeout=300) as c:
            sids = [
                c.post(
                    "/api/sessions",
                    json={"mode": "hil-ns", "seed": i, "population": args.population},
                ).json()["id"]
                for i in range(args.sessions)
            ]
            people = People(server.url, sids)
            people.start()
            time.sleep(args.warmup)
            health = c.get("/api/health").json()
            sims = []
            for _ in range(args.rounds):
                t0 = time.perf_counter()
                body = {"genome": random_genome(rng), "seed": rng.randrange(1000)}
                r = c.post("/api/simulations", json=body)
                r.raise_for_status()
                sims.append(time.perf_counter() - t0)
            chem = c.post("/api/sessions", json={"mode": "swarm-chemistry", "seed": 1}).json()
            fetch_all(c, [t["gif_url"] for t in chem["current"]["tiles"]])
            advances = []
            for i in range(args.rounds):
                t0 = time.perf_counter()
                url = f"/api/sessions/{chem['id']}/advance"
                s = c.post(url, json={"selected": [i % 8]}).json()
                fetch_all(c, [t["gif_url"] for t in s["current"]["tiles"]])
                advances.append(time.perf_counter() - t0)
            done = [_progress(c.get(f"/api/sessions/{sid}").json()) for sid in sids]
            people.stop.set()
            people.join(timeout=30)
        load = os.getloadavg()
        print(
            f"{args.sessions} HIL-NS sessions of population {args.population} running ahead, "
            f"{args.workers} workers; load average {load[0]:.1f} {load[1]:.1f}"
        )
        queued = health.get("background_queued", "not reported (an older server)")
        print(f"background chunks queued when measuring: {queued}")
        print(f"HIL-NS phases seen while measuring: {dict(people.phases)}")
        gens = sum(p["generations_done"] for p in done)
        print(f"generations finished by the sessions during the run: {gens}")
        print(summary("POST /api/simulations (24 agents x 1200 ticks)", sims))
        print(summary("Swarm Chemistry advance -> 8 GIFs fetchable", advances))
    finally:
        server.stop()


if __name__ == "__main__":
    main()
