"""In Chromium: from clicking Advance (Swarm Chemistry) to all 8 new animations displayed.

Run: ``python benchmarks/bench_browser.py [--runs 20] [--workers 2] [--steps 1200]``. Starts a
real ``swarmatlas serve`` on a temporary data folder, opens a Swarm Chemistry session at the
paper's settings (24 agents, 1,200 ticks, 300 px GIFs) in Debian's Chromium at 1280x800, and
each run selects two tiles and clicks Advance. The clock starts in the page at the click event
and stops at the first animation frame where the grid shows the new generation and all 8 GIFs
have loaded (naturalWidth > 0). Every Advance breeds new genomes, so every GIF is rendered fresh.
The goal is p50 < 1.5 s.
"""

from __future__ import annotations

import argparse
import os
import platform
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from playwright.sync_api import sync_playwright  # noqa: E402
from tests.e2e.support import (  # noqa: E402
    GIFS_SHOWN,
    VIEWPORT,
    ensure_frontend_built,
    launch_chromium,
    running_server,
)

GRID = "[data-testid=chem-grid]"

ARM = """() => {
  const b = [...document.querySelectorAll('button')].find(x => x.textContent === 'Advance');
  window.__t0 = null;
  const start = () => { window.__t0 = performance.now(); };
  b.addEventListener('click', start, { once: true, capture: true });
}"""

DONE = """([sel, gen]) => {
  const root = document.querySelector(sel);
  if (!root || root.dataset.generation === gen || root.dataset.ready !== 'true') return false;
  const imgs = [...root.querySelectorAll('img.gif')];
  if (imgs.length !== 8 || !imgs.every(i => i.complete && i.naturalWidth > 0)) return false;
  const api = performance.getEntriesByType('resource').filter(e => e.name.includes('/advance'));
  const last = api[api.length - 1];
  return { total: performance.now() - window.__t0,
           advance: last ? last.responseEnd - last.startTime : null };
}"""


def percentile(xs: list[float], q: float) -> float:
    s = sorted(xs)
    k = (len(s) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--steps", type=int, default=1200)
    ap.add_argument("--seed", type=int, default=7)
    args = ap.parse_args()
    ensure_frontend_built()
    rng = random.Random(args.seed)
    totals: list[float] = []
    advances: list[float] = []
    with (
        tempfile.TemporaryDirectory() as tmp,
        running_server(
            Path(tmp) / "data", workers=args.workers, log=Path(tmp) / "server.log"
        ) as base,
        sync_playwright() as p,
    ):
        browser = launch_chromium(p)
        page = browser.new_page(viewport=VIEWPORT, base_url=base)
        page.set_default_timeout(60_000)
        page.goto("/swarm-chemistry")
        page.get_by_label("Seed").fill(str(args.seed))
        page.get_by_text("More options").click()
        page.get_by_label("Steps per run").fill(str(args.steps))
        page.get_by_role("button", name="Start Swarm Chemistry session").click()
        page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
        for run in range(args.runs + 1):  # run 0 warms the worker processes up (JIT, caches)
            gen = page.locator(GRID).get_attribute("data-generation")
            for tile in rng.sample(range(1, 9), 2):
                page.get_by_role("button", name=f"Select swarm {tile}", exact=True).click()
            page.evaluate(ARM)
            page.get_by_role("button", name="Advance", exact=True).click()
            res = page.wait_for_function(DONE, arg=[GRID, gen], polling="raf").json_value()
            if run == 0:
                continue
            totals.append(res["total"] / 1000)
            if res["advance"] is not None:
                advances.append(res["advance"] / 1000)
            time.sleep(0.3)
        browser.close()
    cpu = platform.processor() or platform.machine()
    print(
        f"machine: {platform.system()} {cpu}, {os.cpu_count()} cores; server workers "
        f"{args.workers}; {args.steps} ticks, 24 agents; Chromium at 1280x800"
    )
    print(f"Advance click -> 8 new animations shown, {len(totals)} runs (after 1 warm-up):")
    print(
        f"  p50 {statistics.median(totals):.3f} s   p90 {percentile(totals, 0.9):.3f} s   "
        f"mean {statistics.mean(totals):.3f} s   min {min(totals):.3f} s   "
        f"max {max(totals):.3f} s   (goal p50 < 1.5 s)"
    )
    if advances:
        print(f"  of which POST /advance: p50 {statistics.median(advances) * 1000:.0f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
