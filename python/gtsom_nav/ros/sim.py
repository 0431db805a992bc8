"""The Box2D world as a ROS 2 robot: ``gtsom-nav sim --ros``.

Topics (frames: map, odom, base_link, laser; the laser at the robot's centre)::

    out  /clock              rosgraph_msgs/Clock      the simulator's time (use_sim_time)
         /scan               sensor_msgs/LaserScan    the world's rays (no echo: +inf)
         /odom               nav_msgs/Odometry        odom -> base_link: the world's noisy
                                                      increments composed from the episode's
                                                      start pose (as ``run --record`` writes it)
         /ground_truth       nav_msgs/Odometry        map -> base_link: the true pose
         /bumper             sensor_msgs/Range        the contact sensor: -inf after the step
                                                      that hit a wall, else +inf
    in   /cmd_vel            geometry_msgs/Twist      forward (linear.x > 0), turn left
                                                      (angular.z > 0) or right (< 0); zero: stop
    srv  /gtsom_nav/reset    std_srvs/Trigger         the next episode: the robot at the next
                                                      start (World.reset)

A command is one of the world's actions (World.step): the robot moves forward_step or turns
turn_angle, taking T = forward_step / forward_speed seconds of the simulator's time. With
``lockstep`` the time (published on /clock: run the node with use_sim_time) starts at 1 s and
advances by T per command, and the observation after it is published at once: exactly one
action per command, so that the node's episodes equal ``gtsom-nav run``'s with the same config
and seed. Without it the time is the system clock, scans come at 10 Hz, and a command is taken
only when the previous action's T has passed.

The world's generator is seeded as the agent seeds its own world (``component_seed(seed,
1)``): the same starts and noise as the run in one process.
"""

from __future__ import annotations

import math
import time
from typing import Any

from gtsom_nav._core import Action, Outcome, World, component_seed
from gtsom_nav.ros.messages import builders, compose

__all__ = ["SimRobot"]

NS = 1_000_000_000
START_NS = NS
#: The agent's tag for its world's seed (agent.cpp: kWorldSeedTag).
WORLD_SEED_TAG = 1
#: Wall seconds after which a lockstep simulator publishes its observation again when no
#: command came (a best-effort subscriber that missed it, a node started late).
REPEAT_AFTER = 1.0
SCAN_PERIOD_NS = NS // 10


class SimRobot:
    """The simulator node (built on an rclpy Node made here)."""

    def __init__(self, maze: Any, config: Any, seed: int, *, lockstep: bool, context: Any = None):
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import Odometry as OdometryMsg
        from rclpy.node import Node
        from rclpy.qos import QoSProfile
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import LaserScan, Range
        from std_srvs.srv import Trigger

        self.world = World(maze, config.world, component_seed(seed, WORLD_SEED_TAG))
        self.lockstep = lockstep
        p = self.world.params
        self.period_ns = round(NS * p.forward_step / p.forward_speed)
        self.node = Node("gtsom_nav_sim", context=context)
        qos = QoSProfile(depth=64)
        self.clock_pub = self.node.create_publisher(Clock, "/clock", qos)
        self.scan_pub = self.node.create_publisher(LaserScan, "/scan", qos)
        self.odom_pub = self.node.create_publisher(OdometryMsg, "/odom", qos)
        self.truth_pub = self.node.create_publisher(OdometryMsg, "/ground_truth", qos)
        self.bumper_pub = self.node.create_publisher(Range, "/bumper", qos)
        self.node.create_subscription(Twist, "/cmd_vel", self._on_cmd, qos)
        self.node.create_service(Trigger, "/gtsom_nav/reset", self._on_reset)
        self._Clock, self._Range = Clock, Range
        self.build = builders()
        #: The stamp of the observation last published, ns: lockstep's own time from 1 s on.
        self.stamp = START_NS if lockstep else self._now_ns()
        self.odom = tuple(self.world.true_pose)
        self.contact = False
        self.steps = 0  #: actions taken
        self._move_end = 0
        self._published_at: float | None = None
        self.node.create_timer(0.05 if lockstep else 0.01, self._tick)

    # ---- the world's observation -------------------------------------------------------------
    def _publish(self) -> None:
        b, t = self.build, self.stamp
        clock = self._Clock()
        clock.clock = b["header"](t, "").stamp
        self.clock_pub.publish(clock)
        step = self.world.last_step
        self.odom_pub.publish(b["odometry"](t, "odom", "base_link", *self.odom))
        self.truth_pub.publish(b["odometry"](t, "map", "base_link", *tuple(step.true_pose)))
        bumper = self._Range(header=b["header"](t, "base_link"))
        bumper.radiation_type = self._Range.INFRARED
        bumper.min_range = bumper.max_range = 0.0  # a fixed-distance (contact) sensor
        bumper.range = -math.inf if self.contact else math.inf
        self.bumper_pub.publish(bumper)
        self.scan_pub.publish(b["range_scan"](t, "laser", step.scan))
        self._published_at = time.monotonic()

    def _now_ns(self) -> int:
        """Real time: the system clock (what a node without use_sim_time reads)."""
        return int(self.node.get_clock().now().nanoseconds)

    def _tick(self) -> None:
        if self.lockstep:
            if self.scan_pub.get_subscription_count() == 0:
                return
            if self._published_at is None or time.monotonic() - self._published_at > REPEAT_AFTER:
                self._publish()  # the same stamps: a node that has it takes it as a repeat
            return
        now = self._now_ns()
        if now - self.stamp >= SCAN_PERIOD_NS:
            self.stamp = now
            self._publish()
        else:
            clock = self._Clock()
            clock.clock = self.build["header"](now, "").stamp
            self.clock_pub.publish(clock)

    # ---- commands ----------------------------------------------------------------------------
    def _on_cmd(self, msg: Any) -> None:
        if msg.linear.x > 0.0:
            action = Action.forward
        elif msg.angular.z > 0.0:
            action = Action.turn_left
        elif msg.angular.z < 0.0:
            action = Action.turn_right
        else:
            return  # a stop: the action is over already
        log = self.node.get_logger()
        if self.world.episode_over:
            log.warning("a command after the episode's end: ignored until /gtsom_nav/reset")
            return
        if not self.lockstep:
            if self._now_ns() < self._move_end:
                log.warning("a command while the last action runs: ignored")
                return
            self._move_end = self._now_ns() + self.period_ns
        step = self.world.step(action)
        self.steps += 1
        self.odom = compose(self.odom, tuple(step.odometry))
        self.contact = step.outcome == Outcome.collision
        if self.lockstep:
            self.stamp += self.period_ns
            self._publish()

    def _on_reset(self, request: Any, response: Any) -> Any:
        step = self.world.reset()
        self.odom = tuple(step.true_pose)
        self.contact = False
        if self.lockstep:
            self.stamp += self.period_ns
            self._publish()
        response.success = True
        response.message = (
            f"episode {self.world.episodes} at {tuple(round(v, 3) for v in self.odom)}"
        )
        return response

    def destroy(self) -> None:
        self.node.destroy_node()
