"""The package's layout (the layer order of gtsom_nav/__init__.py's docstring): every import of
every module of gtsom_nav, function-level ones included, read with ast. No import cycle between
modules, no import from a higher layer, no private name (``_x``) imported from another module;
``import gtsom_nav`` stays light; no file grows past 600 lines. The C++ tree: no source of the
core past 400 lines, the private detail/ layer below every public header (tracker numbers,
in every file: test_product.py)."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

import gtsom_nav

PACKAGE = Path(gtsom_nav.__file__).resolve().parent
REPO = Path(__file__).resolve().parents[2]

#: The layers, lowest first; a module is in the layer of its first name below gtsom_nav. A
#: module may import from its own layer and the ones below.
LAYERS = [
    {"_core"},
    {"io", "analysis"},
    {"config"},
    {"plots"},
    {"envs"},
    {"experiments"},
    {"ros"},  # the ROS 2 node and simulator: over the agent and its run folder
    {"cli"},
    {"__init__", "__main__"},  # the facade, and python -m gtsom_nav
]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


MODULES = modules()


def layer(module: str) -> int:
    parts = module.split(".")
    if len(parts) == 1:
        return RANK["__init__"]
    return RANK[parts[1]]


def imports(module: str, path: Path) -> list[tuple[str, str | None, int]]:
    """``(module imported, name imported from it or None, line)`` of every gtsom_nav import."""
    found = []
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(a.name, None, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative: resolve against this module's package
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            for a in node.names:
                found.append((base, a.name, node.lineno))
    return [f for f in found if f[0] == "gtsom_nav" or f[0].startswith("gtsom_nav.")]


def edges() -> dict[str, set[str]]:
    """Module -> the modules of gtsom_nav it imports (a name that is a submodule counts as
    that submodule; the parent packages Python imports on the way are not counted)."""
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    for module, path in MODULES.items():
        for target, name, _ in imports(module, path):
            sub = f"{target}.{name}" if name else None
            graph[module].add(sub if sub in MODULES or sub == "gtsom_nav._core" else target)
    return graph


def test_every_module_has_a_layer():
    assert "gtsom_nav.experiments.sweep" in MODULES and "gtsom_nav.io.files" in MODULES
    for module in MODULES:
        layer(module)  # KeyError: a new top-level module or package needs a place in LAYERS


def test_no_module_imports_from_a_higher_layer():
    upward = [
        f"{module} (layer {layer(module)}) imports {target} (layer {layer(target)})"
        for module, targets in edges().items()
        for target in targets
        if target != "gtsom_nav" and layer(target) > layer(module)
    ]
    # The facade is the top: nothing below imports it.
    upward += [
        f"{module} imports the facade gtsom_nav"
        for module, targets in edges().items()
        if "gtsom_nav" in targets and module not in ("gtsom_nav", "gtsom_nav.__main__")
        for target, name, _ in imports(module, MODULES[module])
        if target == "gtsom_nav" and name != "_core"
    ]
    assert not upward, "\n".join(sorted(set(upward)))


def test_no_import_cycles():
    graph = edges()
    cycles = []
    state: dict[str, int] = {}  # 1: on the stack, 2: done

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if nxt not in graph:
                continue
            if state.get(nxt) == 1:
                cycles.append(" -> ".join([*stack[stack.index(nxt) :], nxt]))
            elif nxt not in state:
                visit(nxt, [*stack, nxt])
        state[node] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module, [module])
    assert not cycles, "\n".join(cycles)


def is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__") and name != "_core"


def test_no_private_name_is_imported_from_another_module():
    private = []
    for module, path in MODULES.items():
        for target, name, line in imports(module, path):
            if any(is_private(part) for part in target.split(".")):
                private.append(f"{module}:{line} imports from {target}")
            if name is not None and is_private(name):
                private.append(f"{module}:{line} imports {name} from {target}")
    assert not private, "\n".join(private)


def test_the_checks_see_function_level_and_relative_imports(tmp_path):
    probe = tmp_path / "probe.py"  # read as if it were gtsom_nav/io/probe.py
    probe.write_text(
        "import os\n"
        "def f():\n"
        "    from gtsom_nav.cli.args import _x\n"
        "    from .. import plots\n"
        "    import gtsom_nav.experiments.sweep\n"
    )
    found = [(target, name) for target, name, _ in imports("gtsom_nav.io.probe", probe)]
    assert found == [
        ("gtsom_nav.cli.args", "_x"),
        ("gtsom_nav", "plots"),
        ("gtsom_nav.experiments.sweep", None),
    ]
    assert is_private("_x") and not is_private("_core") and not is_private("__version__")


def test_import_gtsom_nav_stays_light():
    heavy = ("matplotlib", "torch", "stable_baselines3", "ray", "PIL", "yaml")
    ours = ("gtsom_nav.experiments", "gtsom_nav.plots", "gtsom_nav.cli")
    code = (
        "import sys, gtsom_nav, gymnasium\n"
        "gymnasium.make('gtsom_nav/Maze-v0').reset(seed=0)\n"
        f"print(sorted(m for m in sys.modules if m.split('.')[0] in {heavy!r} "
        f"or m.startswith({ours!r})))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    # Making the env imports the env and the render module, nothing of the upper layers.
    assert out.strip() == "[]", out


@pytest.mark.parametrize(
    ("folder", "patterns"),
    [
        ("python/gtsom_nav", ("*.py",)),
        ("tests/python", ("*.py",)),
        ("tools", ("*.py",)),
        ("cpp", ("*.cpp", "*.hpp")),
        ("bindings", ("*.cpp", "*.hpp")),
        ("tests/cpp", ("*.cpp", "*.hpp")),
    ],
)
def test_no_file_grows_past_600_lines(folder, patterns):
    root = REPO / folder
    assert root.is_dir(), f"{folder}: missing (the tests run from a checkout)"
    long = {
        str(p.relative_to(REPO)): n
        for pattern in patterns
        for p in root.rglob(pattern)
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > 600
    }
    assert not long, long


# ---- the C++ tree ---------------------------------------------------------------------------

CPP_SOURCES = sorted(
    p for pattern in ("*.cpp", "*.hpp") for p in (REPO / "cpp" / "src").rglob(pattern)
)
#: An include of a public header: #include "gtsom_nav/..." or <gtsom_nav/...>.
PUBLIC_INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]gtsom_nav/', re.MULTILINE)


def test_the_cpp_checks_see_what_they_look_for():
    assert len(CPP_SOURCES) > 30 and REPO / "cpp/src/detail/fields.hpp" in CPP_SOURCES
    assert PUBLIC_INCLUDE.search('#include <cmath>\n#include "gtsom_nav/world.hpp"\n')
    assert PUBLIC_INCLUDE.search("#  include <gtsom_nav/types.hpp>")
    assert not PUBLIC_INCLUDE.search('#include "detail/require.hpp"\n// gtsom_nav/world.hpp')


def test_no_core_source_grows_past_400_lines():
    long = {
        str(p.relative_to(REPO)): n
        for p in CPP_SOURCES
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > 400
    }
    assert not long, long


def test_the_private_detail_layer_includes_no_public_header():
    # detail/ sits below the public headers: each header lists its own struct's fields, and
    # detail/fields.hpp derives checks and checkpoints from any such list without knowing it.
    detail = sorted((REPO / "cpp" / "src" / "detail").glob("*"))
    assert detail, "cpp/src/detail: missing"
    upward = [
        str(p.relative_to(REPO))
        for p in detail
        if PUBLIC_INCLUDE.search(p.read_text(encoding="utf-8"))
    ]
    assert not upward, upward
