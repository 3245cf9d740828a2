"""Many study participants working at once against a real server (prints figures; asserts nothing).

A study of two conditions, Swarm Chemistry and HIL-NS (the paper's run size: 24 agents x 1200
ticks, 300 px GIFs; HIL-NS population 100), counterbalanced, so half the participants begin on
each. Every participant is a thread that behaves like a person in the browser: it begins a
condition, looks at what is shown for a while (``--think``, uniform, seeded), then acts:

- Swarm Chemistry: Advance with one tile selected; measured until all 8 new GIFs are fetchable;
- HIL-NS: Next; measured until the next generation is there (pushed on the WebSocket when it
  was not computed yet) and its 3 GIFs are fetchable;

``--rounds`` actions a condition, then Finish and the other condition. Failures are requests
that did not succeed (any status >= 400, a timeout, a lost connection). The CPU time the server
and its worker processes used is read from /proc, for the cost of one action. For each
participant count of ``--participants`` (e.g. ``5,10,20``) a fresh server is started.

Run: ``python benchmarks/bench_study.py [--participants 20] [--workers 2] [--rounds 6]
[--think 4,10]``. The machine is shared: the script prints ``uptime`` before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
from websockets.sync.client import connect

sys.path.insert(0, str(Path(__file__).parent))
from bench_api_support import BenchServer  # noqa: E402

ADMIN = "bench-study-admin-token-0123456789"


def quantiles(values: list[float]) -> str:
    if not values:
        return "n=0"
    v = sorted(values)
    q = statistics.quantiles(v, n=10, method="inclusive") if len(v) > 1 else [v[0]] * 9
    return f"n={len(v)} p50={statistics.median(v):.2f}s p90={q[8]:.2f}s max={v[-1]:.2f}s"


def cpu_seconds(pids: list[int]) -> float:
    """User + system CPU time of these processes so far (clock ticks of /proc/PID/stat)."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for pid in pids:
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += (int(fields[11]) + int(fields[12])) / tick
    return total


def fetch_all(client: httpx.Client, urls: list[str]) -> None:
    with ThreadPoolExecutor(max_workers=len(urls)) as ex:
        for r in ex.map(client.get, urls):
            r.raise_for_status()


class Person:
    """One simulated participant."""

    def __init__(self, server: Any, token: str, seed: int, think: tuple[float, float]) -> None:
        self.server, self.token = server, token
        self.rng = random.Random(seed)
        self.think = think
        self.headers = {"Authorization": f"Bearer {token}"}
        self.times: dict[str, list[float]] = {"swarm-chemistry": [], "hil-ns": []}
        self.failures: list[str] = []
        self.step = ""  # what the person was doing (named in a failure)

    def shown(self, c: httpx.Client, sid: int, generation: int) -> None:
        body = {"kind": "shown", "generation": generation, "tile": None, "detail": {}}
        c.post(f"/api/sessions/{sid}/events", json=body).raise_for_status()

    def wait_tiles(self, c: httpx.Client, sid: int, state: dict[str, Any]) -> list[dict[str, Any]]:
        """The shown generation's tiles (waiting on the WebSocket while it is computed)."""
        if state["current"] is not None:
            return list(state["current"]["tiles"])
        url = f"{self.server.ws_url}/api/sessions/{sid}/events"
        with connect(url, additional_headers=self.headers, open_timeout=60) as ws:
            ws.recv(timeout=120)  # hello
            again = c.get(f"/api/sessions/{sid}").json()  # it may have come meanwhile
            if again["current"] is not None:
                return list(again["current"]["tiles"])
            while True:
                msg = json.loads(ws.recv(timeout=300))
                if msg["type"] == "generation-ready" and msg["generation"] == state["generation"]:
                    return list(msg["tiles"])

    def condition(self, c: httpx.Client, rounds: int) -> None:
        self.step = "begin"
        me = c.post("/api/me/begin").raise_for_status().json()
        mode, sid = me["current"]["mode"], me["current"]["session_id"]
        state = c.get(f"/api/sessions/{sid}").raise_for_status().json()
        tiles = self.wait_tiles(c, sid, state)
        fetch_all(c, [t["gif_url"] for t in tiles])
        self.shown(c, sid, state["generation"])
        for _ in range(rounds):
            time.sleep(self.rng.uniform(*self.think))
            self.step = f"{mode} action"
            t0 = time.perf_counter()
            if mode == "swarm-chemistry":
                pick = [self.rng.randrange(8)]
                state = c.post(f"/api/sessions/{sid}/advance", json={"selected": pick})
            else:
                state = c.post(f"/api/sessions/{sid}/next")
            state = state.raise_for_status().json()
            self.step = f"{mode} tiles"
            tiles = self.wait_tiles(c, sid, state)
            fetch_all(c, [t["gif_url"] for t in tiles])
            self.times[mode].append(time.perf_counter() - t0)
            self.shown(c, sid, state["generation"])
        c.post("/api/me/finish").raise_for_status()

    def run(self, rounds: int, start: threading.Barrier) -> None:
        with httpx.Client(base_url=self.server.url, headers=self.headers, timeout=300) as c:
            start.wait()
            for _ in range(2):
                try:
                    self.condition(c, rounds)
                except Exception as exc:  # counted, and the person moves on
                    self.failures.append(f"{self.step}: {type(exc).__name__}: {exc}"[:200])
                    c.post("/api/me/finish")


