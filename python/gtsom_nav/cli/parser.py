"""The parser of ``gtsom-nav``: every subcommand, its options, and the function it runs."""

from __future__ import annotations

import argparse
from typing import Any

from gtsom_nav.analysis.constants import NETWORKS, STREAMS
from gtsom_nav.cli import commands
from gtsom_nav.cli.args import (
    add_config_arguments,
    folder_path,
    non_negative_int,
    positive_float,
    positive_int,
)
from gtsom_nav.cli.logs import add_log_parsers
from gtsom_nav.cli.ros import add_ros_parsers
from gtsom_nav.experiments.backends import BACKENDS
from gtsom_nav.experiments.plan import DEFAULT_SEEDS

__all__ = ["add_demo_parser", "add_sweep_parser", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gtsom-nav",
        description="Robot navigation with a growing temporal self-organizing map (GTSOM).",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser(
        "run",
        help="the paper's experiment (cross maze, 150 episodes)",
        description="Run episodes into a run folder: episodes.csv, config.toml, "
        "summary.json, reward.png, groups.png, map.png and a checkpoint.",
    )
    add_config_arguments(run)
    run.add_argument("--out", metavar="DIR", help="run folder (default runs/<date-time>/)")
    run.add_argument(
        "--resume",
        metavar="DIR",
        help="continue the run in DIR from its checkpoint (with --episodes N: extend it to N "
        "episodes, or end it sooner; other config options are refused)",
    )
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument(
        "--record",
        metavar="EPISODES",
        help="write these episodes (1,5,100-110) into a ROS 2 bag (MCAP), record/ in the run "
        "folder: /scan, /odom, /tf, /tf_static, /ground_truth, /gtsom_nav/pose, /gtsom_nav/winner, "
        "/gtsom_nav/group, /map and /gtsom_nav/episode at each one's end (the [ros] extra)",
    )
    run.set_defaults(func=commands.cmd_run)

    render = sub.add_parser(
        "render",
        help="an animated GIF of one episode",
        description="Draw one greedy-or-learning episode as an animated GIF: the next episode "
        "of a run folder (--run DIR, from its checkpoint), or of an agent built from the config "
        "options after --episodes N of training (0: an untrained agent).",
    )
    add_config_arguments(render)
    render.add_argument(
        "--run",
        metavar="DIR",
        help="animate the next episode of the run in DIR (from its checkpoint)",
    )
    render.add_argument("--out", metavar="FILE", default="episode.gif", help="the GIF to write")
    render.add_argument("--fps", type=positive_int, default=8, help="frames per second (8)")
    render.set_defaults(func=commands.cmd_render)

    add_sweep_parser(sub)

    baseline = sub.add_parser(
        "baseline",
        help="a baseline on the same task (dqn: stable-baselines3 DQN, the [baselines] extra)",
        description="Train a baseline on the Gymnasium environment gtsom_nav/Maze-v0 into a "
        "run folder with the GTSOM run's files (episodes.csv, evaluation.csv, summary.json); "
        "see docs/baselines.md.",
    )
    baseline.add_argument("method", choices=["dqn"], help="the baseline")
    baseline.add_argument("--config", metavar="FILE", help="a TOML config ([world], [mapper])")
    baseline.add_argument("--preset", metavar="NAME", help="a named preset (default: default)")
    baseline.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override one config key",
    )
    baseline.add_argument("--maze", default="cross", metavar="NAME|PATH", help="maze (cross)")
    baseline.add_argument("--seed", type=non_negative_int, default=0, help="the seed (0)")
    baseline.add_argument(
        "--seeds",
        metavar="SEEDS",
        help="several seeds (0-4, 0,3,7): one run folder each under --out",
    )
    baseline.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        help="runs at once with --seeds (1; each uses one torch thread)",
    )
    baseline.add_argument("--steps", type=positive_int, metavar="N", help="environment steps")
    baseline.add_argument(
        "--steps-from",
        metavar="RUN_DIR",
        help="as many steps as the run in RUN_DIR took (its episodes.csv)",
    )
    baseline.add_argument(
        "--observation",
        choices=["ranges", "ranges_pose"],
        default="ranges_pose",
        help="what DQN sees (ranges_pose)",
    )
    baseline.add_argument(
        "--pose-source",
        choices=["mapper", "ground_truth"],
        default="mapper",
        help="where ranges_pose takes the pose from (mapper)",
    )
    baseline.add_argument(
        "--eval-every",
        type=non_negative_int,
        default=10,
        metavar="E",
        help="training episodes between greedy evaluations (10; 0: final only)",
    )
    baseline.add_argument(
        "--eval-every-steps",
        type=non_negative_int,
        default=0,
        metavar="S",
        help="evaluate every S steps instead (at the next episode end)",
    )
    baseline.add_argument(
        "--eval-episodes-per-start",
        type=positive_int,
        default=1,
        metavar="K",
        help="greedy episodes per start pose (1)",
    )
    baseline.add_argument("--out", metavar="DIR", help="run folder (default runs/dqn-<date-time>/)")
    baseline.set_defaults(func=commands.cmd_baseline)

    mazes = sub.add_parser(
        "mazes",
        help="the built-in mazes, a line each",
        description="List the built-in mazes, a line each: name, size, walls, starts and goal. "
        "Any listed name works as --maze NAME, gtsom_nav.load_maze(NAME) and "
        "gtsom_nav.Maze.builtin(NAME).",
    )
    mazes.set_defaults(func=commands.cmd_mazes)

    add_demo_parser(sub)
    add_log_parsers(sub)
    add_ros_parsers(sub)
    return parser


