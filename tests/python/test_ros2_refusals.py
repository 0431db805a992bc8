"""The agent node refuses what it cannot use, with a reason, and goes on: scans of another
size or frame, messages older than the last, odometry jumps beyond the map's bound; NaN and
negative ranges are no returns, not refusals. Over real DDS on loopback, in this process: the
test is the robot (it publishes /scan and /odom and listens to /cmd_vel)."""

from __future__ import annotations

import math
import threading
import time

import pytest
import rclpy  # the [ros2] extra: `make test` installs it (these tests never skip)
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from sensor_msgs.msg import LaserScan

from conftest import GROUND_TRUTH, small_config
from gtsom_nav import Config
from gtsom_nav._core import ray_layout
from gtsom_nav.analysis.gtsom import group_of_units
from gtsom_nav.cli import main
from gtsom_nav.experiments.run import new_agent
from gtsom_nav.ros.markers import Wins
from gtsom_nav.ros.messages import builders
from gtsom_nav.ros.node import AgentNode
from gtsom_nav.ros.session import LiveRun
from ros2_support import new_domain

NS = 1_000_000_000


@pytest.fixture
def ros(monkeypatch):
    domain = new_domain()
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    monkeypatch.setenv("ROS_DOMAIN_ID", str(domain))  # for `gtsom-nav ros goal` below
    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=domain)
    yield context
    context.try_shutdown()


class Robot:
    """The test's robot: publishes scans and odometry stamped as told, counts commands."""

    def __init__(self, context, n_rays, fov, range_max):
        self.node = rclpy.create_node("test_robot", context=context)
        self.scan_pub = self.node.create_publisher(LaserScan, "/scan", 10)
        self.odom_pub = self.node.create_publisher(Odometry, "/odom", 10)
        self.commands: list[Twist] = []
        self.node.create_subscription(Twist, "/cmd_vel", self.commands.append, 10)
        self.build = builders()
        self.angle_min, self.increment = ray_layout(n_rays, fov)
        self.n_rays, self.range_max = n_rays, range_max

    def moves(self):
        return [c for c in self.commands if c.linear.x != 0.0 or c.angular.z != 0.0]

    def scan(self, stamp, ranges=None, frame="laser"):
        ranges = [1.0] * self.n_rays if ranges is None else ranges
        msg = LaserScan(header=self.build["header"](stamp, frame))
        msg.angle_min = float(self.angle_min)
        msg.angle_increment = float(self.increment)
        msg.angle_max = float(self.angle_min + (len(ranges) - 1) * self.increment)
        msg.range_min, msg.range_max = 0.0, float(self.range_max)
        msg.ranges = [float(r) for r in ranges]
        self.scan_pub.publish(msg)

    def odom(self, stamp, x=0.0, y=0.0, yaw=0.0):
        self.odom_pub.publish(self.build["odometry"](stamp, "odom", "base_link", x, y, yaw))


