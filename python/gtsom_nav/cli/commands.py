"""The commands of ``gtsom-nav``: one function per subcommand, taking the parsed options
(:mod:`gtsom_nav.cli.parser` builds the parser) and returning the exit status.

gtsom-nav run       the paper's experiment (or any config) into a run folder
gtsom-nav render    an animated GIF of one episode
gtsom-nav sweep     many runs: mazes x grid values x seeds, on local cores or Ray
gtsom-nav baseline  a baseline on the same task (dqn: stable-baselines3 DQN)
gtsom-nav mazes     the built-in mazes
gtsom-nav demo      the GTSOM on its test streams: figures, CSV files, a table
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import math
import sys
from pathlib import Path
from typing import IO, Any

from gtsom_nav.analysis.constants import CURVE_PERIOD, NETWORKS, SUCCESS_WINDOW
from gtsom_nav.cli.args import config_from_args
from gtsom_nav.config import Config
from gtsom_nav.experiments.backends import RunOutcome
from gtsom_nav.experiments.plan import PlannedRun, SweepError, parse_grid, parse_seeds
from gtsom_nav.experiments.run import load_agent, new_agent, run_experiment
from gtsom_nav.io.mazes import builtin_names, load_maze
from gtsom_nav.io.progress import Progress, plural

__all__ = [
    "ProgressBar",
    "cmd_baseline",
    "cmd_demo",
    "cmd_mazes",
    "cmd_render",
    "cmd_run",
    "cmd_sweep",
]


class ProgressBar:
    """Episodes done, running reward (CURVE_PERIOD-episode mean), success rate over the last
    SUCCESS_WINDOW episodes: one line redrawn on a terminal, a plain line per tenth of the run
    elsewhere (:class:`~gtsom_nav.io.progress.Progress`)."""

    def __init__(self, stream: IO[str] | None = None, width: int = 30):
        self.stream = stream
        self.width = width
        self.rewards: list[float] = []
        self.goals: list[bool] = []
        self.bar: Progress | None = None

    def __call__(self, done: int, total: int, row: dict[str, Any]) -> None:
        if self.bar is None:
            self.bar = Progress("episode", total, stream=self.stream, width=self.width)
        self.rewards.append(float(row["total_reward"]))
        self.goals.append(row["outcome"] == "goal")
        recent = self.rewards[-CURVE_PERIOD:]
        last = self.goals[-SUCCESS_WINDOW:]
        self.bar.update(
            done,
            f"reward {row['total_reward']:7.1f} "
            f"(avg{CURVE_PERIOD} {sum(recent) / len(recent):7.1f})  "
            f"success(last {len(last)}) {sum(last) / len(last):4.0%}",
        )


def run_line(out_dir: Any, s: dict[str, Any]) -> str:
    """The line ``gtsom-nav run`` ends with, from the run's summary."""
    first = s["first_goal_episode"]
    goal = f"first goal at episode {first}" if first is not None else "the goal never reached"
    window = min(SUCCESS_WINDOW, int(s["episodes"]))
    return (
        f"{out_dir}: {plural(s['episodes'], 'episode')} on {s['maze']} (seed {s['seed']}); "
        f"{goal}; success over the last {plural(window, 'episode')}: "
        f"{s[f'success_rate_last_{SUCCESS_WINDOW}']:.0%}; "
        f"{plural(s['final_units'], 'unit')}, {plural(s['final_groups'], 'group')}, "
        f"{plural(s['final_states'], 'state')}; "
        f"{s['wall_time_s']:.2f} s ({s['steps_per_second']:.0f} steps/s)"
    )


def cmd_run(args: argparse.Namespace) -> int:
    progress = None if args.quiet else ProgressBar()
    if args.resume:
        refused = [
            option
            for option, given in (
                ("--config", args.config),
                ("--preset", args.preset),
                ("--maze", args.maze),
                ("--seed", args.seed),
                ("--set", args.overrides),
                ("--out", args.out),
            )
            if given is not None and given != []
        ]
        if args.record is not None:
            raise ValueError("--record: not with --resume (record the episodes in a new run)")
        if refused:
            raise ValueError(
                f"{refused[0]}: not with --resume: a resumed run keeps the config.toml it was "
                "started with (only --episodes may change, to extend the run or end it sooner);"
                " start a new run with --out for another configuration"
            )
        result = run_experiment(
            Config(), args.resume, resume=True, progress=progress, episodes=args.episodes
        )
    else:
        config = config_from_args(args)
        record: list[int] = []
        if args.record is not None:
            from gtsom_nav.experiments.record import parse_episodes, recorded
            from gtsom_nav.io.ros_msgs import rosbags_modules

            record = parse_episodes(args.record, config.run.episodes)
            rosbags_modules()  # the extra missing: say so before any episode runs
        out = args.out or str(Path("runs") / _dt.datetime.now().strftime("%Y%m%d-%H%M%S"))
        result = run_experiment(config, out, maze=config.run.maze, progress=progress, record=record)
        if record:
            args.recorded = f"recorded episodes {recorded(record)}: {result.out_dir / 'record'}"
    print(run_line(result.out_dir, result.summary))
    print(f"figures: {result.out_dir / 'reward.png'}, groups.png, map.png")
    if getattr(args, "recorded", None):
        print(args.recorded)
    return 0


