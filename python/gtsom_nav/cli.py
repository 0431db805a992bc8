"""The `gtsom-nav` command line.

gtsom-nav run       the paper's experiment (or any config) into a run folder
gtsom-nav render    an animated GIF of one episode
gtsom-nav sweep     many runs: mazes x grid values x seeds, on local cores or Ray
gtsom-nav baseline  a baseline on the same task (dqn: stable-baselines3 DQN)
gtsom-nav mazes     the built-in mazes
gtsom-nav demo      a GTSOM demo on a sensor-like stream
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import sys
from pathlib import Path

from gtsom_nav.config import Config, ConfigError


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {value}")
    return value


def _positive_int(text: str) -> int:
    value = _non_negative_int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def add_config_arguments(parser: argparse.ArgumentParser) -> None:
    """The options that choose a configuration (shared by run, render and sweep)."""
    parser.add_argument("--config", metavar="FILE", help="a TOML config file")
    parser.add_argument(
        "--preset",
        metavar="NAME",
        help=f"a named preset ({', '.join(Config.presets())}); default: default",
    )
    parser.add_argument(
        "--maze",
        metavar="NAME|PATH",
        help="a built-in maze (gtsom-nav mazes), an ASCII file or a ROS map YAML",
    )
    parser.add_argument("--episodes", type=_positive_int, metavar="N", help="episodes (150)")
    parser.add_argument("--seed", type=_non_negative_int, metavar="S", help="the run's seed (0)")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override one key, e.g. gtsom.a_T=0.85",
    )


def config_from_args(args: argparse.Namespace) -> Config:
    """The config the options name: a file or preset, then --maze/--episodes/--seed, then
    --set overrides in order. Raises ConfigError naming the key."""
    if args.config and args.preset:
        raise ConfigError("give --config or --preset, not both")
    config = Config.load(args.config) if args.config else Config.preset(args.preset or "default")
    if args.maze is not None:
        config.set("run.maze", args.maze)
    if args.episodes is not None:
        config.set("run.episodes", args.episodes)
    if args.seed is not None:
        config.set("run.seed", args.seed)
    config.apply(args.overrides)
    return config.validate()


class ProgressBar:
    """One line on stderr: episodes done, running reward (12-episode mean), success rate."""

    def __init__(self, stream=sys.stderr, width: int = 30):
        self.stream = stream
        self.width = width
        self.rewards: list[float] = []
        self.goals: list[bool] = []

    def __call__(self, done: int, total: int, row: dict) -> None:
        self.rewards.append(float(row["total_reward"]))
        self.goals.append(row["outcome"] == "goal")
        fill = round(self.width * done / total)
        recent = self.rewards[-12:]
        last = self.goals[-50:]
        self.stream.write(
            f"\r[{'#' * fill}{'.' * (self.width - fill)}] {done}/{total}  "
            f"reward {row['total_reward']:7.1f} (avg12 {sum(recent) / len(recent):7.1f})  "
            f"success(last {len(last)}) {sum(last) / len(last):4.0%}"
        )
        if done == total:
            self.stream.write("\n")
        self.stream.flush()


def _cmd_run(args: argparse.Namespace) -> int:
    from gtsom_nav.experiment import run_experiment

    progress = None if args.quiet else ProgressBar()
    if args.resume:
        result = run_experiment(Config(), args.resume, resume=True, progress=progress)
    else:
        config = config_from_args(args)
        out = args.out or str(Path("runs") / _dt.datetime.now().strftime("%Y%m%d-%H%M%S"))
        result = run_experiment(config, out, maze=config.run.maze, progress=progress)
    s = result.summary
    first = s["first_goal_episode"]
    print(
        f"{result.out_dir}: {s['episodes']} episodes on {s['maze']} (seed {s['seed']}); "
        f"first goal at episode {first if first is not None else 'never'}; "
        f"success over the last 50: {s['success_rate_last_50']:.0%}; "
        f"{s['final_units']} units, {s['final_groups']} groups, {s['final_states']} states; "
        f"{s['wall_time_s']:.2f} s ({s['steps_per_second']:.0f} steps/s)"
    )
    print(f"figures: {result.out_dir / 'reward.png'}, groups.png, map.png")
    return 0


def _cmd_mazes(_: argparse.Namespace) -> int:
    from gtsom_nav._core import Maze

    for name in Maze.builtin_names():
        maze = Maze.builtin(name)
        b = maze.bounds
        print(
            f"{name:<12} {b.max_x - b.min_x:4.1f} x {b.max_y - b.min_y:4.1f} m, "
            f"{len(maze.walls):3d} walls, {len(maze.starts)} start(s), "
            f"goal at ({maze.goal.x:.2f}, {maze.goal.y:.2f})"
        )
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from gtsom_nav.animate import render_episode

    path = render_episode(args, out=args.out)
    print(f"wrote {path}")
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from gtsom_nav.demo import main as demo_main

    demo_main(steps=args.steps, seed=args.seed)
    return 0


def _cmd_baseline(args: argparse.Namespace) -> int:
    from gtsom_nav.baselines import run_dqn, run_dqn_seeds, seed_table, steps_of_run
    from gtsom_nav.sweep import parse_seeds

    if (args.steps is None) == (args.steps_from is None):
        raise ValueError("give --steps N or --steps-from RUN_DIR (one of them)")
    steps = args.steps if args.steps is not None else steps_of_run(args.steps_from)
    config = config_from_args(
        argparse.Namespace(**{**vars(args), "maze": args.maze, "episodes": None, "seed": None})
    )
    common = {
        "config": config,
        "observation": args.observation,
        "pose_source": args.pose_source,
        "eval_every": args.eval_every,
        "eval_every_steps": args.eval_every_steps,
        "eval_episodes_per_start": args.eval_episodes_per_start,
    }
    out = args.out or str(Path("runs") / f"dqn-{_dt.datetime.now():%Y%m%d-%H%M%S}")
    if args.seeds is None:
        summaries = [run_dqn(args.maze, args.seed, steps, out, **common)]
    else:
        summaries = run_dqn_seeds(
            args.maze, parse_seeds(args.seeds), steps, out, workers=args.workers, **common
        )
    for s in summaries:
        first = s["first_goal_episode"]
        print(
            f"dqn {s['maze']} seed {s['seed']}: {s['steps']} steps, {s['episodes']} episodes; "
            f"first goal {first if first is not None else 'never'}; success over the last 50: "
            f"{s.get('success_rate_last_50', float('nan')):.0%}; greedy success (final): "
            f"{s['greedy_success_final']:.0%}; {s['wall_time_s']:.1f} s"
        )
    if len(summaries) > 1:
        print(json.dumps(seed_table(summaries), indent=2))
    print(f"run folders under {out}")
    return 0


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
    run.add_argument("--resume", metavar="DIR", help="continue the run in DIR from its checkpoint")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.set_defaults(func=_cmd_run)

    render = sub.add_parser("render", help="an animated GIF of one episode")
    add_config_arguments(render)
    render.add_argument(
        "--run",
        metavar="DIR",
        help="animate the next episode of the run in DIR (from its checkpoint)",
    )
    render.add_argument("--out", metavar="FILE", default="episode.gif", help="the GIF to write")
    render.add_argument("--fps", type=_positive_int, default=8, help="frames per second (8)")
    render.set_defaults(func=_cmd_render)

    from gtsom_nav.sweep import add_sweep_parser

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
    baseline.add_argument("--seed", type=_non_negative_int, default=0, help="the seed (0)")
    baseline.add_argument(
        "--seeds",
        metavar="SEEDS",
        help="several seeds (0-4, 0,3,7): one run folder each under --out",
    )
    baseline.add_argument(
        "--workers",
        type=_positive_int,
        default=1,
        help="runs at once with --seeds (1; each uses one torch thread)",
    )
    baseline.add_argument("--steps", type=_positive_int, metavar="N", help="environment steps")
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
        type=_non_negative_int,
        default=10,
        metavar="E",
        help="training episodes between greedy evaluations (10; 0: final only)",
    )
    baseline.add_argument(
        "--eval-every-steps",
        type=_non_negative_int,
        default=0,
        metavar="S",
        help="evaluate every S steps instead (at the next episode end)",
    )
    baseline.add_argument(
        "--eval-episodes-per-start",
        type=_positive_int,
        default=1,
        metavar="K",
        help="greedy episodes per start pose (1)",
    )
    baseline.add_argument("--out", metavar="DIR", help="run folder (default runs/dqn-<date-time>/)")
    baseline.set_defaults(func=_cmd_baseline)

    mazes = sub.add_parser("mazes", help="the built-in mazes, a line each")
    mazes.set_defaults(func=_cmd_mazes)

    demo = sub.add_parser("demo", help="a GTSOM demo on a sensor-like stream")
    demo.add_argument("--steps", type=_non_negative_int, default=20000)
    demo.add_argument("--seed", type=_non_negative_int, default=0)
    demo.set_defaults(func=_cmd_demo)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (
        ConfigError,
        ValueError,
        FileNotFoundError,
        FileExistsError,
        RuntimeError,
        ImportError,
    ) as e:
        print(f"gtsom-nav {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            f"\ngtsom-nav {args.command}: interrupted; the run folder holds the last "
            "checkpoint (resume with --resume DIR)",
            file=sys.stderr,
        )
        return 130


if __name__ == "__main__":
    sys.exit(main())
