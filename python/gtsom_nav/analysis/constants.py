"""The numbers and names the summaries, figures and commands share, without numpy.

Kept apart from :mod:`~gtsom_nav.analysis.stats` so that the command line can build its parser
and a run can start its episodes before numpy is imported: numpy then loads on the figure
thread, overlapped with the episodes (the cold start).
"""

from __future__ import annotations

__all__ = [
    "BOOTSTRAP_REPS",
    "BOOTSTRAP_SEED",
    "CONFIDENCE",
    "CONVERSIONS",
    "CURVE_PERIOD",
    "EVAL_AVERAGE_LAST",
    "NETWORKS",
    "REPLAY_CLIP",
    "REPLAY_MAPPERS",
    "REPLAY_SECTORS",
    "STREAMS",
    "SUCCESS_WINDOW",
]

#: Episodes at the end of a run over which success is measured (summary.json, sweeps, report).
SUCCESS_WINDOW = 50
#: The moving average of the learning curves, in episodes (the paper's figure 3).
CURVE_PERIOD = 12
#: Evaluations at the end of a run averaged by the greedy_success_last_N values.
EVAL_AVERAGE_LAST = 3
#: Bootstrap resamples, confidence level and the generator's seed of every interval.
BOOTSTRAP_REPS = 2000
CONFIDENCE = 0.95
BOOTSTRAP_SEED = 0

#: The streams of ``gtsom-nav demo --stream`` and the scenarios each runs
#: (:mod:`~gtsom_nav.analysis.streams` builds them).
STREAMS: dict[str, tuple[str, ...]] = {
    "dwell": ("dwell",),
    "settle": ("settle",),
    "forget": ("forget_drop", "forget_swap"),
    "switch": ("switch",),
    "blobs": ("blobs",),
    "moons": ("moons",),
}

#: The networks ``gtsom-nav demo`` runs the streams with, and what each is.
NETWORKS: dict[str, str] = {
    "default": "GtsomParams(): the library's reading",
    "paper": "GtsomParams.paper(): the paper's literal reading",
}

#: The mapper modes ``gtsom-nav replay`` runs (the ones that need nothing but scans and odometry).
REPLAY_MAPPERS = ("scan_to_map", "icp_slam", "odometry")
#: The replay's GTSOM input defaults: sectors, and the clipping distance in metres (the
#: simulator's range).
REPLAY_SECTORS = 16
REPLAY_CLIP = 4.0

#: The conversions of ``gtsom-nav convert`` (:mod:`~gtsom_nav.io.convert`), as its help lists
#: them.
CONVERSIONS = (
    "FILE.rawlog -> DIR (a ROS 2 bag: /scan, /odom, /tf, /tf_static)",
    "a ROS 1 or ROS 2 bag (FILE.bag, FILE.mcap, FILE.db3, a bag folder) -> DIR (a ROS 2 bag)",
    "FILE.simplemap[.gz] -> MAP.yaml (+ MAP.pgm: a ROS map_server map)",
)