def cmd_mazes(_: argparse.Namespace) -> int:
    for name in builtin_names():
        maze = load_maze(name)
        b = maze.bounds
        print(
            f"{name:<12} {b.max_x - b.min_x:4.1f} x {b.max_y - b.min_y:4.1f} m, "
            f"{len(maze.walls):3d} walls, {len(maze.starts)} start(s), "
            f"goal at ({maze.goal.x:.2f}, {maze.goal.y:.2f})"
        )
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    """The next episode of ``--run DIR`` (from its checkpoint), or the first episode after
    ``--episodes`` episodes of training with the config the options give (0 trains
    nothing), as a GIF."""
    from gtsom_nav.plots.animate import render_episode

    if args.run:
        agent = load_agent(args.run)
    else:
        agent = new_agent(config_from_args(args))
        if args.episodes:
            training = Progress("training episode", args.episodes)
            for done in range(1, args.episodes + 1):
                agent.run(1)
                training.update(done)
    frames = Progress("frame", 1)

    def drawn(done: int, total: int) -> None:
        frames.total = total
        frames.update(done)

    path = render_episode(agent, args.out, fps=args.fps, progress=drawn)
    print(f"wrote {path}")
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    """``gtsom-nav demo``: the test streams into a folder, and a table of what the networks
    learnt; ``--stream corridor``: the corridor demo (prints only)."""
    from gtsom_nav.experiments.demo import main as corridor_demo
    from gtsom_nav.experiments.demo import network_params, run_streams, summary_table

    if args.stream == "corridor":
        if args.out is not None:
            raise ValueError("--out: the corridor demo writes no files")
        if args.scale is not None:
            raise ValueError("--scale: not for the corridor demo (give --steps)")
        steps = args.steps if args.steps is not None else 20000
        corridor_demo(steps=steps, seed=args.seed, params=network_params(args.network))
        return 0
    out = args.out or Path("runs") / f"demo-{_dt.datetime.now():%Y%m%d-%H%M%S}"
    result = run_streams(
        args.stream,
        out_dir=out,
        network=args.network,
        seed=args.seed,
        scale=1.0 if args.scale is None else args.scale,
        steps=args.steps,
    )
    length = f"{args.steps} steps per stream" if args.steps else f"scale {args.scale or 1:g}"
    print(f"GTSOM demo: {NETWORKS[args.network]}; seed {args.seed}, {length}")
    print(summary_table(result))
    names = ", ".join(p.name for p in result.files)
    print(f"{result.out_dir}: {names} ({result.wall_time_s:.1f} s)")
    return 0


