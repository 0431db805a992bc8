"""Fuzzing the ASCII maze parser: ``Maze.from_ascii`` on text and on files, and ``load_maze``.

The properties: any text (random, or a valid maze mutated by byte flips, truncations,
insertions, deletions and splices) either gives a maze that is truly valid (finite walls on
the grid's cell edges, every start and the goal on a free cell of the grid, navigable by the
default robot), or raises ValueError (FileNotFoundError only for a missing file); a file and
its text give the same maze; the file loaders' errors name the file.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import gtsom_nav as gn
from gtsom_nav._core import DEFAULT_GOAL_RADIUS, DEFAULT_ROBOT_RADIUS
from gtsom_nav.io import load_maze

VALID = [
    "#######\n#S...G#\n#######\n",
    "#########\n#>..#...#\n#.#.#.#.#\n#.#...#G#\n#########\n",
    "  ####\n  #G#\n###.#\n#^..#\n#####",
    "#####\r\n#v#G#\r\n#...#\r\n#####\r\n",
    "\ufeff#####\n#S.G#\n#####\n",
]
HEADINGS = (0.0, math.pi / 2, math.pi, -math.pi / 2)


def grid_of(text: str) -> tuple[int, int]:
    """(width, height) of the maze's grid, as the parser counts them: lines split at LF, CRLF
    or CR, blank lines at either end dropped."""
    text = text[1:] if text.startswith("\ufeff") else text
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    while lines and not lines[0].strip(" "):
        lines.pop(0)
    while lines and not lines[-1].strip(" "):
        lines.pop()
    return max(len(line) for line in lines), len(lines)


def check_valid(m: gn.Maze, text: str, cell: float = 1.0) -> None:
    """A parsed maze is truly valid: see the module docstring."""
    width, height = grid_of(text)
    x_max, y_max = width * cell, height * cell
    walls = m.walls_array()
    assert len(walls) >= 4
    assert all(math.isfinite(v) for v in walls.flat)
    assert walls[:, [0, 2]].min() >= 0 and walls[:, [0, 2]].max() <= x_max
    assert walls[:, [1, 3]].min() >= 0 and walls[:, [1, 3]].max() <= y_max
    # Axis-aligned, on the cell edges.
    assert all(x1 == x2 or y1 == y2 for x1, y1, x2, y2 in walls)
    assert all(float(v / cell).is_integer() for v in walls.flat)
    assert m.starts
    for p in [*m.starts, m.goal]:
        assert 0 < p.x < x_max and 0 < p.y < y_max
        assert ((p.x / cell) % 1, (p.y / cell) % 1) == (0.5, 0.5)  # a cell's centre
        assert m.clearance(p.x, p.y) >= cell / 2 - 1e-9  # not in a wall
    assert all(s.theta in HEADINGS for s in m.starts)
    assert m.goal.radius == DEFAULT_GOAL_RADIUS
    m.check_navigable(DEFAULT_ROBOT_RADIUS, DEFAULT_GOAL_RADIUS)


def parse_or_refuse(text: str, cell: float = 1.0) -> gn.Maze | None:
    try:
        m = gn.Maze.from_ascii(text, cell_size=cell, source="<fuzz>")
    except ValueError as e:
        assert str(e).startswith("<fuzz>"), str(e)
        return None
    check_valid(m, text, cell)
    return m


MAZE_CHARS = "#######......    SG><^v\n\n\n\r"
ODD_CHARS = "\x00\t\x0b\x0c\x1b\x7f\ufeff\u00e9\u2028#"


@given(st.text(alphabet=MAZE_CHARS, max_size=120) | st.text(max_size=60))
@example("#S G#\n")  # too narrow for the default robot: refused
@example("\n\n\n   \n")
def test_random_text_parses_to_a_valid_maze_or_raises(text):
    parse_or_refuse("#####\n" + text if text.count("\n") < 2 else text)
    parse_or_refuse(text)


def edits(alphabet: str):
    """One edit of a text: a replaced, inserted or deleted character, a truncation, a splice."""
    return st.tuples(
        st.sampled_from(["replace", "insert", "delete", "truncate", "splice"]),
        st.floats(0, 1),
        st.text(alphabet=alphabet, min_size=1, max_size=4),
        st.floats(0, 1),
    )


def edit(text: str, e) -> str:
    kind, where, s, other = e
    i = int(where * len(text))
    if kind == "replace":
        return text[:i] + s + text[i + len(s) :]
    if kind == "insert":
        return text[:i] + s + text[i:]
    if kind == "delete":
        return text[:i] + text[i + len(s) :]
    if kind == "truncate":
        return text[:i]
    j = int(other * len(text))
    return text[:i] + text[j : j + 8] + text[i:]


@given(
    st.sampled_from(VALID),
    st.lists(edits(MAZE_CHARS + ODD_CHARS), min_size=1, max_size=4),
    st.sampled_from([1.0, 0.5, 2.0]),
)
def test_mutated_mazes_parse_to_valid_mazes_or_raise(text, changes, cell):
    assert parse_or_refuse(text, cell) is not None
    for e in changes:
        text = edit(text, e)
    parse_or_refuse(text, cell)


@given(st.sampled_from([0.0, -1.0, 1e308, -1e308, math.inf, math.nan, 5e-324, 1e-300]))
def test_extreme_sizes_are_refused_or_give_finite_mazes(v):
    for kwargs in ({"cell_size": v}, {"goal_radius": v}, {"robot_radius": v}):
        try:
            m = gn.Maze.from_ascii(VALID[0], **kwargs)
        except ValueError:
            continue
        assert all(math.isfinite(c) for c in m.walls_array().flat)
        assert math.isfinite(m.goal.x) and math.isfinite(m.goal.radius)


@given(
    st.sampled_from(VALID),
    st.lists(st.tuples(st.floats(0, 1), st.binary(min_size=1, max_size=3)), min_size=0, max_size=3),
)
def test_maze_files_read_as_their_text_or_raise_naming_the_file(tmp_path_factory, text, flips):
    """The file readers (C++ Maze.from_ascii(path), Python load_maze(path)) see what the text
    parser sees; errors name the file; bytes that are not UTF-8 are refused, not misread."""
    data = bytearray(text.encode("utf-8"))
    for where, b in flips:
        i = int(where * len(data))
        data[i : i + len(b)] = b
    path = tmp_path_factory.mktemp("maze") / "fuzz.txt"
    path.write_bytes(bytes(data))
    results = []
    for read in (gn.Maze.from_ascii, load_maze):
        try:
            m = read(path if read is gn.Maze.from_ascii else str(path))
        except ValueError as e:
            assert str(path) in str(e), f"{read.__name__}: {e}"
            results.append(None)
            continue
        assert m.name == "fuzz"
        check_valid(m, bytes(data).decode("utf-8"))
        results.append((m.walls, m.starts, tuple(m.goal)))
    assert results[0] == results[1]


def test_a_huge_grid_from_a_small_text_is_refused():
    """One long line and many empty ones: 20000 x 20001 cells (400 million: 400 MB of grid
    and seconds of outlining) from 40 kB of text. Refused by the documented limit."""
    text = "#" * 20000 + "\n" * 20000 + "SG\n"
    with pytest.raises(ValueError, match=r"<text>: .*20000 x 20001 cells.*MAX_GRID_CELLS"):
        gn.Maze.from_ascii(text)
    assert gn._core.MAX_GRID_CELLS == 1 << 24