def add_demo_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Add ``gtsom-nav demo`` to the command's subparsers; returns its parser."""
    parser = subparsers.add_parser(
        "demo",
        help="the GTSOM's behaviour on its test streams, as figures and CSV files",
        description="Run the streams the GTSOM is judged on (inputs in [0, 1]^16), each "
        "through a fresh network, and write into --out a CSV of the recorded series (step, "
        "units, quantization error on fresh samples, groups, units per true cluster) and a "
        "figure per stream, and overview.png; print the values at the end of each phase. "
        "--stream corridor: the older demo on simulated range readings (prints only).",
    )
    parser.add_argument(
        "--stream",
        choices=[*STREAMS, "all", "corridor"],
        default="all",
        help="dwell: 5 prototypes, 50 steps on each visit (30k steps); settle: dwell "
        "continued (230k); forget: 5 prototypes then 4 (230k), and a set A then a disjoint "
        "set B (150k); switch: 5 prototypes, a switch every step (500k); blobs: 5 Gaussian "
        "blobs (40k); moons: two half-moons (40k); all: every one of these (default); "
        "corridor: the corridor demo",
    )
    parser.add_argument(
        "--network",
        choices=list(NETWORKS),
        default="default",
        help="default: GtsomParams() (the library's reading); paper: GtsomParams.paper() "
        "(the literal reading)",
    )
    parser.add_argument("--seed", type=non_negative_int, default=0, help="the seed (0)")
    length = parser.add_mutually_exclusive_group()
    length.add_argument(
        "--scale",
        type=positive_float,
        metavar="F",
        help="every phase of every stream F times its judged length (1)",
    )
    length.add_argument(
        "--steps",
        type=positive_int,
        metavar="N",
        help="each stream N steps long, its phases in proportion (corridor: 20000)",
    )
    parser.add_argument(
        "--out",
        type=folder_path,
        metavar="DIR",
        help="the folder for the CSV files and figures (default runs/demo-<date-time>/)",
    )
    parser.set_defaults(func=commands.cmd_demo)
    return parser


def add_sweep_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Add ``gtsom-nav sweep`` to the command's subparsers; returns its parser."""
    # "resolve": --maze (many here) and --seed (an alias of --seeds) replace run's options.
    parser = subparsers.add_parser(
        "sweep",
        help="many runs: mazes x grid values x seeds, on local cores or a Ray cluster",
        description="Every combination of mazes x --grid values x seeds is one run folder "
        "(runs/<settings>__seed=NNN/) in the sweep folder, which gets sweep.csv, "
        "sweep_summary.json/.csv and figures (learning_curves.png, first_goal.png, "
        "final_performance.png). Run the same command again to continue an interrupted sweep: "
        "complete runs are skipped, half-done ones resume from their checkpoint.",
        conflict_handler="resolve",
    )
    add_config_arguments(parser)
    parser.add_argument(
        "--maze",
        dest="mazes",
        action="extend",
        nargs="+",
        metavar="NAME|PATH",
        help="one or more mazes (default: the config's run.maze)",
    )
    parser.add_argument(
        "--seeds",
        "--seed",
        dest="seeds",
        default=DEFAULT_SEEDS,
        metavar="SEEDS",
        help=f"ranges and lists: 0-19, 0,3,7, 0-4,10 (default {DEFAULT_SEEDS})",
    )
    parser.add_argument(
        "--grid",
        action="append",
        default=[],
        metavar="KEY=V1,V2",
        help="a key and its values to sweep, e.g. gtsom.a_T=0.8,0.85; repeat for a product",
    )
    parser.add_argument(
        "--backend",
        choices=list(BACKENDS),
        default="local",
        help="local: a process pool on this machine (default); "
        "ray: Ray tasks (pip install 'gtsom-nav[ray]')",
    )
    parser.add_argument(
        "--address",
        metavar="ADDR",
        help="a Ray cluster to join (auto, HOST:6379); default: a local Ray instance",
    )
    parser.add_argument(
        "--workers",
        type=positive_int,
        metavar="N",
        help="runs at once (default: every core; Ray: the cluster's CPUs)",
    )
    parser.add_argument(
        "--out",
        metavar="DIR",
        help="the sweep folder (default sweeps/<date-time>/); give an existing one to continue it",
    )
    parser.add_argument(
        "--run-figures",
        action="store_true",
        help="also draw each run's reward.png, groups.png, map.png",
    )
    parser.add_argument(
        "--checkpoint-every",
        type=positive_int,
        default=1,
        metavar="N",
        help="episodes between a run's checkpoints (1: a kill loses at most one episode; "
        "more: less disk traffic)",
    )
    parser.add_argument("--no-figures", action="store_true", help="no sweep figures")
    parser.add_argument("--quiet", action="store_true", help="no line per run")
    parser.set_defaults(func=commands.cmd_sweep)
    return parser
