"""The fewest actions from a start to the goal (gtsom_nav.analysis.routes): answers known by
hand on small mazes, and every route found replayed in the World, which must reach the goal
in exactly that many steps."""

from __future__ import annotations

import json
import math
import statistics

import numpy as np
import pytest

import gtsom_nav as gn
from conftest import load_script
from gtsom_nav.analysis.route_lengths import (
    TABLE_FILE,
    fewest_lengths,
    learning_route_ratio,
    route_ratio,
    summarize_routes,
    tabled_fewest,
)
from gtsom_nav.analysis.routes import (
    FORWARD,
    TURN_LEFT,
    TURN_RIGHT,
    fewest_actions,
    maze_fewest_actions,
)
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.io.mazes import builtin_names
from gtsom_nav.io.run_folder import read_episodes, read_evaluation


def replay(maze: gn.Maze, start_index: int, actions: tuple[int, ...]) -> tuple[str, int]:
    """Step the World from a start with the given actions: how the episode ended and after how
    many steps."""
    world = gn.World(maze, gn.WorldParams(), seed=0)
    world.reset_at(start_index)
    for n, a in enumerate(actions, 1):
        s = world.step(gn.Action(a))
        if s.outcome != gn.Outcome.running:
            return s.outcome.name, n
    return "running", len(actions)


def test_straight_corridor_by_hand() -> None:
    # A 1 m wide corridor along x, the robot at x = 0.5 facing +x, the goal at x = 3.0 with a
    # 0.3 m radius: the centre must come to x >= 2.7, in 0.25 m sub-steps of 0.5 m moves: the
    # 5th move's first sub-step reaches x = 2.75. Five forward moves, no turn.
    walls = [(0, 0, 4, 0), (4, 0, 4, 1), (4, 1, 0, 1), (0, 1, 0, 0)]
    (r,) = fewest_actions(
        walls, [(0.5, 0.5, 0.0)], (3.0, 0.5), 0.3, robot_radius=0.15, forward_step=0.5
    )
    assert r.actions == (FORWARD,) * 5


def test_facing_away_needs_two_turns_by_hand() -> None:
    # The same corridor, the robot facing -x one step from the back wall: it must turn round
    # (two turns) before the five moves; turning left or right first ties, so only the
    # count and the last five actions are fixed.
    walls = [(0, 0, 4, 0), (4, 0, 4, 1), (4, 1, 0, 1), (0, 1, 0, 0)]
    (r,) = fewest_actions(
        walls, [(0.5, 0.5, math.pi)], (3.0, 0.5), 0.3, robot_radius=0.15, forward_step=0.5
    )
    assert r.length == 7
    assert r.actions[2:] == (FORWARD,) * 5
    assert r.actions[:2] in ((TURN_LEFT, TURN_LEFT), (TURN_RIGHT, TURN_RIGHT))


def test_l_corridor_by_hand() -> None:
    # An L: east along y in [0, 1] to x = 3, then north along x in [2, 3] to y = 4. Start (0.5,
    # 0.5) facing east, goal (2.5, 3.5): four moves east to x = 2.5, one left turn, then the
    # centre must come within 0.3 of y = 3.5 from y = 0.5: y >= 3.2 at the 6th move's second
    # sub-step (3.5); five moves reach y = 3.0. 4 + 1 + 6 = 11.
    walls = [
        (0, 0, 3, 0),
        (3, 0, 3, 4),
        (3, 4, 2, 4),
        (2, 4, 2, 1),
        (2, 1, 0, 1),
        (0, 1, 0, 0),
    ]
    (r,) = fewest_actions(
        walls, [(0.5, 0.5, 0.0)], (2.5, 3.5), 0.3, robot_radius=0.15, forward_step=0.5
    )
    assert r.actions == (FORWARD,) * 4 + (TURN_LEFT,) + (FORWARD,) * 6


def test_walled_in_start_has_no_route() -> None:
    # A wall across the corridor between the start and the goal.
    walls = [(0, 0, 4, 0), (4, 0, 4, 1), (4, 1, 0, 1), (0, 1, 0, 0), (2, 0, 2, 1)]
    (r,) = fewest_actions(
        walls, [(0.5, 0.5, 0.0)], (3.0, 0.5), 0.3, robot_radius=0.15, forward_step=0.5
    )
    assert r.actions is None and r.length is None


