"""``swarmatlas simulate``: run (genome, seed) pairs and print features, renders on request."""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

from swarmatlas.cli.animation import add_animation_options, animation_check, write_animation
from swarmatlas.cli.common import fail, parse_seeds, positive_int
from swarmatlas.cli.model_args import add_model_option, model_from_args
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import (
    DEFAULT_AGENTS,
    DEFAULT_STEPS,
    MAX_AGENTS,
    MAX_STEPS,
    GenomeError,
    format_genome,
    parse_genome,
)


def add_simulate_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate genomes and print their behaviour vectors",
        description=(
            "Simulate every (genome, seed) pair (genomes in input order, each with every seed) "
            "and print the behaviour vectors. Genomes are 9 numbers "
            "vA_l0,vA_r0,vA_l1,vA_r1,vB_l0,vB_r0,vB_l1,vB_r1,eta; the paper's notation "
            "[0.5, -0.7, ..., 8/24] is accepted too. With --model, genomes are in that model's "
            "layout (`swarmatlas models show NAME` lists its genes)."
        ),
    )
    add_model_option(p, "to simulate under")
    p.add_argument(
        "--counts",
        default=None,
        metavar="N0,N1,...",
        help="with --model: whole agents per type (adding up to the model's N); sets every "
        "genome's split genes",
    )
    p.add_argument(
        "--genome", action="append", default=[], metavar="G0,...,G8", help="a genome (repeatable)"
    )
    p.add_argument(
        "--genomes",
        type=Path,
        metavar="FILE.csv",
        help="a CSV file with one genome (9 numbers) per row; a header row is skipped",
    )
    p.add_argument(
        "--seed",
        type=parse_seeds,
        default=[0],
        metavar="0[,1,...]",
        help="seeds of the initial placement (comma list or range a-b; default 0)",
    )
    p.add_argument("--steps", type=positive_int("--steps", 1, MAX_STEPS), default=DEFAULT_STEPS)
    p.add_argument(
        "--agents",
        type=positive_int("--agents", 2, MAX_AGENTS),
        default=None,
        help=f"agents per swarm (default {DEFAULT_AGENTS}; a model other than the paper's sets "
        "its own)",
    )
    p.add_argument(
        "--gif",
        "--animation",
        dest="gif",
        type=Path,
        metavar="PATH",
        help="write an animation, a GIF unless --format says otherwise (with several runs: "
        "PATH-<run>.<suffix>)",
    )
    add_animation_options(p)
    p.add_argument(
        "--png",
        type=Path,
        metavar="PATH",
        help="write a PNG of the last frame (with several runs: PATH-<run>.png)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object per run")
    p.add_argument(
        "--representation",
        action="append",
        default=[],
        metavar="NAME",
        help="also compute this behaviour representation (repeatable); its vector is added to "
        "the JSON 'features' object under NAME",
    )
    p.set_defaults(func=run_simulate)


def read_genomes_csv(path: Path) -> list[np.ndarray]:
    """Genomes from a CSV file, one per row; a first row that is not numbers is a header."""
    if not path.is_file():
        raise GenomeError(f"--genomes: no such file {str(path)!r}")
    genomes = []
    with path.open(newline="") as fh:
        for line_no, row in enumerate(csv.reader(fh), start=1):
            cells = [c.strip() for c in row if c.strip()]
            if not cells:
                continue
            plain = _plain_genome(cells)
            if plain is not None:
                genomes.append(plain)
                continue
            try:
                genomes.append(parse_genome(",".join(cells)))
            except GenomeError as exc:
                if line_no == 1 and not _numeric(cells[0]):
                    continue  # a header row
                raise GenomeError(f"{path}:{line_no}: {exc}") from None
    return genomes


_PLAIN_CHARS = frozenset("0123456789+-.eE")


def _plain_genome(cells: list[str]) -> np.ndarray | None:
    """The genome of 9 plain decimal numbers that :func:`parse_genome` would return, or None.

    Over the characters ``0-9 + - . e E`` Python's ``float`` accepts exactly the numbers that
    ``parse_genome`` accepts, with the same value; anything else (fractions, brackets, a header,
    an invalid genome, whose message names the gene) goes to ``parse_genome``. A tenth of its
    time on a long file.
    """
    if len(cells) != 9 or not all(_PLAIN_CHARS.issuperset(c) for c in cells):
        return None
    try:
        values = [float(c) for c in cells]
    except ValueError:
        return None
    v = values[:8]
    if not (all(-1.0 <= x <= 1.0 for x in v) and 0.0 < values[8] < 1.0):
        return None  # includes inf and nan
    return np.array(values, dtype=np.float64)


