"""Real buildings as worlds: the map cleaning of ROS maps (unknown as wall,
the free-space opening, reachable_only), the packaged ``faculty`` maze and its task, the
reduced-scan GTSOM input (GtsomInputParams, reduce_scans) and the errors of building YAMLs."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest
import yaml
from PIL import Image

from gtsom_nav import Agent, AgentParams, Config, Maze, World, WorldParams, load_maze
from gtsom_nav._core import GtsomInputParams, reduce_scans
from gtsom_nav.cli import main
from gtsom_nav.experiments.run import agent_params, new_agent
from gtsom_nav.io.map_cleanup import disc_offsets, open_free, reachable
from gtsom_nav.io.mazes import PACKAGED_MAZES, builtin_names, packaged_maze_path
from gtsom_nav.io.ros_map import maze_from_ros_map, read_ros_map_walls

FREE, WALL, UNKNOWN = 254, 0, 205


def write_map(tmp_path, pixels, name="b", **keys):
    Image.fromarray(np.asarray(pixels, dtype=np.uint8)).save(tmp_path / f"{name}.pgm")
    doc = {"image": f"{name}.pgm", "resolution": 0.1, "origin": [0.0, 0.0, 0.0]}
    doc.update(keys)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def building_pixels():
    """A 2 x 1 m room (20 x 10 free pixels) inside unknown, with a one-pixel free spike
    running out of it into the unknown (a ray through glass), and a free island beyond."""
    px = np.full((30, 50), UNKNOWN, dtype=np.uint8)
    px[5:17, 5:27] = WALL
    px[6:16, 6:26] = FREE  # the room
    px[10, 26:45] = FREE  # the spike, through the east wall, out into the unknown
    px[20:28, 30:45] = FREE  # an island: a free patch nobody can reach
    return px


# ---- map cleaning --------------------------------------------------------------------------


def bfs(nav, seeds):
    out = np.zeros_like(nav)
    q = deque(s for s in seeds if nav[s])
    for s in q:
        out[s] = True
    while q:
        r, c = q.popleft()
        for rr, cc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if (
                0 <= rr < nav.shape[0]
                and 0 <= cc < nav.shape[1]
                and nav[rr, cc]
                and not out[rr, cc]
            ):
                out[rr, cc] = True
                q.append((rr, cc))
    return out


def test_reachable_is_the_4_connected_flood_fill():
    rng = np.random.default_rng(3)
    for _ in range(20):
        nav = rng.random((40, 37)) < 0.6
        seeds = [tuple(int(v) for v in rng.integers(0, 37, 2)) for _ in range(3)]
        assert (reachable(nav, seeds) == bfs(nav, seeds)).all()
    # Cells touching only at a corner are not connected; a seed on a wall reaches nothing.
    diag = np.eye(4, dtype=bool)
    assert reachable(diag, [(0, 0)]).sum() == 1
    assert not reachable(diag, [(0, 1)]).any()


def test_open_free_closes_what_a_disc_cannot_enter():
    assert disc_offsets(1.5) == [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)]
    assert disc_offsets(0.5) == [(0, 0)]
    nav = np.zeros((20, 30), dtype=bool)
    nav[2:12, 2:12] = True  # a room
    nav[6, 12:28] = True  # a one-pixel spike
    nav[14:16, 2:28] = True  # a two-pixel corridor
    opened = open_free(nav, 1.5)
    assert opened[2:12, 2:12].all()  # the room stays whole, corners included
    assert not opened[6, 12:].any() and not opened[14:16].any()  # spike and corridor closed
    assert (open_free(nav, 0.9) == nav).all()  # a disc of one pixel changes nothing


def test_building_keys_close_spikes_and_islands(tmp_path):
    px = building_pixels()
    task = {"starts": [[1.0, 1.95, 0.0]], "goal": [2.2, 1.5]}
    plain = write_map(tmp_path, px, name="plain", **task)
    # Unknown as free (the default): the robot could leave the room through the unknown.
    open_maze = maze_from_ros_map(plain)
    # Unknown as wall: the room is closed; the spike and the island still cost walls.
    closed = maze_from_ros_map(plain, unknown_is_wall=True)
    keys = {"unknown_is_wall": True, "free_opening": 0.15, "reachable_only": True}
    cleaned = maze_from_ros_map(write_map(tmp_path, px, name="clean", **task, **keys))
    assert len(cleaned.walls) < len(closed.walls)
    m = read_ros_map_walls(tmp_path / "clean.yaml")
    assert m["walls"][10, 27:45].all()  # the spike is wall
    assert not m["walls"][7:15, 7:25].any()  # the room is not
    # reachable_only: the island becomes wall once the starts are known.
    assert m["navigable"][22, 35] and m["reachable_only"]
    # The room is enclosed: rays from the start hit walls within the room.
    ranges = np.asarray(World(cleaned).cast_rays((1.0, 1.95, 0.0)).ranges)
    assert ranges.max() < 2.5
    assert max(World(open_maze).cast_rays((1.0, 1.95, 0.0)).ranges) > 2.5  # the spike and beyond
    # Arguments win over the keys.
    again = maze_from_ros_map(tmp_path / "clean.yaml", unknown_is_wall=False, free_opening=0)
    assert len(again.walls) != len(cleaned.walls)


def test_unknown_is_wall_walls_the_image_border(tmp_path):
    px = np.full((10, 20), FREE, dtype=np.uint8)
    path = write_map(tmp_path, px, starts=[[1.0, 0.5, 0.0]], goal=[1.5, 0.5])
    m = read_ros_map_walls(path, unknown_is_wall=True)
    assert m["walls"][[0, -1], :].all() and m["walls"][:, [0, -1]].all()
    assert not m["walls"][1:-1, 1:-1].any()
    assert not read_ros_map_walls(path)["walls"].any()  # unknown free: no border


@pytest.mark.parametrize(
    ("keys", "message"),
    [
        ({"unknown_is_wall": "yes"}, r"key 'unknown_is_wall' must be true or false"),
        ({"reachable_only": 1}, r"key 'reachable_only' must be true or false"),
        ({"free_opening": -0.1}, r"key 'free_opening' must be >= 0"),
        ({"free_opening": "wide"}, r"key 'free_opening' must be a finite number"),
        # The task from the YAML: errors name the key.
        ({"starts": [[0.45, 1.05, 0.0]]}, r"key 'starts' item 0 .* inside a wall"),
        ({"starts": [[9.0, 9.0, 0.0]]}, r"key 'starts' item 0 .* outside the map"),
        ({"goal": [20.0, 1.0]}, r"key 'goal' .* outside the map"),
        ({"goal": [3.5, 0.5]}, r"key 'goal' .* unreachable from start 0"),
        ({"starts": [[3.5, 1.95, 0.0]]}, r"key 'starts' item 0 .* free_opening \(0.15 m\) closed"),
    ],
)
def test_building_yaml_errors_name_the_file_and_key(tmp_path, keys, message):
    doc = {"starts": [[1.0, 1.95, 0.0]], "goal": [2.2, 1.5]}
    doc.update({"unknown_is_wall": True, "free_opening": 0.15, "reachable_only": True})
    doc.update(keys)
    path = write_map(tmp_path, building_pixels(), name="bad", **doc)
    with pytest.raises(ValueError, match=r"bad\.yaml: " + message):
        maze_from_ros_map(path)


def test_free_opening_argument_is_checked(tmp_path):
    path = write_map(tmp_path, building_pixels(), starts=[[1.0, 1.95, 0.0]], goal=[2.2, 1.5])
    with pytest.raises(ValueError, match=r"b\.yaml: free_opening must be >= 0"):
        maze_from_ros_map(path, free_opening=-1.0)
    with pytest.raises(ValueError, match=r"b\.yaml: free_opening must be a finite number"):
        maze_from_ros_map(path, free_opening=math.nan)


# ---- the packaged faculty building -------------------------------------------------------


@pytest.fixture(scope="module")
def faculty():
    return load_maze("faculty")


def test_faculty_is_a_builtin_name(faculty):
    assert "faculty" in builtin_names() and "cross" in builtin_names()
    assert builtin_names() == sorted(builtin_names())
    assert faculty.name == "faculty"
    assert packaged_maze_path("faculty").is_file() and PACKAGED_MAZES["faculty"] == "faculty.yaml"
    # The same maze as the YAML file given by path (the file's own keys say how).
    assert load_maze(str(packaged_maze_path("faculty"))).content_hash == faculty.content_hash


def test_faculty_map_is_a_real_building(faculty):
    assert 1000 < len(faculty.walls) < 20000  # thousands of walls, handled
    b = faculty.bounds
    assert b.max_x - b.min_x > 50 and b.max_y - b.min_y > 50
    for s in faculty.starts:  # the task crosses the building: tens of metres
        assert math.hypot(s.x - faculty.goal.x, s.y - faculty.goal.y) > 30
    faculty.check_navigable(0.15, faculty.goal.radius)  # the goal reachable from every start


def test_faculty_walls_enclose_every_start_and_the_goal(faculty):
    m = read_ros_map_walls(packaged_maze_path("faculty"))
    points = [(s.x, s.y) for s in faculty.starts] + [(faculty.goal.x, faculty.goal.y)]
    res, (ox, oy, _) = m["resolution"], m["origin"]
    height = m["walls"].shape[0]
    seeds = [(height - 1 - int((y - oy) // res), int((x - ox) // res)) for x, y in points]
    # The free space the starts and the goal are in never reaches the image's border.
    region = bfs(m["free"] & ~m["walls"], seeds)
    assert all(region[s] for s in seeds)
    assert not (region[[0, -1], :].any() or region[:, [0, -1]].any())
    # And every ray from them hits a wall (a ray with no echo reads range_max).
    world = World(faculty, WorldParams(n_rays=720, fov=2 * math.pi, range_max=500.0))
    for x, y in points:
        assert max(world.cast_rays((x, y, 0.0)).ranges) < 200.0


def test_faculty_in_the_cli_and_the_env(tmp_path, capsys):
    assert main(["mazes"]) == 0
    assert "faculty" in capsys.readouterr().out
    out = tmp_path / "run"
    argv = ["run", "--preset", "faculty", "--maze", "faculty", "--episodes", "1"]
    argv += ["--set", "world.max_steps=3"]
    assert main([*argv, "--quiet", "--out", str(out)]) == 0
    assert 'maze = "faculty"' in (out / "config.toml").read_text()
    import gymnasium

    env = gymnasium.make("gtsom_nav/Maze-v0", maze="faculty")
    obs, _ = env.reset(seed=1)
    assert obs.shape == (16,)
    env.close()


# ---- the reduced scan into the GTSOM ---------------------------------------------------------


def test_reduce_scans_by_hand():
    ranges = np.array([[1.0, 2.0, np.nan, np.nan, 9.0, 0.5, 3.0, 3.0]])
    assert reduce_scans(ranges, 4, 4.0).tolist() == [[0.25, 1.0, 0.125, 0.75]]
    assert reduce_scans(ranges, 1, 2.0).tolist() == [[0.25]]
    with pytest.raises(ValueError, match="sectors must be in"):
        reduce_scans(ranges, 0, 1.0)
    with pytest.raises(ValueError, match="clip must be"):
        reduce_scans(ranges, 2, 0.0)
    with pytest.raises(ValueError, match="2-D"):
        reduce_scans(ranges[0], 2, 1.0)


def test_the_agent_feeds_the_gtsom_the_reduced_scan():
    config = Config.preset("faculty")
    params = agent_params(config)
    assert (params.world.n_rays, params.gtsom_input.sectors) == (181, 16)
    agent = Agent(load_maze("faculty"), params)
    assert agent.gtsom.input_dim == 16
    agent.begin_episode(0)
    # The first unit is the first input: the reduction of the scan at start 0.
    scan = np.asarray(agent.world.cast_rays(agent.world.true_pose).ranges)
    first = np.asarray(agent.gtsom.weights)[0, :16]  # the input part (then temporal memory)
    expected = reduce_scans(scan[None, :], 16, params.gtsom_input.clip_range)[0]
    assert np.allclose(first, expected, atol=0.05)  # the range noise (sigma 1 cm) apart
    assert first.min() >= 0.0 and first.max() <= 1.0 and (first == 1.0).any()
    # sectors = 0: the raw scan, n_rays inputs (the paper's setup).
    raw = AgentParams()
    assert Agent(Maze.builtin("cross"), raw).gtsom.input_dim == raw.world.n_rays == 16


def test_gtsom_input_params_are_checked():
    p = AgentParams()
    p.gtsom_input = GtsomInputParams(sectors=17)
    with pytest.raises(ValueError, match=r"gtsom_input\.sectors must be <= world\.n_rays \(16\)"):
        Agent(Maze.builtin("cross"), p)
    with pytest.raises(ValueError, match=r"GtsomInputParams\.clip_range must be in \[0, 10000\]"):
        GtsomInputParams(sectors=4, clip_range=-1.0)
    with pytest.raises(ValueError, match=r"GtsomInputParams\.sectors must be in \[0, 4096\]"):
        GtsomInputParams(sectors=-1)


def test_a_reduced_agent_checkpoint_continues_and_refuses_another_input():
    p = AgentParams()
    p.gtsom_input = GtsomInputParams(sectors=4, clip_range=2.0)
    p.seed = 5
    agent = Agent(Maze.builtin("cross"), p)
    agent.run(3)
    data = agent.to_bytes()
    loaded = Agent.from_bytes(Maze.builtin("cross"), p, data)
    assert [r.total_reward for r in loaded.run(2)] == [r.total_reward for r in agent.run(2)]
    other = AgentParams()
    other.seed = 5
    with pytest.raises(RuntimeError, match="checkpoint network has 4 inputs"):
        Agent.from_bytes(Maze.builtin("cross"), other, data)


def test_new_agent_of_the_faculty_preset():
    agent = new_agent(Config.preset("faculty"))
    assert agent.maze.name == "faculty" and agent.params.mapper.resolution == 0.1
