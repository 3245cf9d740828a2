"""The layout keeps its promises: imports flow one way, no cycles, short modules, one RNG registry.

Read from the source with ``ast`` (nothing is imported), so a violation names the file and line.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "backend" / "swarmatlas"

#: Layers, lowest first: a module may import its own package and anything of a lower layer.
LAYERS: list[set[str]] = [
    {"defaults", "errors", "rng", "__init__"},
    {"genome"},
    {"capability"},  # capability models: numpy, defaults, errors and genome only
    {"config", "gallery", "sim"},
    {"render", "store", "swarmsim_export"},
    {"representations", "learning"},
    {"search", "training"},
    {"clustering", "workers"},
    {"sessions"},
    {"experiments", "studies", "robustness"},
    {"share"},  # a report holds the robustness figures computed for its discoveries
    {"pyapi"},  # import swarmatlas as sa: may use any layer below; nothing imports it
    {"api"},
    {"cli"},
]
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}
MAX_LINES = 420  # "about 400"


def modules() -> Iterator[tuple[str, Path]]:
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        name = ".".join(rel.parts)
        yield name.removesuffix(".__init__"), path


def top_level_imports(path: Path) -> Iterator[tuple[int, str]]:
    """``(line, module)`` of the imports a module runs when it is imported (not in functions,
    not under ``if TYPE_CHECKING``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            continue
        for sub in ast.walk(node) if isinstance(node, ast.Try | ast.If) else [node]:
            if isinstance(sub, ast.Import):
                for alias in sub.names:
                    yield sub.lineno, alias.name
            elif isinstance(sub, ast.ImportFrom) and sub.module and sub.level == 0:
                yield sub.lineno, sub.module


def package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def test_every_package_has_a_layer() -> None:
    missing = {package_of(m) for m, _ in modules()} - set(RANK)
    assert not missing, f"give these packages a layer in LAYERS: {sorted(missing)}"


def test_imports_flow_one_way() -> None:
    bad = []
    for name, path in modules():
        here = package_of(name)
        for line, target in top_level_imports(path):
            if not target.startswith("swarmatlas.") and target != "swarmatlas":
                continue
            there = package_of(target)
            if there != here and RANK[there] >= RANK[here]:
                bad.append(f"{path.relative_to(PACKAGE)}:{line} ({here}) imports {target}")
    assert not bad, "imports against the layering:\n" + "\n".join(bad)


def test_nothing_imports_the_api_and_sessions_never_do() -> None:
    bad = []
    for name, path in modules():
        if package_of(name) in {"api", "cli"}:
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):  # function-level imports count here too
            target = node.module if isinstance(node, ast.ImportFrom) else None
            if target and target.startswith(("swarmatlas.api", "swarmatlas.cli")):
                bad.append(f"{path.relative_to(PACKAGE)}:{node.lineno} imports {target}")
    assert not bad, "\n".join(bad)


def test_the_simulator_imports_nothing_else_of_ours() -> None:
    allowed = {"sim", "capability", "genome", "defaults", "errors", "rng", "__init__"}
    for name, path in modules():
        if package_of(name) != "sim":
            continue
        for line, target in top_level_imports(path):
            if target.startswith("swarmatlas."):
                assert package_of(target) in allowed, f"{path}:{line} imports {target}"


def test_no_import_cycles() -> None:
    graph: dict[str, set[str]] = {}
    names = {m for m, _ in modules()}
    for name, path in modules():
        deps = set()
        for _, target in top_level_imports(path):
            # "from swarmatlas.x import y" may name a module x.y or a thing of x
            while target and target not in names:
                target = target.rpartition(".")[0]
            if target and target != name and target.startswith("swarmatlas"):
                deps.add(target)
        graph[name] = deps
    state: dict[str, int] = {}

    def visit(node: str, trail: list[str]) -> None:
        state[node] = 1
        for dep in sorted(graph.get(node, ())):
            if dep == "swarmatlas" or node.startswith(dep + "."):
                continue  # a package's own __init__
            if state.get(dep) == 1:
                pytest.fail("import cycle: " + " -> ".join([*trail, node, dep]))
            if dep not in state:
                visit(dep, [*trail, node])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [])


def test_modules_stay_short() -> None:
    long = [
        f"{path.relative_to(PACKAGE)}: {n} lines"
        for _, path in modules()
        if (n := len(path.read_text(encoding="utf-8").splitlines())) > MAX_LINES
    ]
    assert not long, "split these modules:\n" + "\n".join(long)


def test_random_streams_name_a_registered_purpose() -> None:
    """Every derived stream names a :class:`swarmatlas.rng.Purpose`; no module writes a purpose
    code of its own, so two modules cannot draw the same numbers for different things."""
    bad = []
    for name, path in modules():
        if name == "swarmatlas.rng":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            func = ast.unparse(node.func)
            where = f"{path.relative_to(PACKAGE)}:{node.lineno}"
            if func.endswith("default_rng") and node.args and isinstance(node.args[0], ast.List):
                bad.append(f"{where}: default_rng([...]) outside rng.py; use derive_rng")
            if func.endswith(("derive_rng", "derive_seeds")):
                # a Purpose member, or a parameter passing one through (typed Purpose)
                purposes = [a for a in node.args if "purpose" in ast.unparse(a).lower()]
                if not purposes:
                    bad.append(f"{where}: {func}(...) names no Purpose")
    assert not bad, "\n".join(bad)


def test_purpose_codes_are_unique_and_never_renumbered() -> None:
    from swarmatlas.rng import Purpose

    # these codes are in every saved run's bytes: changing one changes every result
    assert {p.name: int(p) for p in Purpose} == {
        "NOVELTY_INIT": 0,
        "NOVELTY_SEEDS": 1,
        "NOVELTY_BREED": 2,
        "RANDOM_GENOMES": 10,
        "RANDOM_SEEDS": 11,
        "HIL_RAND_GENOMES": 20,
        "HIL_RAND_SEEDS": 21,
        "CHEMISTRY_BREED": 30,
        "CHEMISTRY_SEEDS": 31,
        "CLUSTER_CLARA": 40,
        "CLUSTER_LANCZOS": 41,
        "CLUSTER_PROBE_DATA": 42,
        "GUIDED_DENSITY_REFERENCE": 55,
        "GUIDED_COVERAGE": 56,
        "SIM_SENSOR_NOISE": 60,
        "SIM_WHEEL_GAINS": 61,
        "TRAINING_DATASET": 9100,
        "TRAINING_TRIPLETS": 9200,
        "TRAINING_SSL_DATASET": 9300,
        "TRAINING_SSL": 9400,
    }
