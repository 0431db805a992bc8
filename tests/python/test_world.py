"""World and WorldParams from Python: values by hand, task semantics, copies, determinism."""

import math
import pickle
import threading

import numpy as np
import pytest

from gtsom_nav import Action, Maze, Outcome, Pose2D, World, WorldParams


def noiseless(**kw):
    return WorldParams(
        range_noise_sigma=0.0,
        odom_alpha1=0.0,
        odom_alpha2=0.0,
        odom_alpha3=0.0,
        odom_alpha4=0.0,
        **kw,
    )


def cross_from(x, y, theta):
    c = Maze.builtin("cross")
    return Maze(c.walls_array(), [(x, y, theta)], c.goal, name="cross1")


def test_params_defaults_kwargs_and_validation():
    p = WorldParams()
    assert (p.robot_radius, p.forward_step, p.n_rays, p.range_max) == (0.15, 0.5, 16, 4.0)
    assert (p.move_reward, p.turn_reward, p.collision_reward, p.goal_reward) == (-1, -1, -100, 100)
    assert p.turn_angle == pytest.approx(math.pi / 2)
    q = WorldParams(n_rays=32, max_steps=50)
    assert q.n_rays == 32 and q.max_steps == 50 and q.range_max == 4.0
    assert "n_rays=32" in repr(q)
    assert q.to_dict()["max_steps"] == 50
    assert pickle.loads(pickle.dumps(q)) == q
    with pytest.raises(TypeError, match="unknown parameter 'n_ray'"):
        WorldParams(n_ray=3)
    with pytest.raises(ValueError, match=r"WorldParams\.range_max must be in \[0\.001, 10000\]"):
        WorldParams(range_max=-1.0)
    with pytest.raises(ValueError, match=r"WorldParams\.odom_alpha2"):
        WorldParams(odom_alpha2=float("nan"))
    bad = WorldParams()
    bad.substeps = 0  # attributes are free to set; validation happens where they are used
    with pytest.raises(ValueError, match=r"WorldParams\.substeps"):
        bad.validate()
    with pytest.raises(ValueError, match=r"WorldParams\.substeps"):
        World(Maze.builtin("cross"), bad)


def test_world_rejects_a_maze_the_robot_does_not_fit():
    with pytest.raises(ValueError, match=r"radius 0\.6"):
        World(Maze.builtin("cross"), WorldParams(robot_radius=0.6))


def test_ranges_by_hand_and_step_semantics():
    w = World(cross_from(3.5, 0.0, math.pi), noiseless(), seed=1)
    r = w.last_step.ranges
    assert r.dtype == np.float64 and r.shape == (16,)
    assert r[0] == pytest.approx(0.5, abs=1e-5)  # the end wall behind
    assert r[8] == 4.0  # no echo ahead: exactly range_max
    assert r[7] == pytest.approx(0.5 / math.sin(math.pi / 8), abs=1e-5)
    scan = w.last_step.scan
    assert scan.angles()[8] == pytest.approx(0.0)
    assert (scan.angle_min, scan.range_max) == (-math.pi, 4.0)

    s = w.step(Action.forward)
    assert (s.outcome, s.reward, s.episode_step) == (Outcome.running, -1.0, 1)
    assert s.true_pose.x == pytest.approx(3.0, abs=1e-6)
    assert s.odometry.dx == pytest.approx(0.5, abs=1e-6)
    assert w.pose.x == pytest.approx(3.0, abs=1e-6)

    w.step(Action.turn_left)
    w.step(Action.turn_left)  # now facing east, the end wall 1 m ahead
    w.step(Action.forward)
    s = w.step(Action.forward)
    assert s.outcome == Outcome.collision and s.terminated and not s.truncated
    assert s.reward == -100.0
    assert w.episode_over
    with pytest.raises(RuntimeError, match=r"episode is over .*collision.*reset"):
        w.step(Action.forward)
    assert w.reset().outcome == Outcome.running


def test_goal_and_timeout():
    w = World(cross_from(0.0, -3.5, math.pi / 2), noiseless(), seed=1)
    for _ in range(13):
        assert w.step(Action.forward).outcome == Outcome.running
    s = w.step(Action.forward)
    assert (s.outcome, s.reward) == (Outcome.goal, 100.0)
    assert s.terminated
    t = World(Maze.builtin("cross"), noiseless(max_steps=3), seed=1)
    t.step(Action.turn_left)
    t.step(Action.turn_left)
    s = t.step(Action.turn_left)
    assert s.outcome == Outcome.timeout and s.truncated and not s.terminated


def test_actions_accept_ints_and_reject_others():
    w = World(Maze.builtin("cross"), noiseless(), seed=3)
    w.step(np.int64(0))
    w.step(1)
    for bad in (3, -1):
        with pytest.raises(ValueError, match="action"):
            w.step(bad)
    for bad in (1.0, True, "forward", None):
        with pytest.raises(TypeError, match="action"):
            w.step(bad)
    assert w.last_step.episode_step == 2  # the bad calls changed nothing


