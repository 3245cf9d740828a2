"""A run of ours as a world file of ``swarmsim`` 1.2.0 (the authors' simulator): pure, no swarmsim.

:func:`world_config` builds the world as the plain dict swarmsim's config system reads
(``swarmsim.world.World.config_from_dict``); :func:`dump_world` writes it as YAML (what
``config_from_yaml`` loads) or JSON. Writing needs nothing but the standard library, so the
default install exports; only running the file needs the ``swarmsim`` extra.

What maps how (docs/swarmsim.md says why, and what swarmsim cannot express):

- world: ``RectangularWorld`` of ``size`` 500 x 500, ``time_step`` 1.0 (one of our ticks; every
  speed of ours is world units per tick), ``seed`` = our seed, ``stop_at`` = steps - 1 (swarmsim's
  loop runs ``stop_at + 1`` steps). No walls: a swarmsim 1.2.0 world file cannot hold one.
- agents: N ``MazeAgent`` (swarmsim's unicycle robot) written one by one, type A first as ours,
  ``team`` "A" / "B", ``name`` the agent's index, ``position`` / ``angle`` our initial pose
  (:func:`swarmatlas.sim.simulate.initial_poses`, exact to the last bit), ``agent_radius`` 5.0.
- controller: ``Controller`` with the list ``[v0, omega0, v1, omega1]``: the type's wheel speeds
  as our kernel turns them into a speed and a turn rate, v = vl + vr (world units per tick) and
  omega = (vl - vr) / (2 r) (radians per tick), when the sensor sees nothing, then when it sees an
  agent. (swarmsim's ``DiffDriveAgent`` would take the wheel speeds themselves, but in 1.2.0 it
  moves twice a step: its ``step`` first runs ``MazeAgent.step``, which moves the agent taking the
  two wheel speeds for v and omega, then moves it again.)
- sensor: ``BinaryFOVSensor`` with half-angle ``theta`` 0 (one ray) and ``distance`` 10000 (our
  ray has no end; 10000 is 14 times the arena's diagonal). Its own ``BinaryLOSSensor`` is the
  same ray, but 1.2.0 fails on it once it has seen an agent (it reads an ``agent.deleted`` that
  agents do not have).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np

from swarmatlas import __version__
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GENE_NAMES, agent_counts, format_genome, validate_genome
from swarmatlas.sim.kernels import AGENT_RADIUS, AXLE, WORLD_SIZE
from swarmatlas.sim.simulate import check_run_size, initial_poses

#: The swarmsim release these files are written for (the ``swarmsim`` extra pins it).
SWARMSIM_VERSION = "1.2.0"
#: One swarmsim time step is one of our ticks.
TIME_STEP = 1.0
#: The sensor's reach: ours is an infinite ray; swarmsim's needs a range.
SENSOR_RANGE = 10_000.0
#: Body colours when the file is opened in swarmsim's window (type A, type B).
TYPE_COLOURS = ((230, 120, 40), (60, 150, 230))
TEAMS = ("A", "B")
Format = Literal["yaml", "json"]
FORMATS: tuple[str, ...] = ("yaml", "json")


def world_config(
    genome: Sequence[float] | np.ndarray, seed: int, *, n_agents: int, steps: int
) -> dict[str, Any]:
    """The swarmsim world of our run of ``(genome, seed, n_agents, steps)`` as a plain dict.

    Raises:
        GenomeError: an invalid genome, swarm size or step count (the message names it).
        InvalidInputError: a negative seed (``field="seed"``).
    """
    g = validate_genome(genome)
    check_run_size(n_agents, steps)
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InvalidInputError(f"seed must be a non-negative integer, got {seed!r}", field="seed")
    n_a, n_b = agent_counts(float(g[8]), n_agents)
    x, y, theta = initial_poses(int(seed), n_agents)
    agents = [
        _agent(i, 0 if i < n_a else 1, g, float(x[i]), float(y[i]), float(theta[i]))
        for i in range(n_agents)
    ]
    return {
        "type": "RectangularWorld",
        "size": [WORLD_SIZE, WORLD_SIZE],
        "time_step": TIME_STEP,
        "seed": int(seed),
        "stop_at": int(steps) - 1,
        "metadata": {
            "generator": f"swarmatlas {__version__}",
            "swarmsim": SWARMSIM_VERSION,
            "genome": [float(v) for v in g],
            "genome_text": format_genome(g),
            "seed": int(seed),
            "n_agents": int(n_agents),
            "steps": int(steps),
            "counts": [n_a, n_b],
        },
        "agents": agents,
    }


def _agent(i: int, kind: int, g: np.ndarray, x: float, y: float, theta: float) -> dict[str, Any]:
    """Agent i of type ``kind`` (0 = A) with the type's controller ``g[4 kind : 4 kind + 4]``."""
    return {
        "type": "MazeAgent",
        "name": str(i),
        "team": TEAMS[kind],
        "position": [x, y],
        "angle": theta,
        "agent_radius": AGENT_RADIUS,
        "body_color": list(TYPE_COLOURS[kind]),
        "sensors": [{"type": "BinaryFOVSensor", "theta": 0.0, "distance": SENSOR_RANGE}],
        "controller": {"type": "Controller", "controller": unicycle_controller(g, kind)},
    }


