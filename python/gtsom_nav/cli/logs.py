"""The log commands of ``gtsom-nav``: ``replay`` (a recorded laser log through the mapper and
the GTSOM) and ``convert`` (rawlogs, bags and simplemaps between MRPT's and ROS's formats)."""

from __future__ import annotations

import argparse
import datetime as _dt
import sys
import time
from pathlib import Path
from typing import IO, Any

from gtsom_nav.analysis.constants import CONVERSIONS
from gtsom_nav.analysis.constants import REPLAY_CLIP as CLIP
from gtsom_nav.analysis.constants import REPLAY_MAPPERS as MAPPERS
from gtsom_nav.analysis.constants import REPLAY_SECTORS as SECTORS
from gtsom_nav.cli.args import folder_path, non_negative_int, positive_float, positive_int
from gtsom_nav.io.progress import Progress, plural

__all__ = ["ScanProgress", "add_log_parsers", "cmd_convert", "cmd_replay"]


def _bag_options(parser: argparse.ArgumentParser) -> None:
    bag = parser.add_argument_group("ROS bags (docs/design.md, reading bags)")
    bag.add_argument(
        "--scan-topic", metavar="TOPIC", help="the LaserScan topic (default: the only one)"
    )
    bag.add_argument(
        "--odom-topic",
        metavar="TOPIC",
        help="the Odometry topic (default: the only one; none: /tf odom -> base_link)",
    )
    bag.add_argument(
        "--max-odom-gap",
        type=positive_float,
        metavar="S",
        help="longest odometry gap a scan may fall in, seconds (0.5)",
    )
    bag.add_argument(
        "--skip-gaps",
        action="store_true",
        help="drop the scans without odometry around them instead of failing",
    )


def bag_options(args: argparse.Namespace, src: Any) -> dict[str, Any]:
    """The read_bag options the command line gave (none for a rawlog)."""
    from gtsom_nav.io.logs import log_kind
    from gtsom_nav.io.ros_bag import MAX_ODOM_GAP

    given = {
        "--scan-topic": args.scan_topic is not None,
        "--odom-topic": args.odom_topic is not None,
        "--max-odom-gap": args.max_odom_gap is not None,
        "--skip-gaps": args.skip_gaps,
    }
    if log_kind(src) != "bag":
        if any(given.values()):
            options = ", ".join(k for k, v in given.items() if v)
            raise ValueError(f"{options}: options of ROS bags; {src} is not one")
        return {}
    return {
        "scan_topic": args.scan_topic,
        "odom_topic": args.odom_topic,
        "max_odom_gap": MAX_ODOM_GAP if args.max_odom_gap is None else args.max_odom_gap,
        "skip_gaps": args.skip_gaps,
    }


def add_log_parsers(sub: Any) -> None:
    """Add ``replay`` and ``convert`` to the command's subparsers."""
    replay = sub.add_parser(
        "replay",
        help="a recorded laser log (MRPT rawlog, ROS bag) through the mapper and the GTSOM",
        description="Run the grid mapper and the GTSOM over every scan of LOG and write into "
        "a run folder: map.yaml + map.pgm (a ROS map), trajectory.tum (TUM: timestamp x y z "
        "qx qy qz qw), situations.csv (per scan: time, pose, GTSOM winner and group), "
        "replay.json, map.png and groups.png (the paper's figure 4 on the log). The GTSOM "
        "sees the scan reduced to --sectors equal angular sectors, each its shortest valid "
        "range clipped at --clip metres and scaled to [0, 1] (no return: 1).",
    )
    replay.add_argument(
        "log",
        metavar="LOG",
        help="FILE.rawlog, FILE.bag, FILE.mcap, FILE.db3 or a ROS 2 bag folder",
    )
    replay.add_argument(
        "--mapper",
        choices=MAPPERS,
        default="scan_to_map",
        help="scan_to_map (default), icp_slam, or odometry alone",
    )
    replay.add_argument(
        "--out",
        type=folder_path,
        metavar="DIR",
        help="the run folder (default runs/replay-<date-time>/)",
    )
    replay.add_argument(
        "--sectors",
        type=positive_int,
        default=SECTORS,
        metavar="N",
        help=f"GTSOM input: angular sectors of the scan ({SECTORS})",
    )
    replay.add_argument(
        "--clip",
        type=positive_float,
        default=CLIP,
        metavar="M",
        help=f"GTSOM input: ranges clipped at M metres, scaled by it ({CLIP:g})",
    )
    replay.add_argument("--seed", type=non_negative_int, default=0, help="the mapper's seed (0)")
    replay.add_argument(
        "--preset",
        metavar="NAME",
        help="the config preset whose [gtsom] section is the network (default)",
    )
    replay.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a gtsom.* or mapper.* key, e.g. gtsom.tau=0.1 (a short log needs "
        "faster habituation to grow the network) or mapper.resolution=0.1",
    )
    replay.add_argument("--no-figures", action="store_true", help="no map.png, groups.png")
    replay.add_argument("--quiet", action="store_true", help="no progress bar")
    _bag_options(replay)
    replay.set_defaults(func=cmd_replay)

    convert = sub.add_parser(
        "convert",
        help="rawlog -> ROS 2 bag, bag -> ROS 2 bag, simplemap -> ROS map",
        description="Convert IN into OUT, the formats chosen by the names: "
        + "; ".join(CONVERSIONS)
        + ". Logs are converted exactly (reading OUT gives what reading IN gives). An "
        "existing OUT is refused without --force.",
    )
    convert.add_argument("src", metavar="IN")
    convert.add_argument("out", metavar="OUT")
    convert.add_argument("--force", action="store_true", help="replace an existing OUT")
    convert.add_argument(
        "--storage",
        choices=["mcap", "sqlite3"],
        default="mcap",
        help="the ROS 2 bag's storage (mcap)",
    )
    convert.add_argument(
        "--resolution",
        type=positive_float,
        default=0.05,
        metavar="M",
        help="a simplemap's grid cell, metres (0.05)",
    )
    _bag_options(convert)
    convert.set_defaults(func=cmd_convert)


