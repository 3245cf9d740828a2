"""``swarmatlas models``: the capability-model presets, one line each; ``models show NAME|FILE``
prints a model's JSON and its genome layout (gene names and what each may hold)."""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING

from swarmatlas.cli.common import fail
from swarmatlas.errors import InvalidInputError

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel

#: What each preset is, in a few words (the numbers follow from the model itself).
PRESET_TITLES: dict[str, str] = {
    "paper": "the paper's heterogeneous swarm",
    "homogeneous": "one behaviour type (Brown et al.'s homogeneous swarm)",
    "three-types": "three behaviour types, splits in multiples of 4",
    "four-types": "four behaviour types, splits in multiples of 4",
    "two-sensor": "GECCO 2023: one type, a second sensor whose angle is a gene",
    "fov-noisy": "a HeRo-like field-of-view sensor with false positives and negatives",
    "large": "the paper's model at N = 96",
}


def add_models_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "models",
        help="list the capability models (presets); `models show NAME` prints one",
        description="List the capability-model presets, or show one model (a preset or a JSON "
        "file): its JSON and its genome layout.",
    )
    p.add_argument(
        "action",
        nargs="?",
        choices=("list", "show"),
        default="list",
        metavar="ACTION",
        help="list (the default): every preset, one line each; show: one model",
    )
    p.add_argument(
        "model",
        nargs="?",
        default=None,
        metavar="MODEL",
        help="with show: a preset name or a JSON file of a model",
    )
    p.set_defaults(func=run_models)


def describe(model: CapabilityModel) -> str:
    """One line: the preset's title (if any), then M, N, the sensors and the genome's length."""
    from swarmatlas.capability.resolve import preset_name

    sensors = ", ".join(_sensor_text(model, k) for k in range(model.n_sensors))
    facts = (
        f"{model.n_types} type{'s' if model.n_types > 1 else ''}, {model.n_agents} agents "
        f"({len(model.splits)} split{'s' if len(model.splits) > 1 else ''}), {sensors}, "
        f"{model.genome_length} genes"
    )
    name = preset_name(model)
    title = PRESET_TITLES.get(name) if name is not None else None
    return f"{title}: {facts}" if title else facts


def _sensor_text(model: CapabilityModel, k: int) -> str:
    s = model.sensors[k]
    kind = "line of sight" if s.kind == "line-of-sight" else f"field of view +-{s.half_angle:g} rad"
    parts = [kind]
    if s.range != float("inf"):
        parts.append(f"range {s.range:g}")
    if s.sees is not None:
        parts.append(f"sees type {'ABCD'[s.sees]} only")
    if s.false_positive or s.false_negative:
        parts.append(f"fp {s.false_positive:g} fn {s.false_negative:g}")
    if k in model.angle_genes:
        parts.append("angle a gene")
    return f"sensor {k}: " + " ".join(parts)


def layout_lines(model: CapabilityModel) -> list[str]:
    """One line per gene: index, name and what it may hold."""
    lo, hi = min(model.wheel_values), max(model.wheel_values)
    lines = []
    for i, name in enumerate(model.gene_names):
        if i < model.n_wheel_genes:
            what = f"wheel speed in [{lo:g}, {hi:g}] ({len(model.wheel_values)} values drawn)"
        elif i < model.n_wheel_genes + model.n_split_genes:
            what = "fraction of the agents in (0, 1); the fractions add up to less than 1"
        else:
            a, b = min(model.angle_values), max(model.angle_values)
            what = f"sensor angle in [{a:.4g}, {b:.4g}] rad ({len(model.angle_values)} values)"
        lines.append(f"  {i:>2}  {name:<16} {what}")
    return lines


def run_models(args: argparse.Namespace) -> int:
    from swarmatlas.capability import PRESETS, load_model

    if args.action == "list":
        if args.model is not None:
            return fail(f"models list takes no model; use `swarmatlas models show {args.model}`")
        width = max(len(n) for n in PRESETS)
        for name, model in PRESETS.items():
            print(f"{name:<{width}}  {describe(model)}")
        return 0
    if args.model is None:
        return fail("models show needs a model: a preset name or a FILE.json")
    try:
        model = load_model(args.model)
    except InvalidInputError as exc:
        where = "" if exc.field in (None, "", "model") else f" (field {exc.field})"
        return fail(f"model{where}: {exc}")
    print(json.dumps(model.to_json(), indent=2))
    print(f"\n{model.name}: {describe(model)}")
    print(f"genome layout ({model.genome_length} genes):")
    print("\n".join(layout_lines(model)))
    if model.splits:
        shown = " ".join("(" + ",".join(map(str, s)) + ")" for s in model.splits)
        print(f"splits (whole agents per type): {shown}")
    return 0
