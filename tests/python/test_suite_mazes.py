"""The packaged ASCII mazes of the suite: four_rooms, zigzag, office, large.

Each is checked for the shape it was drawn to have, computed from its text by the helpers
below (cells, 4-connected regions, doorways), and against the Maze the loader builds, so
that an edit of a file that breaks its design fails here, naming the property."""

from __future__ import annotations

from collections import deque

import gymnasium
import pytest

from gtsom_nav import Config, Maze, load_maze
from gtsom_nav.cli import main
from gtsom_nav.experiments.run import new_agent
from gtsom_nav.io import mazes
from gtsom_nav.io.mazes import (
    PACKAGED_MAZES,
    STUDY_MAZES,
    SUITE,
    builtin_names,
    load_packaged_maze,
    packaged_maze_path,
)

SUITE_ASCII = ("four_rooms", "zigzag", "office", "large")
STEPS = ((0, 1), (1, 0), (0, -1), (-1, 0))

Cell = tuple[int, int]


def free_cells(name: str) -> set[Cell]:
    """The (row, column) of every cell of the packaged maze's text that is not a wall."""
    lines = packaged_maze_path(name).read_text().splitlines()
    return {(r, c) for r, line in enumerate(lines) for c, ch in enumerate(line) if ch != "#"}


def marked(name: str, ch: str) -> list[Cell]:
    lines = packaged_maze_path(name).read_text().splitlines()
    return [(r, c) for r, line in enumerate(lines) for c, x in enumerate(line) if x == ch]


def neighbours(cell: Cell, cells: set[Cell]) -> list[Cell]:
    r, c = cell
    return [(r + dr, c + dc) for dr, dc in STEPS if (r + dr, c + dc) in cells]


def regions(cells: set[Cell]) -> list[set[Cell]]:
    """The 4-connected regions of ``cells``."""
    left, out = set(cells), []
    while left:
        todo, region = [left.pop()], set()
        while todo:
            cell = todo.pop()
            region.add(cell)
            for n in neighbours(cell, left):
                left.discard(n)
                todo.append(n)
        out.append(region)
    return out


def doorways(cells: set[Cell]) -> set[Cell]:
    """Free cells walled on two opposite sides and open on the other two: a 1-cell gap in a
    wall line. In rooms and 2-cell corridors no other free cell is."""
    out = set()
    for r, c in cells:
        ew = (r, c - 1) not in cells and (r, c + 1) not in cells
        ns = (r - 1, c) not in cells and (r + 1, c) not in cells
        if (ew and (r - 1, c) in cells and (r + 1, c) in cells) or (
            ns and (r, c - 1) in cells and (r, c + 1) in cells
        ):
            out.add((r, c))
    return out


def path_length(cells: set[Cell], a: Cell, b: Cell) -> int:
    """Steps of the shortest 4-connected path from a to b through cells."""
    dist, queue = {a: 0}, deque([a])
    while queue:
        cell = queue.popleft()
        for n in neighbours(cell, cells):
            if n not in dist:
                dist[n] = dist[cell] + 1
                queue.append(n)
    return dist[b]


def rooms_and_doors(name: str) -> tuple[list[set[Cell]], set[Cell]]:
    cells = free_cells(name)
    doors = doorways(cells)
    return regions(cells - doors), doors


def region_of(cell: Cell, parts: list[set[Cell]]) -> int:
    return next(i for i, part in enumerate(parts) if cell in part)


# ---- every suite maze ------------------------------------------------------------------------


def test_suite_lists_built_in_names_in_order():
    # Every built-in but the study mazes, once each: the C++ ones first (cross leads), the
    # real building last.
    assert sorted(SUITE + STUDY_MAZES) == builtin_names() and len(set(SUITE)) == len(SUITE)
    assert SUITE[: len(Maze._drawn_names())] == (
        "cross",
        *sorted(set(Maze._drawn_names()) - {"cross"}, key=SUITE.index),
    )
    assert SUITE[-1] == "faculty"
    assert set(SUITE_ASCII) <= set(PACKAGED_MAZES)