def test_a_gap_narrower_than_the_robot_is_not_passed() -> None:
    # A doorway 0.3 m wide (the robot is 0.3 m across plus its skin) blocks; 0.6 m passes.
    def door(width: float) -> list[tuple[float, float, float, float]]:
        lo, hi = 0.5 - width / 2, 0.5 + width / 2
        return [
            (0, 0, 4, 0),
            (4, 0, 4, 1),
            (4, 1, 0, 1),
            (0, 1, 0, 0),
            (2, 0, 2, lo),
            (2, hi, 2, 1),
        ]

    kw = dict(robot_radius=0.15, forward_step=0.5)
    assert fewest_actions(door(0.3), [(0.5, 0.5, 0.0)], (3.0, 0.5), 0.3, **kw)[0].length is None
    assert fewest_actions(door(0.6), [(0.5, 0.5, 0.0)], (3.0, 0.5), 0.3, **kw)[0].length == 5


def test_cross_fewest_actions() -> None:
    # The cross: starts 3.5 m east, west and south of the centre facing it, the goal 3.5 m up
    # the north arm. From the south: 3.5 m + 3.5 m less the 0.3 m radius = 6.7 m straight: the
    # 14th move's first sub-step reaches 6.75. From east or west: 7 moves to the centre, a
    # turn, then the centre must come to y >= 3.2: the 7th move's first sub-step (3.25). 15.
    maze = gn.load_maze("cross")
    routes = maze_fewest_actions(maze, gn.WorldParams())
    lengths = {tuple(np.round([p.x, p.y], 6)): r.length for p, r in zip(maze.starts, routes)}
    assert lengths[(0.0, -3.5)] == 14
    assert lengths[(3.5, 0.0)] == 15 and lengths[(-3.5, 0.0)] == 15


@pytest.mark.parametrize("name", ["cross", "t_maze", "corridor", "four_rooms", "zigzag"])
def test_routes_replay_in_the_world(name: str) -> None:
    # Every route found reaches the goal in the World, at its last action and not before.
    maze = gn.load_maze(name)
    for r in maze_fewest_actions(maze, gn.WorldParams()):
        assert r.actions is not None, f"{name}: start {r.start_index} has no route"
        assert replay(maze, r.start_index, r.actions) == ("goal", len(r.actions))


def test_one_move_less_never_reaches_the_goal() -> None:
    # Optimality against the World itself on the cross: dropping any one action of a shortest
    # route never reaches the goal in the World (any shorter route would be found by BFS, and
    # these are its neighbours in length).
    maze = gn.load_maze("cross")
    for r in maze_fewest_actions(maze, gn.WorldParams()):
        assert r.actions is not None
        for k in range(len(r.actions)):
            shorter = r.actions[:k] + r.actions[k + 1 :]
            assert replay(maze, r.start_index, shorter)[0] != "goal"


def test_route_ratio() -> None:
    assert route_ratio(30, 15) == 2.0
    assert route_ratio(15, 15) == 1.0
    assert route_ratio(10, None) is None


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(walls=np.zeros((0, 4))), "walls"),
        (dict(walls=[(0, 0, math.nan, 1)]), "walls"),
        (dict(starts=[(0.5, 0.5)]), "starts"),
        (dict(goal=(math.inf, 0.0)), "goal"),
        (dict(goal_radius=0.0), "goal_radius"),
        (dict(robot_radius=-1.0), "robot_radius"),
        (dict(forward_step=math.nan), "forward_step"),
        (dict(turn_angle=1.0), "divide a full turn"),
        (dict(turn_angle=4.0), "turn_angle"),
        (dict(substeps=0), "substeps"),
        (dict(substeps=True), "substeps"),
    ],
)
def test_bad_arguments_are_refused(kwargs: dict, message: str) -> None:
    args = dict(
        walls=[(0, 0, 4, 0), (4, 0, 4, 1), (4, 1, 0, 1), (0, 1, 0, 0)],
        starts=[(0.5, 0.5, 0.0)],
        goal=(3.0, 0.5),
        goal_radius=0.3,
        robot_radius=0.15,
        forward_step=0.5,
    )
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        fewest_actions(**args)