class ScanProgress:
    """Scans replayed: one line redrawn on a terminal, a plain line per tenth elsewhere."""

    def __init__(self, stream: IO[str] | None = None, width: int = 30):
        self.stream, self.width = stream, width
        self.bar: Progress | None = None

    def __call__(self, done: int, total: int) -> None:
        if self.bar is None:
            self.bar = Progress("scan", total, stream=self.stream, width=self.width)
        self.bar.update(done)


def cmd_replay(args: argparse.Namespace) -> int:
    from gtsom_nav.config import Config
    from gtsom_nav.experiments.replay import replay
    from gtsom_nav.io.logs import open_log

    keys = [o.partition("=")[0].strip() for o in args.overrides]
    foreign = [k for k in keys if k.split(".")[0] not in ("gtsom", "mapper")]
    if foreign:
        raise ValueError(f"--set {foreign[0]}: replay takes gtsom.* and mapper.* keys only")
    config = Config.preset(args.preset or "default").apply(args.overrides)
    mapper_overrides = {
        k.split(".", 1)[1]: getattr(config.mapper, k.split(".", 1)[1])
        for k in keys
        if k.startswith("mapper.")
    }
    log = open_log(args.log, **bag_options(args, args.log))
    for note in log.notes:
        print(f"gtsom-nav replay: note: {note}", file=sys.stderr)
    out = args.out or Path("runs") / f"replay-{_dt.datetime.now():%Y%m%d-%H%M%S}"
    quiet = args.quiet
    started = time.perf_counter()
    result = replay(
        log,
        out,
        mapper=args.mapper,
        sectors=args.sectors,
        clip=args.clip,
        gtsom_params=config.gtsom,
        mapper_overrides=mapper_overrides,
        seed=args.seed,
        figures=not args.no_figures,
        progress=None if quiet else ScanProgress(),
    )
    wall = time.perf_counter() - started
    net = result.gtsom
    print(
        f"{result.out_dir}: {len(log)} scans of {log.n_rays} rays, mapper {args.mapper}; "
        f"{plural(net.n_units, 'unit')}, {plural(len(net.groups()), 'group')}; {wall:.2f} s "
        f"({1e3 * wall / len(log):.2f} ms per scan)"
    )
    print(
        "wrote map.yaml, map.pgm, trajectory.tum, situations.csv, replay.json"
        + ("" if args.no_figures else ", map.png, groups.png")
    )
    return 0


def cmd_convert(args: argparse.Namespace) -> int:
    from gtsom_nav.io.convert import convert

    what = convert(
        args.src,
        args.out,
        force=args.force,
        storage=args.storage,
        resolution=args.resolution,
        **bag_options(args, args.src),
    )
    print(f"wrote {what}")
    return 0
