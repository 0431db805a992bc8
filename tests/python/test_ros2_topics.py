"""A live run and a recorded one speak one interface: the agent node and the simulator publish
every topic of a ``run --record`` bag with the same type (but /tf and /tf_static: tf2_msgs has
no wheel for rclpy), so a user's tools read either."""

from __future__ import annotations

import time

import rclpy  # the [ros2] extra: `make test` installs it (these tests never skip)

from conftest import small_config
from gtsom_nav.experiments.record import TOPICS
from gtsom_nav.io.mazes import load_maze
from gtsom_nav.ros.node import AgentNode
from gtsom_nav.ros.session import LiveRun
from gtsom_nav.ros.sim import SimRobot
from ros2_support import new_domain

#: What the live side cannot publish, and why: no tf2_msgs wheel (docs/ros2.md).
NOT_LIVE = {"/tf", "/tf_static"}


def published(node, name: str) -> dict[str, str]:
    """A node's publishers: topic -> its one type (rclpy names types as pkg/msg/Type)."""
    found = node.get_publisher_names_and_types_by_node(name, "/")
    return {topic: types[0] for topic, types in found if len(types) == 1}


def test_the_live_nodes_publish_every_recorded_topic_with_its_type(monkeypatch, tmp_path):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=new_domain())
    config = small_config(2)
    run = LiveRun.learn(config, tmp_path / "run")
    try:
        agent = AgentNode(run, context=context)
        sim = SimRobot(load_maze(config.run.maze), config, 0, lockstep=True, context=context)
        recorded = {topic: msgtype for topic, msgtype in TOPICS if topic not in NOT_LIVE}

        def live() -> dict[str, str]:
            return {**published(agent.node, "gtsom_nav"), **published(agent.node, "gtsom_nav_sim")}

        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not recorded.keys() <= live().keys():
            time.sleep(0.05)  # the graph is discovered over DDS, even within one process
        found = live()
        assert {t: found.get(t) for t in recorded} == recorded
        assert NOT_LIVE <= {t for t, _ in TOPICS}  # the exception is the bag's, not a typo
        sim.destroy()
        agent.destroy()
    finally:
        run.close()
        context.try_shutdown()
