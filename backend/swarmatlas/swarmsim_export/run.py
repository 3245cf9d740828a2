"""Run a world file in swarmsim itself, headless, and read back what it ran (needs the extra).

:func:`run_world` loads the file with swarmsim's own loader (``config_from_yaml``, or
``config_from_dict`` of a JSON file), builds the world with ``World_from_config`` and runs it
with swarmsim's own loop (``swarmsim.world.simulate.main``, ``show_gui=False``, SDL's dummy video
driver) until the file's ``stop_at``; a subscriber records every agent's pose and sensor state
after each step. Used by the test and by ``benchmarks/bench_swarmsim.py``; the exporter never
imports swarmsim.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.sim.kernels import AGENT_RADIUS, CLAMP_HI, CLAMP_LO
from swarmatlas.swarmsim_export import compat

#: Pixels per world unit in swarmsim's window (its default, 100, is for worlds in metres; ours
#: is 500 units wide: a 750-pixel arena).
VIEWPORT_ZOOM = 1.5
EXTRA_HINT = "install the swarmsim extra: pip install 'swarmatlas[swarmsim]'"


class SwarmsimMissingError(InvalidInputError):
    """swarmsim is not installed (or cannot be imported); the message names the extra."""


@dataclass(frozen=True)
class SwarmsimRun:
    """What swarmsim ran, read from its own objects.

    Attributes:
        positions: ``(steps + 1, N, 2) float64`` world units, frame 0 the loaded poses, frame t
            the poses after swarmsim's step t.
        headings: ``(steps + 1, N) float64`` radians (swarmsim does not wrap them either).
        sensors: ``(steps + 1, N) uint8`` each agent's sensor state after that step.
        teams: ``(N,)`` each agent's ``team`` ("A" / "B"), in population order.
        names: ``(N,)`` each agent's ``name``.
        controllers: ``(N, 4) float64`` each agent's controller list ``[v0, omega0, v1, omega1]``.
        agent_types: the class name of each agent; sensor_types: of each agent's first sensor.
        radii: ``(N,) float64``; sensor_theta, sensor_range: ``(N,) float64``.
        steps: the steps swarmsim's loop ran (``world.total_steps``); dt: its time step.
        version: swarmsim's version.
    """

    positions: np.ndarray
    headings: np.ndarray
    sensors: np.ndarray
    teams: tuple[str, ...]
    names: tuple[str, ...]
    controllers: np.ndarray
    agent_types: tuple[str, ...]
    sensor_types: tuple[str, ...]
    radii: np.ndarray
    sensor_theta: np.ndarray
    sensor_range: np.ndarray
    steps: int
    dt: float
    version: str


def import_swarmsim(*, headless: bool = True) -> Any:
    """swarmsim's world modules ``(World_from_config, config_from_dict, config_from_yaml,
    main)``; :class:`SwarmsimMissingError` naming the extra when it cannot be imported.
    ``headless``: SDL's dummy video driver, so no window can open (unless one is set)."""
    if headless:
        os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")  # swarmsim plays no sound
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    compat.install()
    try:
        from swarmsim.world.simulate import main
        from swarmsim.world.World import World_from_config, config_from_dict, config_from_yaml
    except ImportError as exc:
        raise SwarmsimMissingError(f"swarmsim cannot be imported ({exc}); {EXTRA_HINT}") from None
    return World_from_config, config_from_dict, config_from_yaml, main


def swarmsim_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("swarmsim")
    except PackageNotFoundError:
        return "not installed"


class _Recorder:
    """A swarmsim world subscriber: ``notify(world, screen)`` after every step."""

    def __init__(self, world: Any, capacity: int) -> None:
        n = len(world.population)
        self.positions = np.zeros((capacity, n, 2))
        self.headings = np.zeros((capacity, n))
        self.sensors = np.zeros((capacity, n), dtype=np.uint8)
        self.frames = 0
        self.notify(world, None)

    def notify(self, world: Any, screen: Any) -> None:
        if self.frames >= self.positions.shape[0]:
            raise RuntimeError("swarmsim ran more steps than the world's stop_at asks")
        f = self.frames
        for i, agent in enumerate(world.population):
            self.positions[f, i] = agent.pos
            self.headings[f, i] = agent.angle
            self.sensors[f, i] = int(agent.sensors[0].current_state)
        self.frames += 1


def load_config(path: Path) -> Any:
    """swarmsim's config object of a ``.yaml``/``.yml`` or ``.json`` world file."""
    _, config_from_dict, config_from_yaml, _ = import_swarmsim()
    if path.suffix.lower() == ".json":
        return config_from_dict(json.loads(path.read_text(encoding="utf-8")))
    return config_from_yaml(path)


def run_world(path: Path, *, walls: bool = False) -> SwarmsimRun:
    """Load and run the world file at ``path`` in swarmsim, headless, for its ``stop_at``.

    ``walls``: a diagnostic beyond the file (which cannot hold walls): add swarmsim's own
    ``Wall`` around our arena in Python first (see :func:`add_walls`).
    """
    World_from_config, _, _, main = import_swarmsim()
    config = load_config(Path(path))
    world = World_from_config(config)
    world.setup()
    if walls:
        add_walls(world)
    steps = int(config.stop_at) + 1  # swarmsim's loop stops after step stop_at + 1
    recorder = _Recorder(world, steps + 1)
    main(world, show_gui=False, subscribers=[recorder])
    return _read_back(world, recorder)


def add_walls(world: Any) -> None:
    """Our arena's walls, as near as swarmsim comes: its ``Wall`` rectangle from 15 to 485 (each
    edge pushes a centre nearer than the radius to radius + 1 away, so centres stay in about
    [21, 479]; ours are clamped to [20, 480]), and every starting centre clamped to [20, 480] as
    our first tick does (a centre outside the rectangle would stay outside)."""
    from swarmsim.world.objects.Wall import Wall

    lo = CLAMP_LO - AGENT_RADIUS
    side = CLAMP_HI + AGENT_RADIUS - lo
    world.objects.append(Wall(world, lo, lo, side, side))
    for agent in world.population:
        agent.pos = np.clip(np.asarray(agent.pos, dtype=float), CLAMP_LO, CLAMP_HI)


def open_world(path: Path) -> int:
    """Open the world file in swarmsim's own window (its GUI: pause with space, step with the
    right arrow); returns the steps run when the window is closed or ``stop_at`` is reached."""
    World_from_config, _, _, main = import_swarmsim(headless=False)
    world = World_from_config(load_config(Path(path)))
    main(world, show_gui=True, viewport_zoom=VIEWPORT_ZOOM)
    return int(world.total_steps)


def _read_back(world: Any, rec: _Recorder) -> SwarmsimRun:
    pop = list(world.population)
    frames = rec.frames
    return SwarmsimRun(
        positions=rec.positions[:frames],
        headings=rec.headings[:frames],
        sensors=rec.sensors[:frames],
        teams=tuple(str(a.team) for a in pop),
        names=tuple(str(a.name) for a in pop),
        controllers=np.array([list(a.controller.controller_as_list) for a in pop], dtype=float),
        agent_types=tuple(type(a).__name__ for a in pop),
        sensor_types=tuple(type(a.sensors[0]).__name__ for a in pop),
        radii=np.array([a.radius for a in pop], dtype=float),
        sensor_theta=np.array([a.sensors[0].theta for a in pop], dtype=float),
        sensor_range=np.array([a.sensors[0].r for a in pop], dtype=float),
        steps=int(world.total_steps),
        dt=float(world.dt),
        version=swarmsim_version(),
    )
