"""API latency benchmarks against a real server (prints figures; nothing is asserted).

1. Swarm Chemistry: ``advance`` until all 8 GIFs are fetchable (goal p50 < 1.0 s).
2. HIL-NS: ``next`` until the next generation's 3 GIFs are pushed and fetchable, with the search
   running ahead (goal p50 < 0.3 s) and without a generation ready in advance (goal < 2 s).
3. 8 clients advancing 8 Swarm Chemistry sessions at once: latency distribution, failures.
4. Guided: ``next`` ("something else") until the new round's 8 GIFs are pushed and fetchable,
   with the background exploration running (its default pool: 30,000; goal p50 < 0.5 s);
   ``--blocks-per-round 2`` measures the schedule of sessions made before that option existed.

Run: ``python benchmarks/bench_api.py [--workers 2] [--rounds 15]`` (paper-size runs: 24 agents,
1200 steps, 300 px GIFs every 10 ticks; HIL-NS population 100).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
from websockets.sync.client import connect

sys.path.insert(0, str(Path(__file__).parent))
from bench_api_support import BenchServer, summary  # noqa: E402


def fetch_all(client: httpx.Client, urls: list[str]) -> None:
    with ThreadPoolExecutor(max_workers=len(urls)) as ex:
        for r in ex.map(client.get, urls):
            r.raise_for_status()


def bench_chemistry(url: str, rounds: int) -> list[float]:
    times = []
    with httpx.Client(base_url=url, timeout=120) as c:
        sid = c.post("/api/sessions", json={"mode": "swarm-chemistry", "seed": 1}).json()["id"]
        first = c.get(f"/api/sessions/{sid}").json()
        fetch_all(c, [t["gif_url"] for t in first["current"]["tiles"]])
        for i in range(rounds):
            t0 = time.perf_counter()
            body = c.post(f"/api/sessions/{sid}/advance", json={"selected": [i % 8]}).json()
            fetch_all(c, [t["gif_url"] for t in body["current"]["tiles"]])
            times.append(time.perf_counter() - t0)
    return times


def _next_until_pushed(
    c: httpx.Client,
    ws_url: str,
    sid: int,
    think: float,
    before: Any = None,
    lead: float = 0.0,
) -> float:
    """One person step: look ``think`` s (``before()``, e.g. a save, ``lead`` s before its end),
    POST next, wait for the generation and its GIFs (timed from the POST)."""
    with connect(f"{ws_url}/api/sessions/{sid}/events") as ws:
        ws.recv()  # hello
        time.sleep(max(think - lead, 0.0))
        if before is not None:
            before()
        time.sleep(min(lead, think))
        t0 = time.perf_counter()
        body = c.post(f"/api/sessions/{sid}/next").json()
        tiles = body["current"]["tiles"] if body["current"] else None
        while tiles is None:
            msg = json.loads(ws.recv())
            if msg["type"] == "generation-ready" and msg["generation"] == body["generation"]:
                tiles = msg["tiles"]
        fetch_all(c, [t["gif_url"] for t in tiles])
        return time.perf_counter() - t0


def bench_hil_ns(url: str, ws_url: str, rounds: int, think: float) -> list[float]:
    times = []
    with httpx.Client(base_url=url, timeout=120) as c:
        sid = c.post(
            "/api/sessions", json={"mode": "hil-ns", "seed": 2, "generations": rounds + 1}
        ).json()["id"]
        deadline = time.monotonic() + 300
        while c.get(f"/api/sessions/{sid}").json()["current"] is None:
            if time.monotonic() > deadline:
                raise RuntimeError("first generation never came")
            time.sleep(0.05)
        for _ in range(rounds):
            times.append(_next_until_pushed(c, ws_url, sid, think))
    return times


def bench_guided(
    url: str,
    ws_url: str,
    rounds: int,
    think: float,
    per_round: int | None = None,
    saves: float | None = None,
) -> tuple[list[float], int]:
    """Guided rounds after ``think`` s each (``per_round``: the schedule's new blocks a round,
    None the default; ``saves``: the person saves one tile each look, labelled or "Random" in
    turn, that many seconds before asking for the next round); returns the times and the
    swarms explored by the end (fewer than the pool: exploration ran throughout)."""
    times = []
    body: dict[str, Any] = {"mode": "guided", "seed": 3}
    if per_round is not None:
        body["blocks_per_round"] = per_round
    with httpx.Client(base_url=url, timeout=300) as c:
        sid = c.post("/api/sessions", json=body).json()["id"]
        deadline = time.monotonic() + 300
        while c.get(f"/api/sessions/{sid}").json()["current"] is None:
            if time.monotonic() > deadline:
                raise RuntimeError("the first round never came")
            time.sleep(0.05)
        tax = c.get(f"/api/sessions/{sid}").json()["taxonomy_id"]
        for r in range(rounds):

            def save(r: int = r) -> None:
                label = "Random" if r % 2 else f"Behaviour {r // 4}"  # each label saved twice
                body = {"session_id": sid, "generation": r, "tile": r % 8, "label": label}
                c.post(f"/api/taxonomies/{tax}/discoveries", json=body).raise_for_status()

            step = (save, saves) if saves is not None else (None, 0.0)
            times.append(_next_until_pushed(c, ws_url, sid, think, *step))
        explored = c.get(f"/api/sessions/{sid}").json()["progress"]["simulations_done"]
    return times, int(explored)


def print_guided(
    server: Any,
    rounds: int,
    think: float,
    per_round: int | None = None,
    saves: float | None = None,
) -> None:
    times, explored = bench_guided(server.url, server.ws_url, rounds, think, per_round, saves)
    blocks = "" if per_round is None else f", {per_round} blocks a round"
    blocks += "" if saves is None else f", a save {saves}s before each next"
    name = f"Guided next -> 8 GIFs pushed+fetched (exploring, think {think}s{blocks})"
    print(f"{summary(name, times)}; {explored} of 30000 explored by the end")


def bench_concurrent(url: str, clients: int, rounds: int) -> tuple[list[float], list[float], int]:
    advance, to_gifs, failures = [], [], 0
    lock = threading.Lock()
    barrier = threading.Barrier(clients)

    def run(seed: int) -> None:
        nonlocal failures
        with httpx.Client(base_url=url, timeout=300) as c:
            sid = c.post(
                "/api/sessions", json={"mode": "swarm-chemistry", "seed": 100 + seed}
            ).json()["id"]
            for i in range(rounds):
                barrier.wait()
                t0 = time.perf_counter()
                r = c.post(f"/api/sessions/{sid}/advance", json={"selected": [i % 8]})
                t1 = time.perf_counter()
                ok = r.status_code == 200
                if ok:
                    try:
                        fetch_all(c, [t["gif_url"] for t in r.json()["current"]["tiles"]])
                    except httpx.HTTPError:
                        ok = False
                with lock:
                    advance.append(t1 - t0)
                    to_gifs.append(time.perf_counter() - t0)
                    failures += 0 if ok else 1

    with ThreadPoolExecutor(max_workers=clients) as ex:
        list(ex.map(run, range(clients)))
    return advance, to_gifs, failures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument(
        "--only", choices=["all", "guided"], default="all", help="guided: only the Guided figure"
    )
    parser.add_argument(
        "--think", type=float, default=1.5, help="seconds the person looks at a HIL-NS generation"
    )
    parser.add_argument(
        "--blocks-per-round",
        type=int,
        default=None,
        help="Guided's new exploration blocks per round (default: the session's default, 1)",
    )
    parser.add_argument(
        "--saves",
        type=float,
        default=None,
        metavar="LEAD",
        help="Guided: the person saves a tile (labelled or Random) LEAD s before each next "
        "(0: just before it; the round chosen ahead is then chosen again while they wait)",
    )
    args = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cpus, "
        f"python {platform.python_version()}, workers={args.workers}"
    )
    with tempfile.TemporaryDirectory() as tmp:
        server = BenchServer(Path(tmp) / "a", args.workers)
        if args.only == "guided":
            try:
                print_guided(server, args.rounds, args.think, args.blocks_per_round, args.saves)
            finally:
                server.stop()
            return
        try:
            print(
                summary(
                    "chemistry advance -> 8 GIFs fetchable",
                    bench_chemistry(server.url, args.rounds),
                )
            )
            print(
                summary(
                    f"HIL-NS next -> 3 GIFs pushed+fetched (ahead, think {args.think}s)",
                    bench_hil_ns(server.url, server.ws_url, args.rounds, args.think),
                )
            )
            print_guided(server, args.rounds, args.think, args.blocks_per_round, args.saves)
            adv, gifs, fails = bench_concurrent(server.url, 8, 5)
            print(summary("8 concurrent clients: advance response", adv))
            print(summary("8 concurrent clients: advance -> 8 GIFs", gifs))
            print(f"8 concurrent clients: failures={fails} of {len(adv)}")
        finally:
            server.stop()
        cold = BenchServer(Path(tmp) / "b", args.workers, {"SWARMATLAS_HIL_NS_LOOKAHEAD": "0"})
        try:
            print(
                summary(
                    "HIL-NS next -> 3 GIFs pushed+fetched (nothing computed ahead)",
                    bench_hil_ns(cold.url, cold.ws_url, max(5, args.rounds // 2), 0.0),
                )
            )
        finally:
            cold.stop()


if __name__ == "__main__":
    main()
