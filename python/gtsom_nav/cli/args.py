"""Argument helpers of the ``gtsom-nav`` commands: number types, the options that choose a
configuration, and the config they name."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from gtsom_nav.config import Config, ConfigError

__all__ = [
    "add_config_arguments",
    "config_from_args",
    "folder_path",
    "non_negative_int",
    "positive_float",
    "positive_int",
]


def non_negative_int(text: str) -> int:
    # int() reads any script's digits ("٣" is 3) and underscores: a command line takes ASCII.
    stripped = text.strip()
    if not (stripped.isascii() and stripped.lstrip("+-").isdigit()):
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}")
    value = int(stripped)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {value}")
    return value


def positive_int(text: str) -> int:
    value = non_negative_int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text}")
    return value


def folder_path(text: str) -> Path:
    """A folder to write into: it may not exist yet, but neither it nor any parent may be a
    file."""
    path = Path(text)
    if not text:
        raise argparse.ArgumentTypeError("an empty path")
    for p in (path, *path.parents):
        if p.exists():
            if not p.is_dir():
                raise argparse.ArgumentTypeError(f"{str(p)!r} is a file, not a folder")
            break
    return path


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
    parser.add_argument("--episodes", type=positive_int, metavar="N", help="episodes (150)")
    parser.add_argument("--seed", type=non_negative_int, metavar="S", help="the run's seed (0)")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override one key, e.g. gtsom.a_T=0.85",
    )


#: The options that are shorthands of a --set key: giving both is refused (see config_from_args).
SHORTHANDS = {"maze": "run.maze", "episodes": "run.episodes", "seed": "run.seed"}


def config_from_args(args: argparse.Namespace) -> Config:
    """The config the options name: a file or preset, then --maze/--episodes/--seed, then
    --set overrides in order. Raises ConfigError naming the key.

    --maze, --episodes and --seed are shorthands of --set run.maze=, run.episodes= and
    run.seed=; giving a shorthand and a --set of the same key is refused (ConfigError naming
    both), whatever the values, rather than one silently winning."""
    if args.config and args.preset:
        raise ConfigError("give --config or --preset, not both")
    for option, key in SHORTHANDS.items():
        if getattr(args, option, None) is None:
            continue
        for assignment in args.overrides:
            written = assignment.partition("=")[0].strip()
            if written == key:
                raise ConfigError(
                    f"given twice, by --{option} and by --set {assignment}; give one of them",
                    key=key,
                )
    config = Config.load(args.config) if args.config else Config.preset(args.preset or "default")
    if args.maze is not None:
        config.set("run.maze", args.maze)
    if args.episodes is not None:
        config.set("run.episodes", args.episodes)
    if args.seed is not None:
        config.set("run.seed", args.seed)
    config.apply(args.overrides)
    return config.validate()
