"""``gtsom-nav run --record EPISODES``: chosen episodes of a run as a ROS 2 bag (MCAP), to open
in RViz or Foxglove, or to replay (``gtsom-nav replay``).

The bag, ``record/`` in the run folder, holds for every observation of a recorded episode
(its start and each step after), stamped ``1 s + (agent steps so far + episode index) *
forward_step / forward_speed`` (the simulator has no clock; one observation per step's time,
strictly increasing across episodes)::

    /scan            sensor_msgs/LaserScan, frame laser; a ray with no echo (the simulator
                     reads exactly range_max) is +inf (REP 117: nothing within range)
    /odom            nav_msgs/Odometry odom -> base_link: the world's noisy odometry
                     increments composed from the episode's start pose (the pose the robot
                     is put at and the mapper told: REP 105's odom restarts each episode)
    /tf              odom -> base_link (the same pose) and map -> odom (the mapper's
                     estimate: map -> base_link = map -> odom * odom -> base_link)
    /tf_static       base_link -> laser: zero (the simulated laser is at the robot's centre)
    /ground_truth    nav_msgs/Odometry map -> base_link: the simulator's true pose
    /gtsom_nav/pose  geometry_msgs/PoseWithCovarianceStamped, frame map: the mapper's
                     estimate and its covariance
    /gtsom_nav/winner  std_msgs/Int32: the GTSOM's winning unit id after the observation
    /gtsom_nav/group   std_msgs/Int32: the winner's group, 1-based, as Gtsom.group_labels()
                     numbers them at that moment (groups are renumbered as the network grows)
    /map             nav_msgs/OccupancyGrid, frame map, at each recorded episode's end: the
                     learnt grid (0-100; -1 unknown: probability exactly 0.5)
    /gtsom_nav/episode  std_msgs/String at each recorded episode's end: its episodes.csv row
                     as a JSON object

The map frame is the maze's frame (the simulator's world). Every topic but /tf and /tf_static
is a topic of a live run with the same type (``gtsom-nav sim --ros`` and ``gtsom-nav ros``,
:mod:`gtsom_nav.ros`), the messages built by the same code (:mod:`gtsom_nav.io.ros_msgs`).

Recording steps the agent one primitive step at a time (``Agent.step``) instead of
``run_episode``: the same episode, bit for bit (a test compares the runs' episodes.csv and
checkpoints).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
from collections.abc import Collection, Iterator
from pathlib import Path
from typing import Any

from gtsom_nav._core import Outcome
from gtsom_nav.analysis.gtsom import group_of_units
from gtsom_nav.io.ros_msgs import (
    LASER_SCAN,
    OCCUPANCY_GRID,
    ODOMETRY,
    POSE_WITH_COVARIANCE_STAMPED,
    TF_MESSAGE,
    Ros2BagWriter,
)
from gtsom_nav.io.run_folder import record_row

__all__ = ["PARTIAL_FOLDER", "RECORD_FOLDER", "TOPICS", "EpisodeRecorder", "parse_episodes"]

#: The bag's folder in the run folder.
RECORD_FOLDER = "record"
#: Where the bag is written (as PARTIAL_FOLDER/RECORD_FOLDER) until every recorded episode is
#: in it, then moved to RECORD_FOLDER:
#: a run killed while recording leaves no unreadable record/ behind, and its resume records
#: the run again (gtsom_nav.experiments.run.run_experiment).
PARTIAL_FOLDER = ".record.partial"
START_NS = 1_000_000_000
INT32 = "std_msgs/msg/Int32"
STRING = "std_msgs/msg/String"
#: The bag's topics and their types (the module's docstring says what each holds).
TOPICS: tuple[tuple[str, str], ...] = (
    ("/scan", LASER_SCAN),
    ("/odom", ODOMETRY),
    ("/tf", TF_MESSAGE),
    ("/tf_static", TF_MESSAGE),
    ("/ground_truth", ODOMETRY),
    ("/gtsom_nav/pose", POSE_WITH_COVARIANCE_STAMPED),
    ("/gtsom_nav/winner", INT32),
    ("/gtsom_nav/group", INT32),
    ("/map", OCCUPANCY_GRID),
    ("/gtsom_nav/episode", STRING),
)


def parse_episodes(spec: str, total: int) -> list[int]:
    """The 1-based episodes of a spec like ``1,5,100-110`` (sorted, each once). ValueError
    for a malformed spec, an empty range, episode 0 or one beyond the run's ``total``."""
    episodes: set[int] = set()
    for part in spec.split(","):
        # ASCII digits only: \d (and int()) take any script's, so "٣" read as episode 3.
        m = re.fullmatch(r"\s*([0-9]+)\s*(?:-\s*([0-9]+)\s*)?", part, flags=re.ASCII)
        if m is None:
            raise ValueError(
                f"--record {spec!r}: {part.strip()!r} is not an episode or a range "
                "(e.g. 1,5,100-110)"
            )
        lo = int(m.group(1))
        hi = int(m.group(2)) if m.group(2) is not None else lo
        if lo < 1 or hi < lo:
            raise ValueError(
                f"--record {spec!r}: {part.strip()!r}: episodes are numbered from "
                "1 and a range runs upwards"
            )
        if hi > total:
            raise ValueError(
                f"--record {spec!r}: episode {hi} is beyond the run's {total} episodes"
            )
        episodes.update(range(lo, hi + 1))
    return sorted(episodes)


