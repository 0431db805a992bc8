"""What a user meets: no issue numbers in any file of the repository (users cannot see the
tracker: a file says what a thing is), no study module in the installed package, nothing in
the package importing the studies, one name per built-in maze everywhere."""

from __future__ import annotations

import ast
import os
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
#: A tracker reference: "issue" or "issues", then a number after spaces, "#" or "-", in any
#: case. (The self-test below builds its examples at run time, so this file holds none.)
ISSUE = re.compile(r"\bissues?[\s#-]*\d+", re.IGNORECASE)
#: The modules that moved to studies/ (and must not come back into the package).
STUDY_MODULES = {"extensions", "transfer", "memory", "outcomes", "report", "places", "suite"}


#: What the issue-number check reads: text files by suffix, and these by name.
TEXT_SUFFIXES = {".md", ".py", ".pyi", ".cpp", ".hpp", ".h", ".inc", ".txt", ".toml", ".yaml"}
TEXT_SUFFIXES |= {".ini", ".cfg", ".sh"}
TEXT_NAMES = {"Makefile", "CMakeLists.txt"}
#: Folders a walk of the tree skips: build output, environments, run folders, caches.
NOT_SOURCES = {"build", "dist", "runs", "sweeps", "node_modules", "__pycache__"}


def walk_tree() -> list[Path]:
    """The repository's files without git: the tree, less hidden folders and build output."""
    found = []
    for root, folders, names in os.walk(REPO):
        folders[:] = [
            f
            for f in folders
            if not f.startswith(".") and f not in NOT_SOURCES and not f.endswith(".egg-info")
        ]
        found += [Path(root) / name for name in names]
    return sorted(found)


def repository_files() -> list[Path]:
    """Every file of the repository: what git tracks (CI runs on a clean checkout, so git is
    there); without git (an unpacked archive), :func:`walk_tree`."""
    try:
        listed = subprocess.run(
            ["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        return walk_tree()
    return [REPO / name for name in listed.decode("utf-8").split("\0") if name]


def text_files() -> list[Path]:
    return [
        p
        for p in repository_files()
        if (p.suffix in TEXT_SUFFIXES or p.name in TEXT_NAMES) and p.is_file()
    ]


#: What starts a wrapped line of a comment or a quote, so that a mention split over two lines
#: (the word ending one line, its number starting the next) reads as one.
CONTINUATION = re.compile(r"^\s*(?://+|#+|\*|>)?\s*")


def mentions(text: str) -> list[tuple[int, str]]:
    """(line number, line) of each mention that starts on that line, within the line or running
    into the next."""
    lines = text.splitlines()
    found = []
    for n, line in enumerate(lines, 1):
        following = CONTINUATION.sub("", lines[n]) if n < len(lines) else ""
        joined = f"{line.rstrip()} {following}"
        if any(m.start() < len(line.rstrip()) for m in ISSUE.finditer(joined)):
            found.append((n, line.strip()))
    return found


def issue_mentions(path: Path) -> list[str]:
    data = path.read_bytes()
    if b"\0" in data:  # binary, whatever its name
        return []
    text = data.decode("utf-8", errors="replace")
    return [f"{path.relative_to(REPO)}:{n}: {line}" for n, line in mentions(text)]


def test_the_pattern_finds_what_it_should():
    n = 12  # the examples are built here, so that the file itself holds no mention
    for text in (f"issue {n}", f"Issue #{n}", f"issues {n} and 6", f"(issue {n})", f"issue-{n}"):
        assert ISSUE.search(text), text
    for text in (f"fixed in Issue #{n}.", f"(issues {n}, 6)", f"ISSUE{n}", f"issue # {n}"):
        assert ISSUE.search(text), text
    for text in ("an issue with 12 walls", "tissue 5", "issue-free", "the issue's bar"):
        assert not ISSUE.search(text), text
    # Wrapped over two lines, in prose, a C++ or Python comment, a quote: found where it starts.
    for text in (
        "meets the\nissue",
        "// fixed in the\n// issue",
        "# see\n#   issues",
        "> the\n> Issue #",
    ):
        assert mentions(f"{text}\n{n}'s bar\nmore") == [(2, text.split("\n")[1].strip())], text
    assert mentions(f"an issue\n\n{n} walls") == []  # a paragraph apart
    assert mentions(f"one issue\nno {n}") == []


def test_the_issue_check_reads_every_kind_of_source():
    files = {str(p.relative_to(REPO)) for p in text_files()}
    for name in ("README.md", "CHANGELOG.md", "Makefile", "CMakeLists.txt", "pyproject.toml"):
        assert name in files, name
    for name in (
        "docs/results/suite.md",
        "studies/report/results.template.md",
        "tests/cpp/test_maze.cpp",
        "cpp/src/detail/fields.hpp",
        "bindings/busy.hpp",
        "tools/bench/CMakeLists.txt",
        "python/gtsom_nav/config/config.py",
    ):
        assert name in files, name
    assert not [f for f in files if f.endswith((".png", ".gz"))]


def test_without_git_the_issue_check_walks_the_tree(monkeypatch):
    tracked = set(text_files())

    def no_git(*args, **kwargs):
        raise FileNotFoundError("git")

    monkeypatch.setattr(subprocess, "run", no_git)
    walked = set(text_files())
    assert tracked <= walked, sorted(str(p) for p in tracked - walked)


def test_no_issue_numbers_in_any_file_of_the_repository():
    found = [m for path in text_files() for m in issue_mentions(path)]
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
