"""The agent as a ROS 2 node (rclpy): ``gtsom-nav ros learn`` and ``gtsom-nav ros act``.

A thin layer over the Agent the CLI runs: the node turns messages into the agent's
observations (``Agent.begin_episode(scan, start_pose)``, ``Agent.choose_action()``,
``Agent.observe(...)``: the same step as ``Agent.step`` with the world's part done by the
robot) and each action into a velocity command.

Topics (REP 103/105 conventions)::

    in   /scan                sensor_msgs/LaserScan      the scanner (world.n_rays rays over
                                                         world.fov, to world.range_max)
         /odom                nav_msgs/Odometry          the robot's pose in its odom frame
         /goal_pose           geometry_msgs/PoseStamped  a goal, frame map (RViz's "2D Goal
                                                         Pose"); none: the maze's goal
         /ground_truth        nav_msgs/Odometry          optional (a simulator): the true pose,
                                                         frame map (start poses, the goal test,
                                                         the mapper's error figures)
         /bumper              sensor_msgs/Range          optional: a contact sensor (REP 117's
                                                         fixed-distance reading: -inf contact,
                                                         +inf none)
    out  /cmd_vel             geometry_msgs/Twist        each action held for its duration, then 0
         /map                 nav_msgs/OccupancyGrid     the mapper's grid (transient local)
         /gtsom_nav/pose      geometry_msgs/PoseWithCovarianceStamped   the mapper's estimate
         /gtsom_nav/markers   visualization_msgs/MarkerArray   where each unit wins, a colour
                                                         per group (the paper's figure 4)
         /gtsom_nav/episode   std_msgs/String            a JSON object per episode (its
                                                         episodes.csv row)
         /gtsom_nav/winner, /gtsom_nav/group   std_msgs/Int32   each step's winning unit, its group
    uses /gtsom_nav/reset     std_srvs/Trigger           the robot's reset, when offered

One step: an observation (a scan, with the newest /odom at or before its stamp, and the
optional streams' messages) -> the agent's action -> the command, held for T = forward_step /
forward_speed seconds (forward: forward_speed m/s; a turn: turn_angle / T rad/s), then a zero
command -> the next observation is the first scan stamped at or after the action's end.

Episodes: before each one the node calls /gtsom_nav/reset when it is offered (the simulator's:
a new start), otherwise it waits for a new /goal_pose (the first episode starts at once). The
episode starts at the pose /ground_truth gives, else where the mapper's estimate and the
odometry put the robot (the odom pose, in the first episode). It ends in a collision (a
/bumper contact, or without a bumper a valid range below ``collision_range``), at the goal
(the pose within the goal radius of the goal: /ground_truth's pose when it is published, else
the mapper's estimate) or after world.max_steps actions; rewards are the world's.

Refused, with a logged reason (``refusals`` keeps them), the node going on: a scan of another
ray count or geometry than the first (and the config's world sensor), a message in another
frame than the first of its topic (a goal not in map), a message not newer than the last of
its topic, an odometry increment that would take the robot beyond the map's bound
(mapper.max_map_size around the first start). Invalid ranges (NaN, negative, out of limits)
are no returns, as the bag reader reads them.
"""

from __future__ import annotations

import json
import math
import time
from collections import deque
from typing import Any

import numpy as np

from gtsom_nav._core import Odometry, Outcome, Pose2D, RangeScan, ray_layout
from gtsom_nav.analysis.gtsom import group_of_units
from gtsom_nav.ros.markers import Wins
from gtsom_nav.ros.messages import between, builders, compose, read_scan, stamp_ns, yaw_of
from gtsom_nav.ros.session import LiveRun

__all__ = ["AgentNode", "config_parameters"]

NS = 1_000_000_000
FORWARD = 2  # Action.forward
#: Messages of each stream kept to pair with a scan.
HISTORY = 64


def _param_value(value: Any) -> Any:
    """A config value as a ROS parameter value (enums by name)."""
    if isinstance(value, (bool, int, float, str)):
        return value
    name = getattr(value, "name", None)
    return name if isinstance(name, str) else None