def _compose(a: tuple[float, float, float], b: tuple[float, float, float]) -> tuple:
    c, s = math.cos(a[2]), math.sin(a[2])
    return (
        a[0] + c * b[0] - s * b[1],
        a[1] + s * b[0] + c * b[1],
        math.remainder(a[2] + b[2], 2 * math.pi),
    )


def _inverse(a: tuple[float, float, float]) -> tuple:
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2])


class EpisodeRecorder:
    """The recorded episodes' bag: :meth:`run_episode` runs one episode of the agent and writes
    it; :meth:`close` ends the bag. Frames: map, odom, base_link, laser."""

    def __init__(self, run_dir: str | os.PathLike[str], agent: Any):
        self.path = Path(run_dir) / RECORD_FOLDER
        if os.path.lexists(self.path):  # a run folder of ours: an earlier session's bag
            raise FileExistsError(f"{self.path}: exists; record into a new run folder")
        with self._naming_the_file():
            self.bag = Ros2BagWriter(self.path, "mcap").__enter__()
        for topic, msgtype in TOPICS:
            self.bag.add(topic, msgtype)
        params = agent.world.params
        self.period_ns = round(1e9 * params.forward_step / params.forward_speed)
        self.static_written = False
        self.types = self.bag.typestore.types

    @contextlib.contextmanager
    def _naming_the_file(self) -> Iterator[None]:
        """An OSError of the bag's writer (a full disk: rosbags's message names no file) named
        with the bag's file."""
        try:
            yield
        except OSError as e:
            if e.filename is not None:
                raise
            file = self.path / f"{self.path.name}.mcap"
            raise OSError(e.errno, e.strerror or str(e), str(file)) from e

    def close(self) -> None:
        with self._naming_the_file():
            self.bag.__exit__(None, None, None)

    def _write(
        self,
        stamp: int,
        step: Any,
        odom: tuple,
        estimate: tuple,
        covariance: Any,
        winner: int,
        group: int,
    ) -> None:
        b, T = self.bag.build, self.types
        if not self.static_written:
            self.bag.write(
                "/tf_static",
                stamp,
                b["tf"]([b["transform"](stamp, "base_link", "laser", 0.0, 0.0, 0.0)]),
            )
            self.static_written = True
        self.bag.write("/scan", stamp, b["range_scan"](stamp, "laser", step.scan))
        self.bag.write("/odom", stamp, b["odometry"](stamp, "odom", "base_link", *odom))
        map_odom = _compose(estimate, _inverse(odom))
        self.bag.write(
            "/tf",
            stamp,
            b["tf"](
                [
                    b["transform"](stamp, "odom", "base_link", *odom),
                    b["transform"](stamp, "map", "odom", *map_odom),
                ]
            ),
        )
        truth = tuple(step.true_pose)
        self.bag.write("/ground_truth", stamp, b["odometry"](stamp, "map", "base_link", *truth))
        self.bag.write(
            "/gtsom_nav/pose", stamp, b["pose_with_covariance"](stamp, "map", *estimate, covariance)
        )
        self.bag.write("/gtsom_nav/winner", stamp, T[INT32](data=int(winner)))
        self.bag.write("/gtsom_nav/group", stamp, T[INT32](data=int(group)))

    def _write_map(self, stamp: int, agent: Any) -> None:
        grid = agent.mapper.occupancy_grid()
        self.bag.write("/map", stamp, self.bag.build["occupancy_grid"](stamp, "map", grid))

    def run_episode(self, agent: Any) -> Any:
        """One episode of ``agent`` (as ``agent.run_episode()`` would run it), written to the
        bag; returns its EpisodeRecord."""
        with self._naming_the_file():
            return self._run_episode(agent)

    def _run_episode(self, agent: Any) -> Any:
        base = agent.total_steps + len(agent.history)  # observation k of it: base + k

        def stamp_of(k: int) -> int:
            return START_NS + (base + k) * self.period_ns

        agent.begin_episode()
        start_labels = group_of_units(agent.gtsom)
        step = agent.world.last_step
        start = tuple(step.true_pose)
        odom = start
        pending = (stamp_of(0), step, odom, tuple(agent.mapper.pose), agent.mapper.covariance)
        first, k = True, 0
        while True:
            s = agent.step()
            if first:  # the start observation's winner: the trace's row before this step
                trace = agent.trace()
                row = len(trace["episode"]) - 2
                winner = int(trace["winner"][row])
                self._write(*pending, winner, start_labels.get(winner, -1) + 1)
                first = False
            step = agent.world.last_step
            odom = _compose(odom, tuple(step.odometry))
            labels = group_of_units(agent.gtsom)
            k += 1
            stamp = stamp_of(k)
            self._write(
                stamp,
                step,
                odom,
                tuple(s.estimated_pose),
                agent.mapper.covariance,
                s.winner,
                labels.get(int(s.winner), -1) + 1,
            )
            if s.outcome != Outcome.running:
                break
        self._write_map(stamp, agent)
        record = agent.history[-1]
        text = json.dumps(record_row(record))  # the live node's /gtsom_nav/episode message
        self.bag.write("/gtsom_nav/episode", stamp, self.types[STRING](data=text))
        return record


def recorded(episodes: Collection[int]) -> str:
    """How a list of episodes reads in a message (``1, 3, 5-9``)."""
    out, items = [], sorted(episodes)
    i = 0
    while i < len(items):
        j = i
        while j + 1 < len(items) and items[j + 1] == items[j] + 1:
            j += 1
        out.append(str(items[i]) if i == j else f"{items[i]}-{items[j]}")
        i = j + 1
    return ", ".join(out)
