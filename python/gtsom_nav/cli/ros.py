"""``gtsom-nav ros learn|act`` and ``gtsom-nav sim --ros``: the parsers and the commands
(:mod:`gtsom_nav.ros` imported when one runs: the CLI starts without the ``ros2`` extra)."""

from __future__ import annotations

import argparse
import datetime as _dt
from pathlib import Path
from typing import Any

from gtsom_nav.cli.args import add_config_arguments, config_from_args, positive_int

__all__ = ["add_ros_parsers", "cmd_goal", "cmd_ros", "cmd_sim"]


def _ros_args(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--ros-args",
        dest="ros_args",
        nargs=argparse.REMAINDER,
        default=[],
        help="the rest goes to ROS (-p gtsom.tau:=0.002 -p use_sim_time:=true)",
    )


def add_ros_parsers(subparsers: Any) -> None:
    """Add ``gtsom-nav ros`` and ``gtsom-nav sim`` to the command's subparsers."""
    ros = subparsers.add_parser(
        "ros",
        help="the agent as a ROS 2 node on a live robot (the [ros2] extra; docs/ros2.md)",
        description="Subscribes /scan, /odom, /goal_pose (and /ground_truth, /bumper when "
        "a simulator publishes them); publishes /cmd_vel, /map, /gtsom_nav/pose, "
        "/gtsom_nav/markers, /gtsom_nav/episode; calls /gtsom_nav/reset between episodes "
        "when offered. The run folder is written as `gtsom-nav run` writes it.",
    )
    modes = ros.add_subparsers(dest="mode", required=True)
    learn = modes.add_parser("learn", help="Q-learning online into a run folder")
    add_config_arguments(learn)
    learn.add_argument("--out", metavar="DIR", help="run folder (default runs/ros-<date-time>/)")
    learn.add_argument("--resume", metavar="DIR", help="continue the run in DIR")
    _ros_args(learn)
    learn.set_defaults(func=cmd_ros)
    act = modes.add_parser("act", help="greedy episodes from a run folder's checkpoint")
    act.add_argument("run_dir", metavar="RUN_DIR", help="the run folder whose agent acts")
    act.add_argument("--episodes", type=positive_int, default=10, help="episodes (10)")
    act.add_argument("--out", metavar="DIR", help="their folder (default RUN_DIR/act-<date-time>/)")
    _ros_args(act)
    act.set_defaults(func=cmd_ros)
    goal = modes.add_parser("goal", help="send a goal (/goal_pose, frame map) to the node")
    goal.add_argument("x", type=float, help="metres")
    goal.add_argument("y", type=float, help="metres")
    goal.add_argument("--wait", type=float, default=10.0, help="seconds to wait for the node (10)")
    _ros_args(goal)
    goal.set_defaults(func=cmd_goal)

    sim = subparsers.add_parser(
        "sim",
        help="the Box2D world as a ROS 2 robot (--ros; the [ros2] extra)",
        description="Publishes /clock, /scan, /odom, /ground_truth, /bumper; subscribes "
        "/cmd_vel; offers /gtsom_nav/reset. --lockstep: one action per command, the clock "
        "advanced by it, so that a node's episodes equal `gtsom-nav run`'s.",
    )
    sim.add_argument("--ros", action="store_true", required=True, help="serve the world over ROS 2")
    sim.add_argument("--lockstep", action="store_true", help="one action per command")
    add_config_arguments(
        sim
    )  # --maze, --seed: the run's (the world's seed is derived as the agent's)
    _ros_args(sim)
    sim.set_defaults(func=cmd_sim)


def cmd_ros(args: argparse.Namespace) -> int:
    from gtsom_nav.ros.runtime import init, require_rclpy, spin

    rclpy = require_rclpy()
    from gtsom_nav.ros.node import AgentNode
    from gtsom_nav.ros.session import LiveRun

    if args.mode == "learn":
        if args.resume:
            if args.out or args.config or args.preset or args.overrides or args.maze or args.seed:
                raise ValueError("--resume DIR takes its config from DIR: no --out/--config/--set")
            run = LiveRun.resume(args.resume)
        else:
            out = args.out or str(Path("runs") / _dt.datetime.now().strftime("ros-%Y%m%d-%H%M%S"))
            run = LiveRun.learn(config_from_args(args), out)
    else:
        stamp = _dt.datetime.now().strftime("act-%Y%m%d-%H%M%S")
        run = LiveRun.act(args.run_dir, args.out or Path(args.run_dir) / stamp, args.episodes)
    context = init(rclpy, args.ros_args)
    try:
        node = AgentNode(run, context=context)
        spin(rclpy, context, [node], lambda: node.finished)
        print(f"{run.out}: {run.done} episodes")
    finally:
        run.close()
        context.try_shutdown()
    return 0


def cmd_sim(args: argparse.Namespace) -> int:
    from gtsom_nav.ros.runtime import init, require_rclpy, spin

    rclpy = require_rclpy()
    from gtsom_nav.io.mazes import load_maze
    from gtsom_nav.ros.sim import SimRobot

    config = config_from_args(args)
    context = init(rclpy, args.ros_args)
    try:
        sim = SimRobot(
            load_maze(config.run.maze),
            config,
            config.run.seed,
            lockstep=args.lockstep,
            context=context,
        )
        spin(rclpy, context, [sim])
    finally:
        context.try_shutdown()
    return 0


def cmd_goal(args: argparse.Namespace) -> int:
    """One /goal_pose, once a subscriber (the node) is there: RViz's "2D Goal Pose" without
    RViz."""
    import math
    import time

    from gtsom_nav.ros.messages import builders
    from gtsom_nav.ros.runtime import init, require_rclpy

    if not (math.isfinite(args.x) and math.isfinite(args.y)):
        raise ValueError(f"the goal must be finite, got ({args.x}, {args.y})")
    rclpy = require_rclpy()
    from geometry_msgs.msg import PoseStamped

    context = init(rclpy, args.ros_args)
    try:
        node = rclpy.create_node("gtsom_nav_goal", context=context)
        pub = node.create_publisher(PoseStamped, "/goal_pose", 10)
        end = time.monotonic() + args.wait
        while pub.get_subscription_count() == 0:
            if time.monotonic() > end:
                raise RuntimeError(f"no node subscribes /goal_pose within {args.wait} s")
            time.sleep(0.05)
        stamp = node.get_clock().now().nanoseconds
        pub.publish(builders()["pose_stamped"](stamp, "map", args.x, args.y, 0.0))
        from rclpy.duration import Duration

        # Reliable: the node has it once it acknowledged it (a busy machine may take a while).
        if not pub.wait_for_all_acked(Duration(seconds=args.wait)):
            raise RuntimeError(f"the node did not take the goal within {args.wait} s")
        node.destroy_node()
        print(f"goal ({args.x}, {args.y}) sent")
    finally:
        context.try_shutdown()
    return 0