def _numeric(cell: str) -> bool:
    try:
        float(cell.split("/")[0])
    except ValueError:
        return False
    return True


def _numbered(path: Path, index: int, many: bool) -> Path:
    return path.with_name(f"{path.stem}-{index}{path.suffix}") if many else path


def run_simulate(args: argparse.Namespace) -> int:
    from swarmatlas.sim.simulate import check_run_size, simulate_batch

    try:
        model = model_from_args(args)
    except InvalidInputError as exc:
        return fail(str(exc))
    if not model.is_paper:
        from swarmatlas.cli.simulate_model import run_model_simulate

        return run_model_simulate(args, model)
    if args.counts is not None:
        return fail("--counts is for --model other than the paper's (the paper's genome has eta)")
    args.agents = DEFAULT_AGENTS if args.agents is None else args.agents

    try:
        genomes = [parse_genome(text) for text in args.genome]
        if args.genomes is not None:
            genomes.extend(read_genomes_csv(args.genomes))
    except GenomeError as exc:
        return fail(str(exc))
    if not genomes:
        return fail("give at least one --genome or a --genomes FILE.csv")
    pairs = [(g, s) for g in genomes for s in args.seed]
    if args.gif is not None and (problem := animation_check(args)) is not None:
        return fail(problem)
    want_traj = args.gif is not None or args.png is not None
    try:
        reps = _representations(args.representation)
    except ValueError as exc:
        return fail(str(exc))
    want_traj = want_traj or any(_needs_trajectory(r) for r in reps)
    all_genomes = np.array([g for g, _ in pairs], dtype=np.float64)
    all_seeds = np.array([s for _, s in pairs], dtype=np.int64)
    if not reps and not want_traj:
        # Plain output: simulate in chunks, each next chunk in a background thread while this one
        # prints (the kernel releases the GIL), so printing costs no extra wall time.
        try:  # the checks of simulate_batch, before anything is printed
            check_run_size(args.agents, args.steps)
            if (all_seeds < 0).any():
                first = int(all_seeds[all_seeds < 0][0])
                raise GenomeError(f"seeds must be non-negative integers, got {first}")
        except GenomeError as exc:
            return fail(str(exc))
        for batch in _chunked(all_genomes, all_seeds, args.agents, args.steps):
            _write_batch(batch, {}, args.json)
        return 0
    try:
        batch = simulate_batch(
            all_genomes, all_seeds, n_agents=args.agents, steps=args.steps, trajectory=want_traj
        )
    except GenomeError as exc:
        return fail(str(exc))
    try:
        extra = {r.name: r.embed(batch) for r in reps}
    except ValueError as exc:
        return fail(str(exc))
    many = len(pairs) > 1
    if args.gif is not None or args.png is not None:
        from swarmatlas.render.gif import render_png

        assert batch.trajectories is not None
        for b, traj in enumerate(batch.trajectories):
            if args.gif is not None:
                write_animation(traj, _numbered(args.gif, b, many), args)
            if args.png is not None:
                render_png(traj, _numbered(args.png, b, many))
    _write_batch(batch, extra, args.json)
    return 0


#: Simulations per chunk of the plain output path: large enough that each call keeps both
#: threads busy to its end, small enough to print while the next one runs.
CHUNK = 256
#: The last chunks halve down to this size, so little printing is left when the work is done.
LAST_CHUNK = 16


