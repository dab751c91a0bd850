"""The package's layers import one way, downward (DESIGN.md §1: the physics at the bottom, the ROS nodes
and the CLI on top), and no modules import each other in a circle.

Every module under exo_gait/ is parsed (never imported): each `import` and `from ... import`
anywhere in it counts, inside functions and under `if TYPE_CHECKING:` too, relative imports resolved
against the module's package. A module may import modules of its own layer or of lower ones.
"""
from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = "exo_gait"
ROOT = Path(__file__).resolve().parents[1] / PACKAGE

LAYERS = (
    ("exo_gait", "exo_gait.errors", "exo_gait.resources"),
    ("exo_gait.physics",),
    ("exo_gait.control",),
    ("exo_gait.bags",),
    ("exo_gait.rollout",),
    ("exo_gait.evaluation",),
    ("exo_gait.learning",),
    ("exo_gait.experiments",),
    ("exo_gait.ros",),
    ("exo_gait.cli", "exo_gait.demo", "exo_gait.__main__"),
)
"""Bottom to top: a module (or package) named here, and every module inside a package named here,
sits on that layer; the package itself (its __init__) only on the first."""


def module_name(path: Path, root: Path = ROOT) -> str:
    """exo_gait/physics/sim.py -> exo_gait.physics.sim; a package's __init__.py is the package."""
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def package_modules(root: Path = ROOT) -> dict[str, Path]:
    """Every module of the package: dotted name -> file."""
    return {module_name(p, root): p for p in sorted(root.rglob("*.py"))}


def imported_names(module: str, source: str, is_package: bool) -> list[tuple[str, int]]:
    """(dotted name, line) of everything `source` imports, at any depth of its syntax tree: `import
    a.b` gives a.b; `from a import b, c` gives a.b and a.c (b may be a module or a name in a);
    relative imports are resolved against the package of `module`."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                package = module.split(".") if is_package else module.split(".")[:-1]
                package = package[: len(package) - (node.level - 1)]
                base = ".".join(package + ([node.module] if node.module else []))
            out += [(f"{base}.{alias.name}" if alias.name != "*" else base, node.lineno) for alias in node.names]
    return out


def resolve(name: str, modules) -> str | None:
    """The module of the package that importing `name` names: the longest leading part of it that is
    a module (exo_gait.physics.model.DOF_NAMES -> exo_gait.physics.model); None outside the package."""
    parts = name.split(".")
    for end in range(len(parts), 0, -1):
        candidate = ".".join(parts[:end])
        if candidate in modules:
            return candidate
    return None


def import_graph(root: Path = ROOT) -> dict[str, dict[str, int]]:
    """module -> {module of the package it imports: line of the first such import}."""
    modules = package_modules(root)
    graph: dict[str, dict[str, int]] = {}
    for name, path in modules.items():
        edges = graph.setdefault(name, {})
        for imported, line in imported_names(name, path.read_text(encoding="utf-8"), path.name == "__init__.py"):
            target = resolve(imported, modules)
            if target is not None and target != name:
                edges.setdefault(target, line)
    return graph


def layer_of(module: str) -> int | None:
    """Index in LAYERS (0 the bottom) of the longest entry that is `module` or a package holding it;
    the bare package only matches itself. None when no entry does."""
    best = None
    for index, entries in enumerate(LAYERS):
        for entry in entries:
            if module == entry or (entry != PACKAGE and module.startswith(entry + ".")):
                if best is None or len(entry) > best[1]:
                    best = (index, len(entry))
    return None if best is None else best[0]


def layer_label(index: int) -> str:
    return f"layer {index + 1} ({', '.join(LAYERS[index])})"


def cycles(graph: dict[str, dict[str, int]]) -> list[list[str]]:
    """One cycle (its modules in import order, the first repeated at the end) per strongly connected
    group of modules that import each other, found with Tarjan's algorithm."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    groups: list[set[str]] = []

    def connect(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.add(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(group)

    for v in sorted(graph):
        if v not in index:
            connect(v)

    found = []
    for group in groups:
        start = min(group)
        path, seen = [start], {start}

        def walk(v: str) -> bool:
            for w in sorted(graph.get(v, {})):
                if w == start:
                    return True
                if w in group and w not in seen:
                    seen.add(w)
                    path.append(w)
                    if walk(w):
                        return True
                    path.pop()
            return False

        walk(start)
        found.append(path + [start])
    return found


def test_the_scan_counts_imports_inside_functions_and_resolves_relative_ones():
    source = (
        "from __future__ import annotations\n"
        "import exo_gait.physics.sim as sim\n"
        "from . import reflex\n"
        "from ..evaluation.metrics import dtw\n"
        "def later():\n"
        "    from exo_gait.learning import policy_file\n"
        "    return policy_file\n"
    )
    names = [n for n, _ in imported_names("exo_gait.control.walker", source, is_package=False)]
    assert names == ["__future__.annotations", "exo_gait.physics.sim", "exo_gait.control.reflex",
                     "exo_gait.evaluation.metrics.dtw", "exo_gait.learning.policy_file"]
    assert [n for n, _ in imported_names("exo_gait.control", "from .reflex import X", is_package=True)] == \
        ["exo_gait.control.reflex.X"]
    modules = {"exo_gait", "exo_gait.physics", "exo_gait.physics.model"}
    assert resolve("exo_gait.physics.model.DOF_NAMES", modules) == "exo_gait.physics.model"
    assert resolve("numpy.linalg", modules) is None


def test_the_cycle_report_names_the_modules_in_import_order():
    graph = {"a": {"b": 1}, "b": {"c": 1}, "c": {"a": 1, "d": 1}, "d": {}}
    assert cycles(graph) == [["a", "b", "c", "a"]]
    assert cycles({"a": {"b": 1}, "b": {}}) == []


def test_every_module_sits_on_a_layer():
    unplaced = sorted(m for m in import_graph() if layer_of(m) is None)
    assert not unplaced, (f"modules on no layer: {unplaced}; add their package to LAYERS in tests/test_layers.py "
                          "where DESIGN.md §1 puts it")


def test_no_module_imports_a_higher_layer():
    graph = import_graph()
    upward = []
    for module, edges in sorted(graph.items()):
        here = layer_of(module)
        for target, line in sorted(edges.items()):
            there = layer_of(target)
            if here is not None and there is not None and there > here:
                upward.append(f"{module} (line {line}) imports {target}: {layer_label(here)} imports {layer_label(there)}")
    assert not upward, ("modules import a higher layer; move what they need down to where both can reach it "
                        "(STYLE.md):\n  " + "\n  ".join(upward))


def test_modules_import_each_other_without_cycles():
    graph = import_graph()
    found = cycles(graph)
    shown = [" -> ".join(f"{a} (line {graph[a][b]})" for a, b in zip(c, c[1:])) + f" -> {c[-1]}" for c in found]
    assert not found, "modules import each other in a circle:\n  " + "\n  ".join(shown)