def config_parameters(config: Any) -> dict[str, Any]:
    """Every config key the node offers as a ROS parameter (``gtsom.tau``), with its value."""
    out = {}
    for key in config.keys():
        value = _param_value(config.get(key))
        if value is not None:
            out[key] = value
    return out


class AgentNode:
    """The node (built on an rclpy Node made here). ``run`` is the LiveRun (its agent and
    folder); ``context`` an rclpy Context (None: the default one)."""

    def __init__(
        self,
        run: LiveRun,
        *,
        context: Any = None,
        name: str = "gtsom_nav",
        argv: list[str] | None = None,
    ):
        from rcl_interfaces.msg import ParameterDescriptor
        from rclpy.node import Node
        from rclpy.qos import (
            DurabilityPolicy,
            QoSProfile,
            ReliabilityPolicy,
        )

        self.run = run
        self.node = Node(name, context=context, cli_args=argv)
        node = self.node
        # Our config keys as parameters: a -p key:=value overrides the config (and is saved).
        dynamic = ParameterDescriptor(dynamic_typing=True)
        changed = []
        for key, value in config_parameters(run.config).items():
            given = node.declare_parameter(key, value, dynamic).value
            if given != value:
                changed.append((key, given))
        if changed:
            self._apply_parameters(changed)
        agent = run.agent
        world = agent.world.params
        self.world = world
        self.period_ns = round(NS * world.forward_step / world.forward_speed)
        self.turn_rate = world.turn_angle * NS / self.period_ns
        node.declare_parameter("collision_range", float(world.robot_radius))
        node.declare_parameter("sensor_qos", "best_effort")
        self.collision_range = float(node.get_parameter("collision_range").value)
        angle_min, increment = ray_layout(world.n_rays, world.fov)
        self.layout = (float(angle_min), float(increment))
        self.maze_goal = (agent.maze.goal.x, agent.maze.goal.y)
        self.goal = self.maze_goal
        self.goal_radius = agent.world.goal_radius
        self.build = builders()
        self.refusals: list[str] = []
        #: Seconds from each scan's callback to its command's publication (perf_counter).
        self.latencies: deque = deque(maxlen=1 << 20)
        self._wins = Wins()
        #: Seconds of each Agent.observe call (the agent's share of the latency).
        self.agent_times: deque = deque(maxlen=1 << 20)
        self._scan_frame: str | None = None
        self._scan_geometry: tuple | None = None
        self._frames: dict[str, tuple[str, str]] = {}
        self._last_stamp: dict[str, int] = {}
        self._odom: deque = deque(maxlen=HISTORY)
        self._truth: deque = deque(maxlen=HISTORY)
        self._bumper: deque = deque(maxlen=HISTORY)
        self._pending_scan: tuple | None = None  # (stamp, reading, received perf time)
        # Episode state.
        self._state = "start"  # start | resetting | waiting_goal | observe | acting
        self._not_before = -1  # observations stamped at or before this are not the next one
        self._action = -1
        self._action_end = 0
        self._zero_sent = True
        self._odom_used: Any = None  # the /odom pose of the last observation
        self._obs_stamp = 0
        self._steps = 0
        self._reset_future: Any = None
        self._goal_seen = 0
        self._origin: tuple | None = None
        self.finished = run.finished

        from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, Twist
        from nav_msgs.msg import OccupancyGrid
        from nav_msgs.msg import Odometry as OdometryMsg
        from sensor_msgs.msg import LaserScan, Range
        from std_msgs.msg import Int32, String
        from std_srvs.srv import Trigger
        from visualization_msgs.msg import MarkerArray

        self._Twist = Twist
        # The three actions' commands, made once (Action: 0 left, 1 right, 2 forward).
        left, right, forward = Twist(), Twist(), Twist()
        left.angular.z, right.angular.z = self.turn_rate, -self.turn_rate
        forward.linear.x = float(world.forward_speed)
        self._commands = (left, right, forward)
        self._String = String
        self._Trigger = Trigger
        # Best effort (the sensor-data default) takes a reliable publisher too; reliable
        # would refuse a best-effort lidar driver's.
        reliable = node.get_parameter("sensor_qos").value == "reliable"
        sensor_qos = QoSProfile(
            depth=HISTORY,
            reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        )
        # The scan last: the executor takes ready messages in this order, so that a scan
        # finds the odometry of its stamp already in (a robot publishes it first).
        node.create_subscription(OdometryMsg, "/odom", self._on_odom, sensor_qos)
        node.create_subscription(OdometryMsg, "/ground_truth", self._on_truth, sensor_qos)
        node.create_subscription(Range, "/bumper", self._on_bumper, sensor_qos)
        node.create_subscription(LaserScan, "/scan", self._on_scan, sensor_qos)
        node.create_subscription(PoseStamped, "/goal_pose", self._on_goal, 10)
        self.cmd = node.create_publisher(Twist, "/cmd_vel", 10)
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.map_pub = node.create_publisher(OccupancyGrid, "/map", latched)
        self.pose_pub = node.create_publisher(PoseWithCovarianceStamped, "/gtsom_nav/pose", 10)
        self.marker_pub = node.create_publisher(MarkerArray, "/gtsom_nav/markers", latched)
        self.episode_pub = node.create_publisher(String, "/gtsom_nav/episode", 10)
        # The winner and its group after each observation, as a recorded run has them.
        self.winner_pub = node.create_publisher(Int32, "/gtsom_nav/winner", 10)
        self.group_pub = node.create_publisher(Int32, "/gtsom_nav/group", 10)
        self._Int32 = Int32
        self.reset: Any = node.create_client(Trigger, "/gtsom_nav/reset")
        # Polled on the steady clock: with use_sim_time a lockstep simulator's clock stands
        # still until it gets a command (the tick compares the ROS time itself).
        from rclpy.clock import Clock, ClockType

        node.create_timer(0.02, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._log = node.get_logger()
        self._log.info(
            f"{'learning' if run.learning else 'acting'} in {run.out}: episode "
            f"{run.done + 1} of {run.total}, {world.n_rays} rays, action {self.period_ns / NS} s"
        )

    # ---- configuration ----------------------------------------------------------------------
    def _apply_parameters(self, changed: list[tuple[str, Any]]) -> None:
        run = self.run
        if not run.learning or run.agent.history:
            raise ValueError(
                "config parameters (" + ", ".join(k for k, _ in changed) + ") can only be "
                "given to a new learning run (a resumed or acting one has its config.toml)"
            )
        from gtsom_nav.config import Config
        from gtsom_nav.experiments.run import config_fingerprint, new_agent
        from gtsom_nav.io.files import atomic_write
        from gtsom_nav.io.run_folder import CHECKPOINT_FILE, CONFIG_FILE

        config: Config = run.config.copy()
        for key, value in changed:
            config.set(key, value)
        config.validate()
        run.config = config
        run.agent = new_agent(config)
        run.fingerprint = config_fingerprint(config)
        config.save(run.out / CONFIG_FILE)
        atomic_write(run.out / CHECKPOINT_FILE, run.agent.to_bytes(run.fingerprint))

    # ---- refusals ---------------------------------------------------------------------------
    def _refuse(self, topic: str, why: str) -> None:
        self.refusals.append(f"{topic}: {why}")
        self._log.warning(f"refused a {topic} message: {why}")

    def _fresh(self, topic: str, msg: Any) -> int | None:
        """The header stamp if the message is newer than the last of its topic and in the
        frames of the first; else None (refused)."""
        stamp = stamp_ns(msg.header.stamp)
        child = getattr(msg, "child_frame_id", "")
        frames = (msg.header.frame_id, child)
        first = self._frames.setdefault(topic, frames)
        if frames != first:
            self._refuse(topic, f"frames {frames} differ from the first message's {first}")
            return None
        last = self._last_stamp.get(topic)
        if last is not None and stamp <= last:
            if stamp < last:
                self._refuse(topic, f"stamp {stamp} ns is older than the last one's {last} ns")
            return None  # the same stamp again: a repeat, not news
        self._last_stamp[topic] = stamp
        return stamp

    # ---- incoming ---------------------------------------------------------------------------
    def _on_odom(self, msg: Any) -> None:
        stamp = self._fresh("/odom", msg)
        if stamp is None:
            return
        p = msg.pose.pose
        pose = (float(p.position.x), float(p.position.y), yaw_of(p.orientation))
        if not all(math.isfinite(v) for v in pose):
            self._refuse("/odom", f"pose {pose} is not finite")
            return
        if self._odom and self.run.agent.in_episode:
            # The estimate the pose would give, against the newest pose accepted.
            estimate = compose(tuple(self.run.agent.mapper.pose), between(self._odom[-1][1], pose))
            if not self._within_bound(estimate):
                self._refuse(
                    "/odom",
                    f"pose {tuple(round(v, 3) for v in pose)} jumps from "
                    f"{tuple(round(v, 3) for v in self._odom[-1][1])}: beyond the map's bound "
                    "(mapper.max_map_size around the first start)",
                )
                return
        self._odom.append((stamp, pose))
        self._try_observation()

    def _on_truth(self, msg: Any) -> None:
        stamp = self._fresh("/ground_truth", msg)
        if stamp is None:
            return
        p = msg.pose.pose
        self._truth.append(
            (stamp, (float(p.position.x), float(p.position.y), yaw_of(p.orientation)))
        )
        self._try_observation()

    def _on_bumper(self, msg: Any) -> None:
        stamp = self._fresh("/bumper", msg)
        if stamp is None:
            return
        self._bumper.append((stamp, float(msg.range) == -math.inf))
        self._try_observation()

    def _on_goal(self, msg: Any) -> None:
        if msg.header.frame_id not in ("map", ""):
            self._refuse("/goal_pose", f"frame {msg.header.frame_id!r} is not map")
            return
        x, y = float(msg.pose.position.x), float(msg.pose.position.y)
        if not (math.isfinite(x) and math.isfinite(y)):
            self._refuse("/goal_pose", f"position ({x}, {y}) is not finite")
            return
        self.goal = (x, y)
        self._goal_seen += 1
        self._log.info(f"goal ({x:.2f}, {y:.2f})")

    def _on_scan(self, msg: Any) -> None:
        received = time.perf_counter()
        stamp = self._fresh("/scan", msg)
        if stamp is None:
            return
        try:
            reading = read_scan(msg)
        except ValueError as e:
            self._refuse("/scan", str(e))
            return
        geometry = (
            reading.ranges.size,
            reading.angle_min,
            reading.angle_increment,
            reading.range_max,
        )
        if self._scan_geometry is None:
            n = self.world.n_rays
            want = (n, *self.layout, float(self.world.range_max))
            if geometry[0] != n or not np.allclose(geometry[1:], want[1:], rtol=0, atol=1e-6):
                self._refuse(
                    "/scan",
                    f"{geometry[0]} rays from {geometry[1]:.6f} rad by {geometry[2]:.6f} rad to "
                    f"{geometry[3]} m; the config's sensor (world.n_rays, fov, range_max) is "
                    f"{n} rays from {want[1]:.6f} by {want[2]:.6f} to {want[3]} m",
                )
                return
            self._scan_geometry = geometry
        elif geometry != self._scan_geometry:
            self._refuse(
                "/scan",
                f"{geometry[0]} rays (geometry {geometry[1:]}), but the first scan had "
                f"{self._scan_geometry[0]} ({self._scan_geometry[1:]})",
            )
            return
        if reading.invalid:
            self._log.debug(f"/scan {stamp}: {reading.invalid} rays without a return")
        # Kept before an episode too: its observation may come before the reset's response
        # (or, without a reset, before the node is ready).
        if self._state in ("observe", "start_observation", "resetting", "start"):
            self._pending_scan = (stamp, reading, received)
            self._try_observation()

    # ---- pairing ----------------------------------------------------------------------------
    @staticmethod
    def _at(stream: deque, stamp: int) -> Any:
        """The newest entry at or before ``stamp`` once one at or after it has arrived;
        None while waiting; False when there is none at or before it."""
        if not stream or stream[-1][0] < stamp:
            return None
        best = None
        for entry in stream:
            if entry[0] <= stamp:
                best = entry
        return best if best is not None else False

    def _try_observation(self) -> None:
        if self._pending_scan is None or self._state not in ("observe", "start_observation"):
            return
        stamp, reading, received = self._pending_scan
        if stamp <= self._not_before:  # during the action, or before the reset
            self._pending_scan = None
            return
        odom = self._at(self._odom, stamp)
        if odom is None:
            return
        truth: Any = self._at(self._truth, stamp) if self._truth else False
        if truth is None:
            return
        if self._bumper and self._bumper[-1][0] < stamp:
            return
        self._pending_scan = None
        if odom is False:
            self._log.debug(f"/scan {stamp}: no /odom at or before it")
            return
        contact = any(c for s, c in self._bumper if self._obs_stamp < s <= stamp)
        self._observe(stamp, reading, odom[1], truth[1] if truth else None, contact, received)

    # ---- the agent's step -------------------------------------------------------------------
    def _scan(self, reading: Any) -> RangeScan:
        valid = reading.valid if reading.invalid else None
        return RangeScan(
            reading.ranges,
            self.layout[0],
            self.layout[1],
            float(self.world.range_max),
            valid=valid,
        )

    def _observe(
        self,
        stamp: int,
        reading: Any,
        odom: tuple,
        truth: tuple | None,
        contact: bool,
        received: float,
    ) -> None:
        agent = self.run.agent
        scan = self._scan(reading)
        if self._state == "start_observation":
            if truth is not None:
                start = truth
            elif self._odom_used is None:
                start = odom
            else:
                start = compose(tuple(agent.mapper.pose), between(self._odom_used, odom))
            if self._origin is None:
                self._origin = start
            if not self._within_bound(start):
                self._refuse("/odom", f"start pose {start} is beyond the map's bound")
                return
            agent.begin_episode(scan, Pose2D(*start))
            self._steps = 0
            winner: int | None = None
        else:
            increment = between(self._odom_used, odom)
            self._steps += 1
            outcome = self._outcome(agent, reading, truth, contact)
            w = self.world
            if outcome == Outcome.collision:
                reward = w.collision_reward
            elif outcome == Outcome.goal:
                reward = w.goal_reward
            else:
                reward = w.move_reward if self._action == FORWARD else w.turn_reward
            true_pose = Pose2D(*truth) if truth is not None else None
            started = time.perf_counter()
            step = agent.observe(
                scan, Odometry(*increment), reward, outcome, self._steps, true_pose
            )
            self.agent_times.append(time.perf_counter() - started)
            self._wins.add(step.winner, tuple(step.estimated_pose))
            if step.outcome != Outcome.running:
                self._odom_used, self._obs_stamp = odom, stamp
                self._publish_state(stamp, int(step.winner))
                self._end_episode()
                return
            winner = int(step.winner)
        self._odom_used, self._obs_stamp = odom, stamp
        self._act(stamp, received)
        self._publish_state(stamp, winner)  # after the command: not on its latency

    def _within_bound(self, pose: tuple) -> bool:
        origin = self._origin or pose
        half = 0.5 * self.run.agent.params.mapper.max_map_size - float(self.world.range_max)
        return abs(pose[0] - origin[0]) <= half and abs(pose[1] - origin[1]) <= half

    def _outcome(self, agent: Any, reading: Any, truth: tuple | None, contact: bool) -> Any:
        if self._bumper:
            collided = contact
        else:
            valid = reading.ranges[reading.valid]
            collided = bool(valid.size) and float(valid.min()) < self.collision_range
        if collided:
            return Outcome.collision
        x, y = truth[:2] if truth is not None else tuple(agent.mapper.pose)[:2]
        gx, gy = x - self.goal[0], y - self.goal[1]
        if gx * gx + gy * gy <= self.goal_radius * self.goal_radius:
            return Outcome.goal
        if self._steps >= self.world.max_steps:
            return Outcome.timeout
        return Outcome.running

    def _act(self, stamp: int, received: float) -> None:
        self._action = self.run.agent.choose_action()
        self.cmd.publish(self._commands[self._action])
        self.latencies.append(time.perf_counter() - received)
        now = self.node.get_clock().now().nanoseconds
        self._action_end = max(now, stamp) + self.period_ns
        self._not_before = self._action_end - 1
        self._zero_sent = False
        self._state = "observe"

    def _stop(self) -> None:
        if not self._zero_sent:
            self.cmd.publish(self._Twist())
            self._zero_sent = True

    def _tick(self) -> None:
        if not self._zero_sent and self.node.get_clock().now().nanoseconds >= self._action_end:
            self._stop()
        if self._state == "start":
            self._begin()
        elif self._state == "waiting_goal" and self._goal_seen > self._goal_mark:
            self._not_before = self._obs_stamp
            self._state = "start_observation"

    def _begin(self) -> None:
        """Before an episode: the robot's reset when it offers one, else (after the first
        episode) a new goal."""
        if self.run.finished:
            return
        if not self._cmd_ready():
            return
        if self._odom_used is None:
            # Before the first episode, a message of every stream the robot publishes: the
            # topics are matched one by one, and an observation must not miss the ground
            # truth or the bumper because its topic matched later than /scan's.
            for topic, stream in (
                ("/odom", self._odom),
                ("/ground_truth", self._truth),
                ("/bumper", self._bumper),
            ):
                if not stream and (topic == "/odom" or self.node.count_publishers(topic) > 0):
                    return
        if self.reset.service_is_ready():
            self._reset_stamp = max(self.node.get_clock().now().nanoseconds, self._obs_stamp)
            self._reset_future = self.reset.call_async(self._Trigger.Request())
            self._state = "resetting"
            # Taken up as soon as it arrives (the executor runs the callback), not at the next
            # tick: the episode's first scan waits on it.
            self._reset_future.add_done_callback(self._on_reset)
        elif self._odom_used is None:
            self._not_before = -1
            self._state = "start_observation"
            self._try_observation()
        else:
            self._goal_mark = self._goal_seen
            self._state = "waiting_goal"
            self._log.info("episode over: waiting for a new /goal_pose")

    def _on_reset(self, future: Any) -> None:
        if self._state != "resetting" or future is not self._reset_future:
            return
        response = future.result()
        if response is None or not response.success:
            why = response.message if response is not None else "no response"
            self._log.warning(f"/gtsom_nav/reset failed ({why}); trying again")
            self._state = "start"
            return
        self._not_before = self._reset_stamp
        self._state = "start_observation"
        self._try_observation()

    def _cmd_ready(self) -> bool:
        """Whether a subscriber has matched /cmd_vel (a command before that would be lost)."""
        return self.cmd.get_subscription_count() > 0

    def _end_episode(self) -> None:
        self._stop()
        row = self.run.episode_ended()
        self.episode_pub.publish(self._String(data=json.dumps(row)))
        self._log.info(
            f"episode {row['episode']}: {row['outcome']} after {row['steps']} steps, reward "
            f"{row['total_reward']}"
        )
        self._publish_markers()
        if self.run.finished:
            self.finished = True
        self._state = "start"
        self._begin()  # the next episode's reset now, not at the next tick

    # ---- outgoing state ---------------------------------------------------------------------
    def _publish_state(self, stamp: int, winner: int | None) -> None:
        if winner is not None:  # each step's winner and its group, as a recorded run has them
            self.winner_pub.publish(self._Int32(data=winner))
            if self.group_pub.get_subscription_count():  # the labels: a walk of the graph
                group = group_of_units(self.run.agent.gtsom).get(winner, -1) + 1
                self.group_pub.publish(self._Int32(data=group))
        agent = self.run.agent
        mapper = agent.mapper
        self.pose_pub.publish(
            self.build["pose_with_covariance"](stamp, "map", *tuple(mapper.pose), mapper.covariance)
        )
        if self.map_pub.get_subscription_count() and (
            self._steps % 10 == 0 or not agent.in_episode
        ):
            self.map_pub.publish(
                self.build["occupancy_grid"](stamp, "map", mapper.occupancy_grid())
            )

    def _publish_markers(self) -> None:
        if not self.marker_pub.get_subscription_count():
            return
        self.marker_pub.publish(self._wins.markers(self.run.agent, self._obs_stamp, self.build))

    def destroy(self) -> None:
        self._stop()
        self.node.destroy_node()