def test_search_bound_is_refused_with_a_message() -> None:
    walls = [(0, 0, 40, 0), (40, 0, 40, 40), (40, 40, 0, 40), (0, 40, 0, 0), (20, 0, 20, 40)]
    with pytest.raises(ValueError, match="max_poses"):
        fewest_actions(
            walls,
            [(0.5, 0.5, 0.0)],
            (30.0, 30.0),
            0.3,
            robot_radius=0.15,
            forward_step=0.5,
            max_poses=1000,
        )


def test_summarize_routes_by_hand() -> None:
    # Two starts, fewest 10 and 20. Learning: goals of 12 (start 0), 40 (start 1) and 10
    # (start 0) steps, ratios 1.2, 2.0, 1.0; a collision does not count. With a window of 2
    # only the last two goals: 2.0 and 1.0, median 1.5.
    episodes = [
        {"start": 0, "steps": 12, "outcome": "goal"},
        {"start": 1, "steps": 5, "outcome": "collision"},
        {"start": 1, "steps": 40, "outcome": "goal"},
        {"start": 0, "steps": 10, "outcome": "goal"},
    ]
    evaluations = [
        {"after_episode": 1, "start_index": 0, "steps": 30, "outcome": "goal"},
        {"after_episode": 2, "start_index": 0, "steps": 11, "outcome": "goal"},
        {"after_episode": 2, "start_index": 1, "steps": 22, "outcome": "goal"},
        {"after_episode": 2, "start_index": 1, "steps": 3, "outcome": "collision"},
    ]
    s = summarize_routes(evaluations, [10, 20], episodes=episodes)
    assert s["fewest_actions"] == [10, 20]
    assert s["route_ratio_last_50"] == pytest.approx(1.2)
    assert s["route_ratio_last_50_n"] == 3
    assert s["greedy_route_ratio_final"] == pytest.approx(1.1)
    assert summarize_routes(evaluations, [10, 20], episodes=episodes, window=2)[
        "route_ratio_last_2"
    ] == pytest.approx(1.5)
    empty = summarize_routes([], [10, 20], episodes=[])
    assert empty["route_ratio_last_50"] is None and empty["greedy_route_ratio_final"] is None
    assert empty["route_ratio_last_50_n"] == 0
    # Without learning episodes only the greedy ratio; without evaluations (None: a run
    # without them) only the learning one.
    assert set(summarize_routes(evaluations, [10, 20])) == {
        "fewest_actions",
        "greedy_route_ratio_final",
    }
    assert set(summarize_routes(None, [10, 20], episodes=episodes)) == {
        "fewest_actions",
        "route_ratio_last_50",
        "route_ratio_last_50_n",
    }


def goal(steps: int, start: int | None) -> dict[str, object]:
    return {"start": start, "steps": steps, "outcome": "goal"}


def test_learning_route_ratio_by_hand() -> None:
    # Steps 20, 30, 15 from starts 0, 1, 0; fewest 10 and 15: ratios 2, 2, 1.5, median 2.0.
    rows = [goal(20, 0), goal(30, 1), goal(15, 0)]
    assert learning_route_ratio(rows, [10, 15]) == (2.0, 3)
    # Failures between them change nothing; an even count takes the mean of the middle two.
    timeout = {"start": 1, "steps": 500, "outcome": "timeout"}
    crash = {"start": 0, "steps": 3, "outcome": "collision"}
    assert learning_route_ratio([timeout, *rows, crash, goal(10, 0)], [10, 15]) == (1.75, 4)
    # The window is of the last successes: 60 goals of 30 steps then 50 of 10, fewest 10.
    many = [goal(30, 0)] * 60 + [goal(10, 0)] * 50
    assert learning_route_ratio(many, [10]) == (1.0, 50)
    assert learning_route_ratio(many, [10], window=51) == (1.0, 51)
    assert learning_route_ratio(many, [10], window=120) == (3.0, 110)  # median of 60x3, 50x1