def test_steps_and_arrays_are_copies():
    w = World(Maze.builtin("cross"), WorldParams(), seed=5)
    first = w.step(Action.turn_left)
    r = first.ranges
    r[:] = -1.0
    assert (first.ranges >= 0).all()
    w.step(Action.turn_left)
    assert first.episode_step == 1  # not overwritten by the next step


def test_params_maze_and_goal_properties_are_copies():
    # Through a reference, Python could change n_rays under the world's feet (a crash).
    w = World(Maze.builtin("cross"), WorldParams(), seed=1)
    w.params.n_rays = 1000
    w.params.max_steps = 1
    assert (w.params.n_rays, w.params.max_steps) == (16, 500)
    assert w.step(Action.turn_left).ranges.shape == (16,)
    m = w.maze
    m.goal.x = 9.0
    assert w.maze.goal.x == 0.0 and m.goal.x == 0.0


def test_cast_rays():
    w = World(Maze.builtin("cross"), noiseless(), seed=1)
    s = w.cast_rays(Pose2D(0.0, 0.0, 0.0))
    assert s.ranges[10] == pytest.approx(math.sqrt(0.5), abs=1e-5)
    assert np.array_equal(w.cast_rays((0.0, 0.0, 0.0)).ranges, s.ranges)
    with pytest.raises(ValueError, match="finite"):
        w.cast_rays((0.0, float("nan"), 0.0))
    # Box2D is single precision: far away poses are refused, not an assertion failure.
    with pytest.raises(ValueError, match="within 100000 m"):
        w.cast_rays((1e30, 0.0, 0.0))


def random_actions(n, seed):
    return np.random.default_rng(seed).integers(0, 3, size=n)


def test_same_seed_same_rollout_bit_for_bit():
    acts = random_actions(2000, 0)
    a = World(Maze.builtin("labyrinth"), WorldParams(), seed=9)
    b = World(Maze.builtin("labyrinth"), WorldParams(), seed=123)
    b.rollout(acts[:100], auto_reset=True)  # another history first
    ra = a.rollout(acts, auto_reset=True)
    b.reset(9)
    rb = b.rollout(acts, auto_reset=True)
    for k in ("ranges", "odometry", "true_pose", "reward", "outcome"):
        assert np.array_equal(ra[k], rb[k]), k
    assert len(ra["reward"]) == 2000
    assert (ra["outcome"] != int(Outcome.running)).sum() > 10  # many episodes ended
    c = World(Maze.builtin("labyrinth"), WorldParams(), seed=10)
    assert not np.array_equal(c.rollout(acts, auto_reset=True)["ranges"], ra["ranges"])


def test_rollout_equals_stepping():
    acts = random_actions(300, 1)
    a = World(Maze.builtin("cross"), WorldParams(), seed=4)
    b = World(Maze.builtin("cross"), WorldParams(), seed=4)
    ra = a.rollout(acts)  # stops at the first episode end
    n = len(ra["reward"])
    assert 1 <= n <= 300
    for t in range(n):
        s = b.step(int(acts[t]))
        assert np.array_equal(s.ranges, ra["ranges"][t])
        assert (s.odometry.dx, s.odometry.dy, s.odometry.dtheta) == tuple(ra["odometry"][t])
        assert s.reward == ra["reward"][t] and int(s.outcome) == ra["outcome"][t]
    assert b.episode_over == (n < 300 or ra["outcome"][-1] != int(Outcome.running))
    with pytest.raises(ValueError, match=r"actions\[1\]"):
        a.rollout(np.array([0, 5]))
    with pytest.raises(TypeError, match="1-D integer"):
        a.rollout(np.array([0.0, 1.0]))


def test_rollouts_in_threads_match_sequential():
    # rollout releases the GIL; separate worlds in separate threads must not interfere.
    acts = random_actions(3000, 2)
    expected = [
        World(Maze.builtin("cross"), WorldParams(), seed=s).rollout(acts, True) for s in (1, 2)
    ]
    got = [None, None]

    def run(i, seed):
        got[i] = World(Maze.builtin("cross"), WorldParams(), seed=seed).rollout(acts, True)

    threads = [threading.Thread(target=run, args=(i, s)) for i, s in enumerate((1, 2))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for e, g in zip(expected, got):
        assert np.array_equal(e["ranges"], g["ranges"])


def test_reset_draws_every_start():
    w = World(Maze.builtin("cross"), WorldParams(), seed=0)
    seen = {(round(w.reset().true_pose.x, 6), round(w.pose.y, 6)) for _ in range(60)}
    assert seen == {(3.5, 0.0), (-3.5, 0.0), (0.0, -3.5)}
    assert w.goal_radius == 0.3
    assert "World(maze='cross'" in repr(w)