@pytest.mark.parametrize("name", SUITE_ASCII)
def test_suite_maze_loads_by_its_name(name):
    maze = load_maze(name)
    assert maze.name == name  # the suite name, not a path
    assert packaged_maze_path(name).suffix == ".txt"
    maze.check_navigable(0.15, maze.goal.radius)
    # The text the loader read, at 1 m a cell: the same walls, starts and goal.
    text = Maze.from_ascii(packaged_maze_path(name).read_text(), name="other")
    assert text.content_hash == maze.content_hash
    b = maze.bounds
    assert b.min_x <= maze.goal.x <= b.max_x and b.min_y <= maze.goal.y <= b.max_y
    assert len(maze.starts) == len(marked(name, "S"))


def test_suite_mazes_differ_and_hash_the_same_on_each_load():
    hashes = {name: load_maze(name).content_hash for name in SUITE_ASCII}
    assert len(set(hashes.values())) == len(SUITE_ASCII)
    assert hashes == {name: load_packaged_maze(name).content_hash for name in SUITE_ASCII}
    # Regression guard, recorded once from the files as committed: a change of any file's
    # walls, starts or goal moves its hash (checkpoints identify their maze by it). Update it
    # on purpose with the file, never to make the test pass.
    assert hashes == {
        "four_rooms": 11748690106203098624,
        "zigzag": 8385057225559263855,
        "office": 12030048631496345295,
        "large": 2170705845196118458,
    }


# ---- the shape of each -----------------------------------------------------------------------


def test_four_rooms_is_four_rooms_joined_by_four_doorways():
    maze = load_maze("four_rooms")
    b = maze.bounds  # 11 x 11 m inside, with its 1 m outer wall
    assert (b.max_x - b.min_x, b.max_y - b.min_y) == (13.0, 13.0)
    rooms, doors = rooms_and_doors("four_rooms")
    # By hand: west-east doors at (3, 6) and (10, 6), north-south at (6, 2) and (7, 9).
    assert doors == {(3, 6), (10, 6), (6, 2), (7, 9)}
    assert sorted(len(room) for room in rooms) == [20, 25, 25, 30]
    # Each door joins two rooms, and the rooms form a ring (each room has two doors).
    joined = [{region_of(n, rooms) for n in neighbours(d, free_cells("four_rooms"))} for d in doors]
    assert all(len(pair) == 2 for pair in joined)
    assert sorted(sum(i in pair for pair in joined) for i in range(4)) == [2, 2, 2, 2]
    # One start in each room but the goal's.
    goal_room = region_of(marked("four_rooms", "G")[0], rooms)
    start_rooms = sorted(region_of(s, rooms) for s in marked("four_rooms", "S"))
    assert start_rooms == sorted(set(range(4)) - {goal_room})


def test_zigzag_is_one_corridor_from_the_start_to_the_goal():
    cells = free_cells("zigzag")
    (start,), (goal,) = marked("zigzag", "S"), marked("zigzag", "G")
    # One corridor, 1 cell wide: no cell has three open sides, and the two ends are S and G.
    degree = {cell: len(neighbours(cell, cells)) for cell in cells}
    assert max(degree.values()) == 2
    assert {cell for cell, d in degree.items() if d == 1} == {start, goal}
    assert len(regions(cells)) == 1
    assert path_length(cells, start, goal) == len(cells) - 1 == 30  # metres, 1 m cells
    # Six 90-degree turns: the cells with one open side along a row and one along a column.
    turns = [
        cell
        for cell in cells
        if degree[cell] == 2 and {n[0] == cell[0] for n in neighbours(cell, cells)} == {True, False}
    ]
    assert len(turns) == 6


def test_office_is_rooms_off_a_corridor():
    maze = load_maze("office")
    b = maze.bounds
    assert (b.max_x - b.min_x, b.max_y - b.min_y) == (21.0, 12.0)
    parts, doors = rooms_and_doors("office")
    corridor = max(parts, key=len)
    rooms = [part for part in parts if part is not corridor]
    assert len(corridor) == 2 * 19 and len(doors) == len(rooms) == 8
    assert sorted(len(room) for room in rooms) == [12] * 8  # 4 x 3 m each
    # Every room has one door, onto the corridor.
    cells = free_cells("office")
    for room in rooms:
        (door,) = [d for d in doors if any(n in room for n in neighbours(d, cells))]
        assert any(n in corridor for n in neighbours(door, cells))
    # The goal in a room; starts in the corridor and in two other rooms.
    goal_part = region_of(marked("office", "G")[0], parts)
    assert parts[goal_part] is not corridor
    start_parts = [region_of(s, parts) for s in marked("office", "S")]
    assert sum(parts[i] is corridor for i in start_parts) == 2
    assert len({i for i in start_parts if parts[i] is not corridor} - {goal_part}) == 2


