"""The temporal-memory study (experiments/memory.py): the twin junctions really look the same to
the short-range sensors and differ to the full-range ones, visits are counted by hand, and a
row is the same for the same seed."""

from __future__ import annotations

import math

import numpy as np
import pytest

import gtsom_nav
from gtsom_nav import Maze
from gtsom_nav.io.mazes import packaged_maze_path
from studies import memory
from studies.presets import study_config


def readings_at(pose: tuple[float, float, float], range_max: float) -> np.ndarray:
    """The noise-free readings of a robot put at ``pose`` in twin_junctions (a maze of the same
    walls with its one start there)."""
    walls = Maze.from_ascii(packaged_maze_path("twin_junctions").read_text())
    start = gtsom_nav.Pose2D(*pose)
    maze = Maze(list(walls.walls), [start], walls.goal, "twin")
    world = gtsom_nav.World(maze, gtsom_nav.WorldParams(range_max=range_max, range_noise_sigma=0))
    return np.array(world.reset_at(0).ranges)


def test_the_junctions_look_the_same_only_to_the_short_range_sensors():
    short_1 = readings_at(memory.J1, memory.TWIN_RANGE)
    short_2 = readings_at(memory.J2, memory.TWIN_RANGE)
    np.testing.assert_allclose(short_1, short_2, atol=1e-6)
    # the open directions (ahead, behind, the opening) read the full range
    assert short_1.max() == pytest.approx(memory.TWIN_RANGE)
    far_1, far_2 = readings_at(memory.J1, 4.0), readings_at(memory.J2, 4.0)
    assert np.abs(far_1 - far_2).max() > 0.5  # with 4 m the corner behind J2 shows


def test_the_maze_is_packaged_and_its_junctions_are_on_the_path():
    maze = gtsom_nav.load_maze("twin_junctions")
    assert (maze.starts[0].x, maze.starts[0].y, maze.starts[0].theta) == (1.5, 3.5, 0.0)
    assert (maze.goal.x, maze.goal.y) == (11.5, 5.5)
    # J2 is the corner's cell plus 2 m north; the goal's branch leaves it eastward
    assert memory.J2[:2] == (9.5, 5.5) and memory.J2[2] == pytest.approx(math.pi / 2)


def test_junction_visits_by_hand():
    trace = {
        "episode": np.array([1, 1, 1, 2, 2]),
        "winner": np.array([7, 3, 3, 5, 9]),
        "true_x": np.array([1.5, 4.5, 4.6, 4.4, 9.5]),
        "true_y": np.array([3.5, 3.5, 3.4, 3.5, 5.5]),
        "true_theta": np.array([0.0, 0.1, 2 * math.pi - 0.1, 0.0, math.pi / 2]),
        "action": np.array([-1, 2, 2, -1, 2]),
    }
    units, actions = memory.junction_visits(trace, memory.J1)
    # rows 1, 2 and 3 are at J1; row 1's action is row 2's, row 2 has row 3 of another
    # episode after it (none), row 3's is row 4's
    assert units == {3, 5}
    assert actions == [2, 2]
    units, actions = memory.junction_visits(trace, memory.J1, from_episode=2)
    assert units == {5} and actions == [2]
    units, actions = memory.junction_visits(trace, memory.J2)
    assert units == {9} and actions == []


def test_a_row_is_the_same_for_the_same_seed_and_names_its_columns():
    for overrides in memory.CONDITIONS.values():
        config = study_config(memory.PRESET).set("world.max_steps", 80)
        for o in overrides:
            config.override(o)  # every condition's overrides are valid keys
        a = memory.twin_junctions(config, 3, episodes=6)
        assert memory.twin_junctions(config, 3, episodes=6) == a
    assert set(a) == {
        "seed",
        "first_goal",
        "success_last_50",
        "shared_units",
        "right_at_j1",
        "right_at_j2",
        "states",
        "units",
    }
    assert 0.0 <= a["success_last_50"] <= 1.0
