"""Maze from Python: built-ins, ASCII text and files, ROS map_server maps, and every bad input."""

import math
import pickle

import numpy as np
import pytest

from conftest import room_pixels
from gtsom_nav import Goal, Maze, Pose2D, Segment
from gtsom_nav.io.mazes import load_maze


def test_builtins():
    names = Maze.builtin_names()
    assert names == sorted(names)
    assert {"cross", "t_maze", "corridor", "labyrinth"} <= set(names)
    for n in names:
        m = Maze.builtin(n)
        assert m.name == n
        assert len(m.walls) > 0 and len(m.starts) > 0
    with pytest.raises(ValueError, match=r"unknown built-in maze 'maze9'.*cross"):
        Maze.builtin("maze9")


def test_cross_geometry():
    m = Maze.builtin("cross")
    assert tuple(m.bounds) == (-4.0, -4.0, 4.0, 4.0)
    assert tuple(m.goal) == (0.0, 3.5, 0.3)
    assert len(m.starts) == 3
    for s in m.starts:
        assert math.hypot(s.x, s.y) == pytest.approx(3.5)
        # facing the centre
        assert math.cos(s.theta) == pytest.approx(-s.x / 3.5, abs=1e-12)
        assert math.sin(s.theta) == pytest.approx(-s.y / 3.5, abs=1e-12)
    w = m.walls_array()
    assert w.shape == (12, 4) and w.dtype == np.float64
    assert m.clearance(0.0, 0.0) == pytest.approx(math.sqrt(0.5))


def test_walls_array_is_a_copy():
    m = Maze.builtin("cross")
    w = m.walls_array()
    w[:] = 0
    assert m.walls_array()[0, 0] == -4.0
    m.goal.radius = 5.0  # a copy: the validated maze cannot be changed
    m.starts[0].x = 0.0
    assert m.goal.radius == 0.3 and m.starts[0].x == 3.5


def test_constructor_accepts_arrays_tuples_and_objects():
    c = Maze.builtin("cross")
    a = Maze(c.walls_array(), [(3.5, 0.0, math.pi)], (0.0, 3.5), name="mine")
    b = Maze(c.walls, [Pose2D(3.5, 0.0, math.pi)], Goal(0.0, 3.5, 0.3), name="mine")
    assert np.array_equal(a.walls_array(), b.walls_array())
    assert a.goal == b.goal
    assert a.walls[0] == Segment((-4.0, 0.5), (-0.5, 0.5))
    assert "mine" in repr(a)


def test_constructor_errors():
    c = Maze.builtin("cross")
    w = c.walls_array()
    with pytest.raises(ValueError, match="no wall"):
        Maze(np.zeros((0, 4)), c.starts, c.goal)
    with pytest.raises(ValueError, match="no start"):
        Maze(w, [], c.goal)
    with pytest.raises(ValueError, match=r"shape \(N, 4\)"):
        Maze(np.zeros((3, 3)), c.starts, c.goal)
    with pytest.raises(TypeError, match="starts"):
        Maze(w, "abc", c.goal)
    with pytest.raises(ValueError, match=r"starts\[0\]"):
        Maze(w, [(1.0,)], c.goal)
    with pytest.raises(ValueError, match=r"goal at .* outside"):
        Maze(w, c.starts, (0.0, 9.0))
    with pytest.raises(ValueError, match=r"start 0 .*\(0\.1 m away"):
        Maze(w, [(2.0, 0.4, 0.0)], c.goal)
    far = np.vstack([w, [[0.0, 0.0, 1e39, 0.0]]])
    with pytest.raises(ValueError, match="wall 12 lies beyond 100000 m"):
        Maze(far, c.starts, c.goal)
    cut = np.vstack([w, [[-0.5, 2.0, 0.5, 2.0]]])
    with pytest.raises(ValueError, match="unreachable from start 0"):
        Maze(cut, c.starts, c.goal)


def test_pickle_round_trip():
    m = Maze.builtin("labyrinth")
    m2 = pickle.loads(pickle.dumps(m))
    assert np.array_equal(m.walls_array(), m2.walls_array())
    assert m2.goal == m.goal and m2.name == m.name
    assert [tuple(s) for s in m2.starts] == [tuple(s) for s in m.starts]


ROOM = "#######\n#S...G#\n#######\n"


def test_ascii_text_and_frame():
    m = Maze.from_ascii(ROOM, cell_size=0.5)
    assert tuple(m.bounds) == (0.0, 0.0, 3.5, 1.5)
    (s,) = m.starts
    assert (s.x, s.y, s.theta) == (0.75, 0.75, 0.0)
    assert (m.goal.x, m.goal.y) == (2.75, 0.75)
    assert len(m.walls) == 8  # outer and inner outline, merged


@pytest.mark.parametrize(
    "raw",
    [b"\xef\xbb\xbf" + ROOM.encode(), ROOM.encode().replace(b"\n", b"\r")],
    ids=["utf8_bom", "cr_only"],
)
def test_ascii_file_with_a_bom_or_cr_line_ends_reads_as_plain(tmp_path, raw):
    # Regression: both were refused ("unknown character byte 0xef").
    plain = Maze.from_ascii(ROOM)
    p = tmp_path / "room.txt"
    p.write_bytes(raw)
    for m in (Maze.from_ascii(p), load_maze(str(p))):
        assert m.walls == plain.walls
        assert (m.goal.x, m.goal.y) == (plain.goal.x, plain.goal.y)