def test_large_is_a_40_m_maze_with_loops_junctions_and_dead_ends():
    maze = load_maze("large")
    b = maze.bounds
    assert (b.max_x - b.min_x, b.max_y - b.min_y) == (40.0, 40.0)
    assert len(maze.starts) == 4
    cells = free_cells("large")
    # Drawn on a 3 m lattice: 13 x 13 places of 2 x 2 free cells, each pair of neighbours
    # joined by a 2 m opening or walled off; the wall posts between are solid or gone.
    places = [(i, j) for i in range(13) for j in range(13)]
    for i, j in places:
        assert {(3 * i + 1 + a, 3 * j + 1 + d) for a in (0, 1) for d in (0, 1)} <= cells
    links = set()
    for i, j in places:
        for di, dj in ((0, 1), (1, 0)):
            if i + di < 13 and j + dj < 13:
                gap = {(3 * (i + di) + a * dj, 3 * (j + dj) + a * di) for a in (1, 2)}
                assert len(gap & cells) in (0, 2), (i, j, di, dj)
                if gap <= cells:
                    links.add(((i, j), (i + di, j + dj)))
    degree = {p: sum(p in link for link in links) for p in places}
    loops = len(links) - len(places) + 1  # independent cycles of the connected lattice graph
    assert min(degree.values()) >= 1
    assert loops >= 20
    assert sum(d == 1 for d in degree.values()) >= 10  # dead ends
    assert sum(d >= 3 for d in degree.values()) >= 30  # junctions
    # One start in each quadrant, 9 to 16 m from the goal in the middle: from the corners
    # (44 to 50 m) and from 19 to 27 m the grid preset never reached the goal in 500 episodes.
    goal = marked("large", "G")[0]
    starts = marked("large", "S")
    assert {(s[0] // 3 < 6, s[1] // 3 < 6) for s in starts} == {
        (True, True),
        (True, False),
        (False, True),
        (False, False),
    }
    assert (goal[0] // 3, goal[1] // 3) == (6, 6)
    assert sorted(path_length(cells, s, goal) for s in starts) == [9, 12, 12, 16]


# ---- where the names are taken ---------------------------------------------------------------


def test_suite_mazes_in_the_cli_the_config_and_the_env(tmp_path, capsys):
    assert main(["mazes"]) == 0
    listed = {line.split()[0] for line in capsys.readouterr().out.splitlines()}
    assert set(SUITE) <= listed
    out = tmp_path / "run"
    argv = ["run", "--maze", "four_rooms", "--episodes", "1", "--set", "world.max_steps=3"]
    assert main([*argv, "--quiet", "--out", str(out)]) == 0
    assert 'maze = "four_rooms"' in (out / "config.toml").read_text()
    agent = new_agent(Config().set("run.maze", "office"))
    assert agent.maze.name == "office"
    env = gymnasium.make("gtsom_nav/Maze-v0", maze="zigzag")
    env.reset(seed=0)
    assert env.unwrapped.maze.name == "zigzag"
    env.close()


def test_a_bad_packaged_file_names_the_maze_the_file_and_the_line(tmp_path, monkeypatch):
    (tmp_path / "broken.txt").write_text("#####\n#S..#\n#.x.#\n#..G#\n#####\n")
    monkeypatch.setattr(mazes, "PACKAGED_MAZE_DIR", tmp_path)
    monkeypatch.setitem(PACKAGED_MAZES, "broken", "broken.txt")
    assert "broken" in builtin_names()
    with pytest.raises(ValueError, match=r"packaged maze 'broken': .*broken\.txt:3:3: unknown "):
        load_maze("broken")