def cmd_baseline(args: argparse.Namespace) -> int:
    from gtsom_nav.experiments.baselines import run_dqn, run_dqn_seeds, seed_table, steps_of_run

    if (args.steps is None) == (args.steps_from is None):
        raise ValueError("give --steps N or --steps-from RUN_DIR (one of them)")
    steps = args.steps if args.steps is not None else steps_of_run(args.steps_from)
    # The maze and seed are run_dqn's own arguments; the config gives [world] and [mapper].
    config = config_from_args(
        argparse.Namespace(**{**vars(args), "maze": None, "episodes": None, "seed": None})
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
    bars = [Progress("dqn step", steps)]

    def stepped(done: int, _total: int) -> None:
        if done < bars[-1].done:  # the next seed's run began: a fresh bar
            bars.append(Progress("dqn step", steps))
        bars[-1].update(done)

    if args.seeds is None:
        summaries = [run_dqn(args.maze, args.seed, steps, out, progress=stepped, **common)]
    else:
        seeds = parse_seeds(args.seeds)

        def finished(done: int, total: int, s: dict[str, Any]) -> None:
            print(
                f"[{done}/{total}] dqn seed {s['seed']}: {s['wall_time_s']:.1f} s", file=sys.stderr
            )

        summaries = run_dqn_seeds(
            args.maze,
            seeds,
            steps,
            out,
            workers=args.workers,
            on_run=finished,
            **({"progress": stepped} if args.workers == 1 else {}),
            **common,
        )
    for s in summaries:
        first = s["first_goal_episode"]
        print(
            f"dqn {s['maze']} seed {s['seed']}: {s['steps']} steps, {s['episodes']} episodes; "
            f"{f'first goal at episode {first}' if first is not None else 'the goal never reached'}"
            f"; success over the last {plural(min(SUCCESS_WINDOW, s['episodes']), 'episode')}: "
            f"{s.get(f'success_rate_last_{SUCCESS_WINDOW}', math.nan):.0%}; "
            "greedy success (final): "
            f"{s['greedy_success_final']:.0%}; {s['wall_time_s']:.1f} s"
        )
    if len(summaries) > 1:
        print(json.dumps(seed_table(summaries), indent=2))
    print(f"run folders under {out}")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    """``gtsom-nav sweep``: parse, check everything, run, report."""
    # Here, not at the top: the sweep's statistics import numpy, which a plain run loads later.
    from gtsom_nav.experiments.sweep import SUMMARY_CSV, SUMMARY_JSON, SWEEP_CSV, run_sweep

    seeds = parse_seeds(args.seeds)
    grid = [parse_grid(g) for g in args.grid]
    if args.backend == "local" and args.address is not None:
        raise SweepError("--address: for the ray backend only (--backend ray)")
    # config_from_args reads one --maze and --seed; the sweep sets those per run itself.
    config = config_from_args(argparse.Namespace(**{**vars(args), "maze": None, "seed": None}))
    out = args.out or str(Path("sweeps") / _dt.datetime.now().strftime("%Y%m%d-%H%M%S"))
    err = sys.stderr

    def on_plan(runs: list[PlannedRun], status: dict[str, str]) -> None:
        counts = {s: sum(v == s for v in status.values()) for s in ("complete", "partial", "new")}
        print(
            f"sweep: {len(runs)} runs into {Path(out).resolve()}: {counts['new']} new, "
            f"{counts['partial']} to resume, {counts['complete']} complete (skipped); "
            f"backend {args.backend}",
            file=err,
        )

    def progress(outcome: RunOutcome, done: int, total: int) -> None:
        if outcome.ok:
            s = outcome.summary or {}
            first = s.get("first_goal_episode")
            print(
                f"[{done}/{total}] {outcome.name}: success(last {SUCCESS_WINDOW}) "
                f"{s.get(f'success_rate_last_{SUCCESS_WINDOW}', math.nan):.0%}, first goal "
                f"{first if first is not None else 'never reached'} ({outcome.wall_time_s:.1f} s)",
                file=err,
            )
        else:
            print(f"[{done}/{total}] {outcome.name}: FAILED: {outcome.error}", file=err)

    try:
        result = run_sweep(
            config,
            out,
            mazes=args.mazes,
            seeds=seeds,
            grid=grid,
            backend=args.backend,
            workers=args.workers,
            address=args.address,
            figures=not args.no_figures,
            run_figures=args.run_figures,
            checkpoint_every=args.checkpoint_every,
            progress=None if args.quiet else progress,
            on_plan=None if args.quiet else on_plan,
        )
    except KeyboardInterrupt:
        print(
            f"\ngtsom-nav sweep: interrupted; run the same command with --out {out} to "
            "continue (complete runs are skipped, half-done ones resume)",
            file=err,
        )
        return 130
    key = f"success_last_{SUCCESS_WINDOW}"
    for row in result.summary:
        first = row["first_goal_median"]
        print(
            f"{row['variant']}: {row['runs']} runs, success(last {SUCCESS_WINDOW}) IQM "
            f"{row[f'{key}_iqm']:.2f} [{row[f'{key}_ci_low']:.2f}, {row[f'{key}_ci_high']:.2f}], "
            f"first goal median {first if first is not None else 'never reached'}"
        )
    print(
        f"{result.out_dir}: {SWEEP_CSV}, {SUMMARY_JSON}, {SUMMARY_CSV}"
        + (", " + ", ".join(p.name for p in result.figures) if result.figures else "")
    )
    return 0