def test_ascii_file_and_pathlike(tmp_path):
    p = tmp_path / "room.txt"
    p.write_text(ROOM)
    for arg in (p, str(p)):
        m = Maze.from_ascii(arg)
        assert m.name == "room"
        assert len(m.walls) == 8
    assert Maze.from_ascii(p, name="other").name == "other"
    with pytest.raises(FileNotFoundError, match="maze file not found"):
        Maze.from_ascii(tmp_path / "missing.txt")
    with pytest.raises(FileNotFoundError):
        Maze.from_ascii("no newline here, so a path")
    with pytest.raises(TypeError):
        Maze.from_ascii(42)
    # Text read by the caller: source names it in errors, and a str is text even without "\n".
    m = Maze.from_ascii(p.read_text(), name="room", source=str(p))
    assert m.name == "room" and len(m.walls) == 8
    with pytest.raises(ValueError, match=r"room\.txt:1:1: unknown character 'x'"):
        Maze.from_ascii("x#", source=str(p))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("#####\n#S.G#\n##x##\n", r"maze\.txt:3:3: unknown character 'x'"),
        ("#####\n#..G#\n#####\n", r"maze\.txt: no start"),
        ("#####\n#S..#\n#####\n", r"maze\.txt: no goal"),
        ("#####\n#SG.#\n#.G.#\n#####\n", r"maze\.txt:3:3: a second goal .* line 2, column 3"),
        ("#######\n#S.#.G#\n#######\n", r"maze\.txt:2:6: goal is unreachable .* line 2, column 2"),
        ("####\n#S##\n##G#\n####\n", r"maze\.txt:3:3: goal is unreachable"),
        ("\n   \n\n", r"maze\.txt: empty maze"),
        ("S..G\n", r"maze\.txt: no wall"),
    ],
)
def test_ascii_file_errors_name_file_line_column(tmp_path, text, message):
    p = tmp_path / "maze.txt"
    p.write_text(text)
    with pytest.raises(ValueError, match=message):
        Maze.from_ascii(p)


def test_ascii_robot_size_and_arguments():
    with pytest.raises(ValueError, match=r"<text>:2:2: start does not fit a robot of radius 0.15"):
        Maze.from_ascii(ROOM, cell_size=0.25)
    Maze.from_ascii(ROOM, cell_size=0.25, robot_radius=0.1)  # a smaller robot fits
    with pytest.raises(ValueError, match="cell_size"):
        Maze.from_ascii(ROOM, cell_size=-1.0)
    with pytest.raises(ValueError, match="goal_radius"):
        Maze.from_ascii(ROOM, goal_radius=0.0)


def test_occupancy_array_directly():
    grid = room_pixels() == 0
    m = Maze.from_occupancy(grid, 0.1, (0.0, 0.0, 0.0), [(0.5, 0.5, 0.0)], (2.5, 0.5))
    assert tuple(m.bounds) == pytest.approx((0.0, 0.0, 3.0, 1.0))
    with pytest.raises(ValueError, match="2-D"):
        Maze.from_occupancy(grid.ravel(), 0.1, (0, 0, 0), [(0.5, 0.5, 0.0)], (2.5, 0.5))


def test_a_goal_radius_that_holds_a_start_is_refused():
    # Regression: from_ascii(..., goal_radius=10) was accepted in an 8 m maze.
    text = "#########\n#S     G#\n#########\n"
    with pytest.raises(ValueError, match=r"start 0 .* within the goal radius \(10 m\)"):
        Maze.from_ascii(text, goal_radius=10)
    assert Maze.from_ascii(text, goal_radius=0.4).goal.radius == 0.4


def test_content_hash_tells_a_moved_goal_from_a_renamed_maze():
    cross = Maze.builtin("cross")
    g = cross.goal
    moved = Maze(cross.walls, cross.starts, Goal(g.x, g.y - 0.25, g.radius), name="cross")
    renamed = Maze(cross.walls, cross.starts, g, name="mine")
    assert (
        renamed.content_hash == cross.content_hash == pickle.loads(pickle.dumps(cross)).content_hash
    )
    assert moved.content_hash != cross.content_hash
    assert 0 <= cross.content_hash < 2**64


def test_an_agent_checkpoint_refuses_a_maze_whose_goal_moved_under_the_same_name():
    # Regression: Agent.from_bytes checked the maze by name only.
    from gtsom_nav import Agent, AgentParams

    params = AgentParams()
    params.seed = 1
    params.world.max_steps = 30
    cross = Maze.builtin("cross")
    agent = Agent(cross, params)
    agent.run(1)
    data = agent.to_bytes("t")
    g = cross.goal
    moved = Maze(cross.walls, cross.starts, Goal(g.x, g.y - 0.25, g.radius), name="cross")
    with pytest.raises(RuntimeError, match="same name, but its walls, starts or goal differ"):
        Agent.from_bytes(moved, params, data, "t")
    assert Agent.from_bytes(cross, params, data, "t").to_bytes("t") == data