def unicycle_controller(genome: np.ndarray, kind: int) -> list[float]:
    """``[v0, omega0, v1, omega1]`` of type ``kind``: for sensor off, then on, the speed
    v = vl + vr and turn rate omega = (vl - vr) / (2 r), computed as our kernel computes them
    (``kernels.initial_state``), so each is the same double."""
    out: list[float] = []
    for s in range(2):
        v_l = float(genome[4 * kind + 2 * s])
        v_r = float(genome[4 * kind + 2 * s + 1])
        out += [v_l + v_r, (v_l - v_r) / AXLE]
    return out


def check_format(fmt: str) -> Format:
    """``fmt`` if it is "yaml" or "json", else InvalidInputError naming ``format``."""
    if fmt not in FORMATS:
        raise InvalidInputError(
            f"format must be one of {', '.join(FORMATS)}, got {fmt!r}", field="format"
        )
    return fmt  # type: ignore[return-value]


def dump_world(config: dict[str, Any], fmt: str = "yaml") -> str:
    """The world as text: YAML (with a header saying how to run it) or JSON (one object)."""
    if check_format(fmt) == "json":
        return json.dumps(config, indent=1) + "\n"
    return _header(config) + "".join(_yaml_lines(config, 0))


def file_name(config: dict[str, Any], fmt: str, stem: str = "swarmatlas") -> str:
    """A download name such as ``swarmatlas-seed7-swarmsim.yaml``."""
    return f"{stem}-seed{config['seed']}-swarmsim.{check_format(fmt)}"


def _header(config: dict[str, Any]) -> str:
    meta = config["metadata"]
    genes = ", ".join(f"{n}={v:g}" for n, v in zip(GENE_NAMES, meta["genome"], strict=True))
    return (
        f"# A SwarmAtlas run as a swarmsim {SWARMSIM_VERSION} world ({meta['generator']}).\n"
        f"# genome {meta['genome_text']}: {genes}\n"
        f"# seed {meta['seed']}, {meta['n_agents']} agents ({meta['counts'][0]} of type A, "
        f"{meta['counts'][1]} of type B), {meta['steps']} steps of one time unit each.\n"
        '# Open it with Python 3.12+ and swarmsim: python -c "from swarmsim.world.World import\n'
        "#   config_from_yaml; from swarmsim.world.simulate import main;\n"
        "#   main(config_from_yaml('THIS.yaml'), viewport_zoom=1.5)\"  (show_gui=False: headless)\n"
        "# or, on any Python: swarmatlas export-swarmsim ... --out THIS.yaml --open (or --run).\n"
        "# Our arena's walls are not in it: a swarmsim world file cannot hold walls. SwarmAtlas's\n"
        "# docs/swarmsim.md has every mapping and where the two simulators differ.\n"
    )


def _scalar(value: Any) -> str:
    """One YAML scalar that PyYAML (YAML 1.1, swarmsim's loader) reads back as the same value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        v = float(value)
        if not math.isfinite(v):
            raise ValueError(f"cannot write {v} to a swarmsim world")
        text = repr(v)
        # YAML 1.1 reads "1e-05" as a string: a float needs a "." before its exponent
        if "e" in text and "." not in text:
            text = text.replace("e", ".0e")
        return text
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a YAML double-quoted scalar
    raise TypeError(f"no YAML scalar for {type(value).__name__}")


def _inline(value: Any) -> bool:
    return isinstance(value, list) and all(not isinstance(v, dict | list) for v in value)


def _yaml_lines(node: Any, indent: int) -> list[str]:
    """Block YAML of a dict of scalars, short lists (inline) and lists of dicts."""
    pad = " " * indent
    lines: list[str] = []
    if isinstance(node, dict):
        for key, value in node.items():
            if isinstance(value, dict) or (isinstance(value, list) and not _inline(value)):
                lines.append(f"{pad}{key}:\n")
                lines.extend(_yaml_lines(value, indent + 2))
            elif isinstance(value, list):
                lines.append(f"{pad}{key}: [{', '.join(_scalar(v) for v in value)}]\n")
            else:
                lines.append(f"{pad}{key}: {_scalar(value)}\n")
        return lines
    for item in node:  # a list of dicts: each "- " then its keys two further in
        body = _yaml_lines(item, indent + 2)
        body[0] = f"{pad}- {body[0].lstrip()}"
        lines.extend(body)
    return lines