def spin_until(executor, condition, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end and not condition():
        executor.spin_once(timeout_sec=0.02)
    return condition()


def test_bad_messages_are_refused_with_a_reason_and_the_node_goes_on(ros, tmp_path):
    # Actions of 20 ms (forward_speed 25 m/s), a far collision range: nothing ends the episode.
    config = small_config(1, "world.forward_speed=25", "world.max_steps=100")
    run = LiveRun.learn(config, tmp_path / "run")
    node = AgentNode(run, context=ros)
    w = run.agent.world.params
    robot = Robot(ros, w.n_rays, w.fov, w.range_max)
    executor = SingleThreadedExecutor(context=ros)
    executor.add_node(node.node)
    executor.add_node(robot.node)
    clock = node.node.get_clock()

    def now():
        return clock.now().nanoseconds

    try:
        assert spin_until(executor, lambda: robot.node.count_subscribers("/scan") > 0)
        spin_until(executor, lambda: False, timeout=0.5)  # discovery settles
        # The first observation: the episode starts (no reset service), a command follows.
        t = now()
        robot.odom(t)
        robot.scan(t)
        assert spin_until(executor, lambda: len(robot.moves()) == 1), node.refusals
        assert run.agent.in_episode

        def step(x):
            """A valid observation after the running action: the next command follows."""
            before = len(robot.moves())
            spin_until(executor, lambda: now() >= node._action_end, timeout=2)
            t = now()
            robot.odom(t, x=x)
            robot.scan(t)
            assert spin_until(executor, lambda: len(robot.moves()) == before + 1), node.refusals
            return t

        t = step(0.0)
        cases = [
            ("/scan", lambda s: robot.scan(s, [1.0] * (w.n_rays + 3)), "rays"),
            ("/scan", lambda s: robot.scan(s, frame="elsewhere"), "frames"),
            ("/odom", lambda s: robot.odom(t - NS), "older than the last"),
            ("/odom", lambda s: robot.odom(s, x=1e6), "beyond the map's bound"),
            ("/scan", lambda s: robot.scan(t - 1), "older than the last"),
        ]
        for topic, send, reason in cases:
            refused = len(node.refusals)
            steps = run.agent.total_steps
            send(now())
            assert spin_until(executor, lambda n=refused: len(node.refusals) > n), reason
            assert node.refusals[-1].startswith(topic) and reason in node.refusals[-1]
            assert run.agent.total_steps == steps  # nothing reached the agent
            t = step(0.0)  # and the node goes on
        # A goal (what RViz's "2D Goal Pose" sends) from `gtsom-nav ros goal`.
        sent = threading.Thread(target=main, args=(["ros", "goal", "1.5", "-2.0"],))
        sent.start()
        assert spin_until(executor, lambda: node.goal == (1.5, -2.0))
        sent.join()
        # NaN, negative and -inf ranges are no returns: the step is taken, nothing refused.
        refused = len(node.refusals)
        before = len(robot.moves())
        spin_until(executor, lambda: now() >= node._action_end, timeout=2)
        t = now()
        robot.odom(t)
        bad = [1.0] * w.n_rays
        bad[0], bad[1], bad[2] = math.nan, -0.5, -math.inf
        robot.scan(t, bad)
        assert spin_until(executor, lambda: len(robot.moves()) == before + 1)
        assert len(node.refusals) == refused
    finally:
        executor.shutdown()
        node.destroy()
        robot.node.destroy_node()
        run.close()


def test_config_keys_are_ros_parameters(monkeypatch, tmp_path):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    context = rclpy.context.Context()
    args = ["gtsom-nav", "--ros-args", "-p", "gtsom.tau:=0.002", "-p", "world.max_steps:=77"]
    rclpy.init(args=args, context=context, domain_id=new_domain())
    run = LiveRun.learn(small_config(2), tmp_path / "run")
    try:
        node = AgentNode(run, context=context)
        assert (
            node.node.get_parameter("q_learning.discount").value == run.config.q_learning.discount
        )
        # The given values are the run's: in its config.toml and its agent.
        saved = Config.load(tmp_path / "run" / "config.toml")
        assert saved.get("gtsom.tau") == 0.002 and saved.get("world.max_steps") == 77
        assert run.agent.params.gtsom.tau == 0.002 and run.agent.params.world.max_steps == 77
        node.destroy()
    finally:
        run.close()
        context.try_shutdown()


def test_the_markers_show_where_each_unit_won_coloured_by_group():
    config = small_config(3, GROUND_TRUTH)
    agent = new_agent(config)
    agent.recording = True
    agent.run(3)
    trace = agent.trace()
    wins = Wins()
    for unit, x, y in zip(trace["winner"], trace["est_x"], trace["est_y"]):
        wins.add(int(unit), (x, y, 0.0))
    (marker,) = wins.markers(agent, 5 * NS, builders()).markers
    groups = group_of_units(agent.gtsom)
    kept = [
        (u, x, y) for u, x, y in zip(trace["winner"], trace["est_x"], trace["est_y"]) if u in groups
    ]
    assert marker.header.frame_id == "map" and len(marker.points) == len(kept) > 0
    # One colour per group, the same for every unit of it.
    colour = {}
    by_unit = sorted(kept, key=lambda k: k[0])
    for (unit, x, y), p, c in zip(by_unit, marker.points, marker.colors):
        assert (p.x, p.y) == (x, y)
        assert colour.setdefault(groups[unit], (c.r, c.g, c.b)) == (c.r, c.g, c.b)