def chunk_bounds(total: int) -> list[tuple[int, int]]:
    """``[(start, end), ...]`` covering ``range(total)`` in order: chunks of ``CHUNK``, then
    halving ones, so the last chunk's printing (which nothing overlaps) is short."""
    bounds, start = [], 0
    while start < total:
        left = total - start
        size = CHUNK if left >= 2 * CHUNK else max(LAST_CHUNK, -(-left // 2))
        end = min(total, start + size)
        bounds.append((start, end))
        start = end
    return bounds


def _chunked(genomes: np.ndarray, seeds: np.ndarray, n_agents: int, steps: int):
    """The batches of :func:`chunk_bounds`, in order; chunk k + 1 runs while k is consumed."""
    from concurrent.futures import ThreadPoolExecutor

    from swarmatlas.sim.simulate import simulate_batch

    def run(bound: tuple[int, int]):
        start, end = bound
        return simulate_batch(genomes[start:end], seeds[start:end], n_agents=n_agents, steps=steps)

    bounds = chunk_bounds(genomes.shape[0])
    switch = sys.getswitchinterval()
    # The printing thread holds the GIL most of the time; the simulating one needs it briefly
    # around each chunk and should not wait the default 5 ms for every handover.
    sys.setswitchinterval(1e-4)
    try:
        with ThreadPoolExecutor(max_workers=1) as ex:
            pending = ex.submit(run, bounds[0]) if bounds else None
            for k in range(len(bounds)):
                assert pending is not None
                batch = pending.result()
                if k + 1 < len(bounds):
                    pending = ex.submit(run, bounds[k + 1])
                yield batch
    finally:
        sys.setswitchinterval(switch)


def _write_batch(batch, extra: dict, as_json: bool) -> None:
    """Print every run of ``batch``: JSON lines (see :func:`result_json`) or the text form."""
    out = sys.stdout
    if as_json and not extra:
        from swarmatlas.cli.floatrepr import json_lines

        fast = json_lines(batch)  # the bytes of the json.dumps lines below, five times sooner
        if fast is not None:
            if hasattr(out, "buffer"):
                out.flush()
                out.buffer.write(fast)
            else:  # a text stream (tests capture one)
                out.write(fast.decode())
            return
    if as_json:
        lines = []
        for b in range(len(batch)):
            obj = _batch_json(batch, b)
            for name, vectors in extra.items():
                obj["features"][name] = [float(x) for x in vectors[b]]
            lines.append(json.dumps(obj) + "\n")
        out.write("".join(lines))
        return
    for b in range(len(batch)):
        res = batch.result(b)
        out.write(
            f"{format_genome(res.genome)} seed={res.seed} "
            f"counts={res.counts[0]}+{res.counts[1]}"
            f"\n  agnostic {_fmt(res.agnostic)}\n  aware    {_fmt(res.aware)}\n"
        )
        for name, vectors in extra.items():
            out.write(f"  {name} {_fmt(vectors[b])}\n")


def _batch_json(batch, b: int) -> dict:
    """:func:`result_json` of ``batch.result(b)``, the same object built straight from the batch's
    arrays (``tolist`` gives the same Python floats and ints, in a tenth of the time)."""
    return {
        "genome": batch.genomes[b].tolist(),
        "seed": int(batch.seeds[b]),
        "steps": int(batch.steps),
        "n_agents": int(batch.n_agents),
        "counts": batch.counts[b].tolist(),
        "features": {"agnostic": batch.aware[b, 10:15].tolist(), "aware": batch.aware[b].tolist()},
        "final": {
            "positions": batch.final_positions[b].tolist(),
            "headings": batch.final_headings[b].tolist(),
            "types": batch.types[b].tolist(),
        },
    }


# --- --representation NAME (issue #6) ---------------------------------------------------------
def _representations(names: list[str]) -> list:
    """The named representations, in order, each once (RepresentationError is a ValueError)."""
    from swarmatlas.cli.common import weight_files
    from swarmatlas.representations import get_representation

    weights = weight_files()
    return [get_representation(n, weights) for n in dict.fromkeys(names)]


def _needs_trajectory(rep) -> bool:
    from swarmatlas.representations.base import needs_trajectory

    return needs_trajectory(rep)


def _fmt(v: np.ndarray) -> str:
    return " ".join(f"{x:+.4f}" for x in v)


def result_json(res) -> dict:
    """The documented JSON object of one run (docs/reference/cli.md, "What simulate prints")."""
    return {
        "genome": [float(x) for x in res.genome],
        "seed": int(res.seed),
        "steps": int(res.steps),
        "n_agents": int(res.n_agents),
        "counts": [int(res.counts[0]), int(res.counts[1])],
        "features": {
            "agnostic": [float(x) for x in res.agnostic],
            "aware": [float(x) for x in res.aware],
        },
        "final": {
            "positions": [[float(x), float(y)] for x, y in res.final_positions],
            "headings": [float(h) for h in res.final_headings],
            "types": [int(t) for t in res.types],
        },
    }