def test_learning_route_ratio_without_a_known_start_or_success_is_none() -> None:
    failures = [{"start": 0, "steps": 500, "outcome": "timeout"}] * 5
    assert learning_route_ratio(failures, [10, 15]) == (None, 0)
    assert learning_route_ratio([], [10, 15]) == (None, 0)
    # A file from before the start column (read_episodes gives start None), a live robot's.
    assert learning_route_ratio([goal(20, None), goal(30, None)], [10, 15]) == (None, 0)
    # A start whose lattice never reaches the goal (fewest None) has no ratio: left out.
    assert learning_route_ratio([goal(20, 0), goal(30, 1)], [None, 15]) == (2.0, 1)
    assert learning_route_ratio([goal(20, 0)], [None, 15]) == (None, 0)
    # A start index outside the fewest (another maze's) has none either.
    assert learning_route_ratio([goal(20, 5)], [10, 15]) == (None, 0)


# ---- the kept answers (gtsom_nav/data/fewest_actions.json) -----------------------------------


@pytest.mark.slow
def test_the_kept_answers_are_the_searchs_for_every_built_in_maze() -> None:
    # tools/make_fewest_actions.py writes the file: the same text again, entry by entry the
    # lattice search's answer for every built-in maze under the presets' action model.
    text = TABLE_FILE.read_text(encoding="utf-8")
    tool = load_script("tools/make_fewest_actions.py")
    rows = tool.entries()
    assert tool.table_text(rows) == text
    assert {r["maze"] for r in rows} == set(builtin_names())
    cross = next(r for r in rows if r["maze"] == "cross")
    assert cross["fewest"] == [15, 15, 14]  # test_cross_fewest_actions


def test_a_maze_or_action_model_not_kept_is_searched() -> None:
    maze, world = gn.Maze.builtin("cross"), gn.WorldParams()
    assert tabled_fewest(maze, world) == [15, 15, 14]
    longer = gn.WorldParams(forward_step=0.25)
    assert tabled_fewest(maze, longer) is None
    assert fewest_lengths(maze, longer) == [r.length for r in maze_fewest_actions(maze, longer)]
    moved = gn.Maze(list(maze.walls), list(maze.starts), (0.0, 3.0, 0.3), "cross")
    assert tabled_fewest(moved, world) is None  # the content hash differs: the goal moved


def test_a_runs_summary_gives_its_greedy_route_against_the_fewest(tmp_path) -> None:
    config = gn.Config.preset("default").set("run.episodes", 20).set("run.eval_every", 10)
    result = run_experiment(config, tmp_path / "run", figures=False)
    summary = json.loads((result.out_dir / "summary.json").read_text())
    assert summary["fewest_actions"] == [15, 15, 14]
    final = [
        r for r in read_evaluation(result.out_dir / "evaluation.csv") if r["after_episode"] == 20
    ]
    goals = [r["steps"] / [15, 15, 14][r["start_index"]] for r in final if r["outcome"] == "goal"]
    expected = statistics.median(goals) if goals else None
    assert summary["greedy_route_ratio_final"] == expected


def test_a_runs_summary_gives_its_learnt_route_against_the_fewest(tmp_path) -> None:
    # Without evaluations too: the last successes' steps over the fewest from the start each
    # began at, by hand from episodes.csv, whose start column is the one the world drew.
    config = gn.Config.preset("default").set("run.episodes", 40).set("run.eval_every", 0)
    config.set("run.seed", 1)
    result = run_experiment(config, tmp_path / "run", figures=False)
    summary = json.loads((result.out_dir / "summary.json").read_text())
    episodes = read_episodes(result.out_dir / "episodes.csv")
    assert [r["start"] for r in episodes] == [r.start_index for r in result.agent.history]
    assert {r["start"] for r in episodes} == {0, 1, 2}
    goals = [r for r in episodes if r["outcome"] == "goal"][-50:]
    assert goals, "seed 1 reached no goal in 40 episodes: choose another seed"
    ratios = [r["steps"] / [15, 15, 14][r["start"]] for r in goals]
    assert summary["route_ratio_last_50"] == statistics.median(ratios)
    assert summary["route_ratio_last_50_n"] == len(goals)
    assert summary["fewest_actions"] == [15, 15, 14]
    assert "greedy_route_ratio_final" not in summary  # no evaluations
