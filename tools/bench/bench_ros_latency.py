"""Latency of the agent node: from a /scan received to its /cmd_vel published.

The simulator (``gtsom-nav sim --ros --lockstep``, its own process) drives the node (in this
process) over Fast DDS on loopback; the node times each scan from the start of its callback
to the return of the command's publish (``AgentNode.latencies``: the pairing with /odom and
/ground_truth, the agent's step with the mapper's update, the command). The first
``--warmup`` steps are left out (the map's first growth, the allocators).

    .venv/bin/python tools/bench/bench_ros_latency.py              # faculty: 181 rays, 20 m
    .venv/bin/python tools/bench/bench_ros_latency.py --preset default --steps 2000

Targets: median <= 2 ms and 99th percentile <= 10 ms at 181 rays (docs/ros2.md has the figures).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--preset", default="faculty")
    parser.add_argument("--steps", type=int, default=1500, help="timed steps (1500)")
    parser.add_argument("--warmup", type=int, default=100)
    parser.add_argument("--domain", type=int, default=(os.getpid() % 90) + 5)
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()

    import rclpy

    from gtsom_nav import Config
    from gtsom_nav.ros.node import AgentNode
    from gtsom_nav.ros.runtime import spin
    from gtsom_nav.ros.session import LiveRun

    os.environ.update(ROS_DOMAIN_ID=str(args.domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    config = Config.preset(args.preset).apply(args.overrides)
    config.set("run.episodes", 100000)
    total = args.steps + args.warmup
    with tempfile.TemporaryDirectory() as tmp:
        config_file = Path(tmp) / "config.toml"
        config.save(config_file)
        sim = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "gtsom_nav",
                "sim",
                "--ros",
                "--lockstep",
                "--config",
                str(config_file),
            ],
            env=dict(os.environ),
        )
        context = rclpy.context.Context()
        rclpy.init(context=context, args=["bench", "--ros-args", "-p", "use_sim_time:=true"])
        run = LiveRun.learn(config, Path(tmp) / "run")
        node = AgentNode(run, context=context)
        started = time.perf_counter()
        try:
            spin(rclpy, context, [node], lambda: len(node.latencies) >= total)
        finally:
            wall = time.perf_counter() - started
            run.close()
            context.try_shutdown()
            sim.terminate()
            sim.wait()
    ms = 1e3 * np.array(list(node.latencies)[args.warmup : total])
    n_rays = config.world.n_rays
    print(
        f"{args.preset}: {n_rays} rays, {ms.size} steps ({len(run.rows)} episodes, "
        f"{total / wall:.0f} steps/s over DDS): /scan -> /cmd_vel median {np.median(ms):.2f} ms, "
        f"p90 {np.percentile(ms, 90):.2f} ms, p99 {np.percentile(ms, 99):.2f} ms, "
        f"max {ms.max():.2f} ms"
    )
    at = 1e3 * np.array(list(node.agent_times)[args.warmup : total])
    print(
        f"of which Agent.observe (the agent's step): median {np.median(at):.2f} ms, "
        f"p99 {np.percentile(at, 99):.2f} ms; load average {os.getloadavg()[0]:.1f} on "
        f"{os.cpu_count()} cores"
    )
    ok = np.median(ms) <= 2.0 and np.percentile(ms, 99) <= 10.0
    print("targets (median <= 2 ms, p99 <= 10 ms):", "met" if ok else "NOT met")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
