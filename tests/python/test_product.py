"""What a user meets: no issue numbers where a reader looks for what a thing is (README.md,
docs/design.md, the package's sources), no study module in the installed package, nothing in
the package importing the studies, one name per built-in maze everywhere."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import pytest

import gtsom_nav
from gtsom_nav import Maze, load_maze
from gtsom_nav.io.mazes import builtin_names

REPO = Path(__file__).resolve().parents[2]
PACKAGE = Path(gtsom_nav.__file__).resolve().parent
#: "issue 12", "issue #12", "Issue 12's", "issues 11/12".
ISSUE = re.compile(r"\bissues?\s+#?\d+", re.IGNORECASE)
#: The modules that moved to studies/ (and must not come back into the package).
STUDY_MODULES = {"extensions", "transfer", "memory", "outcomes", "report", "places", "suite"}


def issue_mentions(path: Path) -> list[str]:
    return [
        f"{path.relative_to(REPO)}:{n}: {line.strip()}"
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if ISSUE.search(line)
    ]


def test_the_pattern_finds_what_it_should():
    for text in ("issue 12", "Issue #6", "issues 11 and 12", "(issue 15)"):
        assert ISSUE.search(text), text
    for text in ("an issue with 12 walls", "tissue 5", "issue-free"):
        assert not ISSUE.search(text), text


def test_no_issue_numbers_in_the_readme_the_design_and_the_package():
    sources = [REPO / "README.md", REPO / "docs" / "design.md"]
    sources += sorted((REPO / "python" / "gtsom_nav").rglob("*.py"))
    sources += sorted((REPO / "python" / "gtsom_nav").rglob("*.toml"))
    found = [m for path in sources for m in issue_mentions(path)]
    assert not found, "\n".join(found)


def installed_files() -> list[str]:
    files = metadata.files("gtsom-nav") or []
    return [str(f) for f in files]


def test_the_installed_package_holds_no_study_module():
    files = installed_files()
    assert any(f.endswith("gtsom_nav/config/config.py") for f in files)  # the listing works
    assert not [f for f in files if f.startswith("studies/") or "/studies/" in f]
    package_modules = {
        Path(f).stem
        for f in files
        if f.startswith("gtsom_nav/") and (f.endswith(".py") or f.endswith(".toml"))
    }
    assert not (package_modules & (STUDY_MODULES | {"working", "shared"})), sorted(
        package_modules & (STUDY_MODULES | {"working", "shared"})
    )
    # The installed tree agrees with the record.
    on_disk = {p.stem for p in PACKAGE.rglob("*.py")} | {p.stem for p in PACKAGE.rglob("*.toml")}
    assert not (on_disk & (STUDY_MODULES | {"working", "shared"}))


def test_nothing_in_the_package_imports_the_studies():
    offenders = []
    for path in sorted((REPO / "python" / "gtsom_nav").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                names = [node.module]
            offenders += [
                f"{path.relative_to(REPO)}:{node.lineno}: {n}"
                for n in names
                if n == "studies" or n.startswith("studies.")
            ]
    assert not offenders, "\n".join(offenders)


def test_the_studies_import_the_library():
    import studies.run_suite  # the studies/ folder is importable in the tests (pytest's pythonpath)

    assert studies.run_suite.__file__.startswith(str(REPO / "studies"))


def maze_key(m: Maze) -> tuple:
    """What makes two mazes the same: every wall, start and the goal (Maze.content_hash)."""
    return (m.content_hash, m.walls_array().tolist())


@pytest.mark.parametrize("name", Maze.builtin_names())
def test_maze_builtin_and_load_maze_give_the_same_maze(name):
    maze = Maze.builtin(name)
    assert maze.name == name
    assert maze_key(maze) == maze_key(load_maze(name))


def test_maze_builtin_refuses_another_name_listing_every_built_in():
    with pytest.raises(ValueError, match=r"unknown built-in maze 'facutly'; known: .*faculty"):
        Maze.builtin("facutly")


def test_gtsom_nav_mazes_lists_what_load_maze_takes():
    out = subprocess.run(
        [sys.executable, "-m", "gtsom_nav", "mazes"], capture_output=True, text=True, check=True
    ).stdout
    listed = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert listed == builtin_names() == Maze.builtin_names()
    assert {"cross", "labyrinth", "faculty", "office"} <= set(listed)
    for name in listed:
        assert load_maze(name).name == name


def test_pre_commit_runs_the_linters_of_make_lint_at_the_pinned_versions():
    import yaml

    pins = dict(
        line.split("==")
        for line in (REPO / "tools" / "dev-requirements.txt").read_text().splitlines()
        if "==" in line and not line.startswith("#")
    )
    config = yaml.safe_load((REPO / ".pre-commit-config.yaml").read_text())
    hooks = [h for repo in config["repos"] for h in repo["hooks"]]
    entries = {h["entry"] for h in hooks}
    makefile = (REPO / "Makefile").read_text()
    for entry in entries:  # each hook is a command `make lint` runs
        assert entry in makefile, entry
    assert {"ruff check", "ruff format --check", "clang-format --dry-run --Werror"} <= entries
    for hook in hooks:
        for dep in hook["additional_dependencies"]:
            name, version = dep.split("==")
            assert pins[name] == version, dep