def study(generations: int) -> dict[str, Any]:
    return {
        "name": "Load",
        "order": "counterbalanced",
        "conditions": [
            {"mode": "swarm-chemistry"},
            {"mode": "hil-ns", "budget": {"generations": generations}},
        ],
    }


def uptime() -> str:
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def one_run(n: int, args: argparse.Namespace, say: Callable[[str], None]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        server = BenchServer(Path(tmp) / "data", args.workers, {"SWARMATLAS_ADMIN_TOKEN": ADMIN})
        server.token = ADMIN
        try:
            sid = server.post("/api/studies", study(args.rounds + 2))["id"]
            links = server.post(f"/api/studies/{sid}/participants", {"count": n})
            people = [Person(server, link["token"], i, args.think) for i, link in enumerate(links)]
            pids = [server.proc.pid, *server.children()]  # type: ignore[union-attr]
            before, load0, t0 = cpu_seconds(pids), os.getloadavg(), time.perf_counter()
            barrier = threading.Barrier(n)
            threads = [
                threading.Thread(target=p.run, args=(args.rounds, barrier), daemon=True)
                for p in people
            ]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            wall = time.perf_counter() - t0
            used = cpu_seconds(pids) - before
            load1 = os.getloadavg()
            chem = [x for p in people for x in p.times["swarm-chemistry"]]
            ns = [x for p in people for x in p.times["hil-ns"]]
            failures = [f for p in people for f in p.failures]
            actions = len(chem) + len(ns)
            say(
                f"{n} participants, {args.workers} workers, think {args.think[0]:g}-"
                f"{args.think[1]:g} s, {args.rounds} actions a condition; wall {wall:.0f} s; "
                f"load average {load0[0]:.1f} -> {load1[0]:.1f}"
            )
            say(f"  Swarm Chemistry advance -> 8 GIFs fetchable: {quantiles(chem)}")
            say(f"  HIL-NS next -> 3 GIFs fetchable:            {quantiles(ns)}")
            say(
                f"  failures: {len(failures)}; actions {actions} ({actions / wall:.2f}/s); "
                f"server + workers CPU {used:.0f} s = {used / wall:.2f} cores busy, "
                f"{used / max(actions, 1):.2f} CPU s per action"
            )
            for f in sorted(set(failures))[:5]:
                say(f"    {f}")
        finally:
            server.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--participants", default="20", help="comma-separated counts, e.g. 5,10,20")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=6, help="actions a condition")
    parser.add_argument(
        "--think",
        type=lambda s: tuple(float(x) for x in s.split(",")),
        default=(4.0, 10.0),
        help="seconds a person looks before acting: LOW,HIGH (uniform)",
    )
    args = parser.parse_args()
    print(f"{os.cpu_count()} cpus; before: {uptime()}", flush=True)
    for n in (int(x) for x in args.participants.split(",")):
        one_run(n, args, lambda line: print(line, flush=True))
    print(f"after: {uptime()}", flush=True)


if __name__ == "__main__":
    main()
