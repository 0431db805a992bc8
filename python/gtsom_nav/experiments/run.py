"""One run of the paper's experiment into a run folder, resumable.

A run folder holds (file names and columns: :mod:`gtsom_nav.io.run_folder`)::

    config.toml     the resolved configuration (every key): repeats the run exactly
    episodes.csv    a row per episode (see EPISODE_COLUMNS)
    evaluation.csv  a row per greedy evaluation episode (see EVALUATION_COLUMNS), every
                    ``run.eval_every`` learning episodes and after the last one; absent when
                    ``run.eval_every = 0``
    summary.json    first goal, success over the last 50 episodes, final sizes, timing, the
                    learnt route against the fewest actions (route_ratio_last_50: the last 50
                    successes'), and the final evaluation's greedy success rate and route
    checkpoint.bin  the whole agent at the last episode boundary (Agent.to_bytes)
    reward.png      the paper's figure 3: a dot per episode and the 12-episode moving average
    groups.png      the paper's figure 4: where each GTSOM group wins, and the unit graph
    map.png         the occupancy grid with the walls and the last episodes' paths

Every file but episodes.csv is written atomically (a temporary file in the same folder, then
``os.replace``), so a kill at any moment leaves each either as it was or complete (a power cut
is another matter: see ``atomic_write(durable=True)``). episodes.csv is appended to, a line per
episode as it ends (flushed to the OS, not fsynced: :class:`~gtsom_nav.io.files.LineAppender`),
so that an episode costs one short write, not a rewrite of the run. The checkpoint is written
when the run starts, every ``checkpoint_every`` episodes (CHECKPOINT_EVERY) and after the last
one; episodes.csv may run ahead of it, never behind. A resumed run (``resume=True``) reloads the
checkpoint, writes episodes.csv again from the checkpoint's episodes (dropping the rows after
it, and a torn last line a kill inside a write left), and runs on: the episodes after the
checkpoint are run again, and come out the same (the agent is deterministic, its checkpoint
exact). So a run killed anywhere and resumed, any number of times, ends with the episodes.csv,
checkpoint.bin and summary.json (timing aside) of the same run never stopped.

Greedy evaluation (``gtsom_nav.evaluate``, C++ evaluation.hpp) runs on copies of the agent, so
it never changes the learning run: episodes.csv is the same with or without it. Each
evaluation covers every start pose of the maze ``run.eval_episodes_per_start`` times, with
epsilon 0 and no Q-updates; its noise comes from ``evaluation_seed(run seed, after_episode,
eval_episode)``. An evaluation runs on a worker thread, on a snapshot of the agent taken at its
episode boundary (``to_bytes``; the copy is rebuilt on the worker), while the learning episodes
go on (both in C++ with the GIL released: on two cores the evaluations cost the run little wall
time). Its rows are collected, in order, before the next checkpoint. evaluation.csv is written
with the checkpoint, and a resumed run drops the rows of evaluations after its checkpoint
before redoing them, so it equals an uninterrupted run's.

The folder is marked as a run folder (``gtsom-nav.json``,
:func:`~gtsom_nav.io.run_folder.claim_folder`) before anything else is written, and a new run
goes only into a new or empty folder (or one holding nothing but the marker). A resume
refuses, with :class:`CheckpointError` and before any episode runs, a folder whose
checkpoint.bin is missing while episodes.csv holds rows, or is not a readable regular file,
or is refused by the loader (damaged: a flipped byte fails its checksum; written under another
config); it never starts such a run again from episode 0.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import stat
import threading
import time
from collections.abc import Callable, Collection
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gtsom_nav._core import Agent, AgentParams
from gtsom_nav.analysis.route_lengths import fewest_lengths, summarize_routes
from gtsom_nav.analysis.runs import summarize, summarize_evaluation
from gtsom_nav.config import Config
from gtsom_nav.experiments.evaluations import Evaluations
from gtsom_nav.io.files import LineAppender, atomic_write, read_csv_rows
from gtsom_nav.io.mazes import load_maze
from gtsom_nav.io.run_folder import (
    CHECKPOINT_FILE,
    CONFIG_FILE,
    EPISODES_FILE,
    EVALUATION_FILE,
    SUMMARY_FILE,
    claim_folder,
    episode_lines,
    episodes_csv,
    evaluation_csv,
    read_episodes,
    read_evaluation,
    record_row,
    release_folder,
)

__all__ = [
    "CHECKPOINT_EVERY",
    "EPISODES_BEFORE_FILE",
    "FIGURE_FILES",
    "RECORD_SPEC_FILE",
    "CheckpointError",
    "Progress",
    "RunResult",
    "agent_params",
    "config_fingerprint",
    "load_agent",
    "new_agent",
    "read_record_spec",
    "run_experiment",
    "write_record_spec",
]


def agent_params(config: Config) -> AgentParams:
    """The AgentParams of a config: one section per level, and the run's seed."""
    return AgentParams(
        world=config.world,
        gtsom=config.gtsom,
        mapper=config.mapper,
        state_space=config.state_space,
        q_learning=config.q_learning,
        exploration=config.exploration,
        gtsom_input=config.gtsom_input,
        seed=config.run.seed,
    )


def config_fingerprint(config: Config) -> str:
    """SHA-256 of the resolved config's TOML: stored in every checkpoint and checked on
    resume, so that a checkpoint is never continued under another configuration."""
    return hashlib.sha256(config.to_toml(comments=False).encode("utf-8")).hexdigest()


def new_agent(config: Config) -> Agent:
    """A fresh agent of ``config`` on its ``run.maze``."""
    return Agent(load_maze(config.run.maze), agent_params(config))


#: Episodes between a run's checkpoints by default. A checkpoint holds the whole agent (~200 KB
#: after the default run's 150 episodes, ~3 ms to write); a resume runs again at most this many
#: episodes minus one (~2 ms each in the default run).
CHECKPOINT_EVERY = 25

#: The figures a run draws into its folder (``figures=True``).
FIGURE_FILES = ("reward.png", "groups.png", "map.png")


class CheckpointError(ValueError):
    """A run folder's checkpoint cannot be continued: missing although episodes.csv holds
    rows, not a readable regular file, or refused by the loader (damaged, another config).
    The message names the file and what to do."""


def _read_checkpoint(run: Path) -> bytes | None:
    """The bytes of ``run``'s checkpoint.bin; None when there is none at all (not even a
    dangling link). CheckpointError when it exists but is not a readable regular file."""
    checkpoint = run / CHECKPOINT_FILE
    if not os.path.lexists(checkpoint):
        return None
    try:
        mode = checkpoint.stat().st_mode  # follows links: a loop or a dangling one raises
        if stat.S_ISDIR(mode):
            raise CheckpointError(f"{checkpoint}: is a folder, not a checkpoint file")
        if not stat.S_ISREG(mode):
            raise CheckpointError(f"{checkpoint}: is not a regular file")
        return checkpoint.read_bytes()
    except OSError as e:
        raise CheckpointError(f"{checkpoint}: cannot read it ({e.strerror or e})") from None


def _episodes_written(run: Path) -> int:
    """Rows of ``run``'s episodes.csv (0 without one)."""
    path = run / EPISODES_FILE
    return len(read_csv_rows(path)) if os.path.lexists(path) else 0


def load_agent(run_dir: str | os.PathLike[str], *, missing_ok: bool = False) -> Agent:
    """The agent of the run folder ``run_dir`` at its checkpoint (its config.toml the config,
    checked against the checkpoint's fingerprint). Without a checkpoint: FileNotFoundError,
    or with ``missing_ok`` a fresh agent (a run stopped before its first episode ended) --
    unless episodes.csv holds rows, when that would silently start the run again:
    CheckpointError. A checkpoint that is not a readable file, or that the loader refuses
    (damaged, another config): CheckpointError naming it."""
    run = Path(run_dir)
    config = Config.load(run / CONFIG_FILE)
    data = _read_checkpoint(run)
    if data is None:
        if not missing_ok:
            raise FileNotFoundError(f"{run}: no {CHECKPOINT_FILE} to render from")
        written = _episodes_written(run)
        if written:
            raise CheckpointError(
                f"{run}: no {CHECKPOINT_FILE}, but {EPISODES_FILE} holds {written} episode(s): "
                "cannot resume them (the run would start again from episode 1); restore the "
                "checkpoint, or start a new run with --out"
            )
        return new_agent(config)
    fingerprint = config_fingerprint(config)
    before = _episodes_before(run)
    if before is not None and before != config.run.episodes:
        # Killed while extending the run (resume with --episodes): config.toml has the new
        # episode count, the checkpoint may still carry the fingerprint of the old one.
        old = config.copy()
        old.set("run.episodes", before)
        with contextlib.suppress(RuntimeError):
            if Agent.checkpoint_tag(data) == config_fingerprint(old):
                fingerprint = config_fingerprint(old)
    try:
        return Agent.from_bytes(load_maze(config.run.maze), agent_params(config), data, fingerprint)
    except RuntimeError as e:  # the C++ loader: damaged (checksum), truncated, another config
        raise CheckpointError(
            f"{run / CHECKPOINT_FILE}: refused ({e}); the run cannot continue from it"
        ) from None


#: The episodes a run records (``record=``) and whether its bag is whole: written before the
#: first episode, marked complete once the bag is closed with every one of them in it. A
#: resume finding it incomplete records the run again (run_experiment).
RECORD_SPEC_FILE = "record.json"


def write_record_spec(run: Path, episodes: Collection[int], *, complete: bool) -> None:
    """Write ``run``'s record.json (:data:`RECORD_SPEC_FILE`)."""
    spec = {"episodes": sorted(int(e) for e in episodes), "complete": complete}
    atomic_write(run / RECORD_SPEC_FILE, json.dumps(spec) + "\n")


def read_record_spec(run: Path) -> dict[str, Any] | None:
    """``run``'s record.json, checked; None without one (a run that records nothing)."""
    path = run / RECORD_SPEC_FILE
    if not os.path.lexists(path):
        return None
    try:
        spec = json.loads(path.read_bytes().decode("utf-8"))
        episodes, complete = spec["episodes"], spec["complete"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise CheckpointError(f"{path}: not readable ({e}); the run cannot continue") from None
    if (
        not isinstance(complete, bool)
        or not isinstance(episodes, list)
        or not episodes
        or not all(isinstance(e, int) and not isinstance(e, bool) and e >= 1 for e in episodes)
    ):
        raise CheckpointError(f"{path}: not a list of episodes to record and a completion flag")
    return {"episodes": episodes, "complete": complete}


#: Written (atomically) while a resume changes run.episodes (``episodes=``): the count the
#: checkpoint was written under, until a checkpoint under the new count replaces it. A kill
#: between rewriting config.toml and the checkpoint leaves them under two counts; this says
#: which, so that the resume after it still loads the checkpoint.
EPISODES_BEFORE_FILE = "episodes-before.json"


def _episodes_before(run: Path) -> int | None:
    path = run / EPISODES_BEFORE_FILE
    if not path.is_file():
        return None
    try:
        value = json.loads(path.read_text(encoding="utf-8"))["episodes"]
    except (OSError, ValueError, KeyError, TypeError):
        raise CheckpointError(f"{path}: not readable; the run cannot continue") from None
    if not isinstance(value, int) or isinstance(value, bool) or value < 1:
        raise CheckpointError(f"{path}: not an episode count ({value!r})")
    return value


def _preload_figures() -> threading.Thread:
    """Start importing matplotlib and the figure code on a thread, while the episodes run
    with the GIL released (C++): the import (~0.3 s cold) then overlaps them instead of
    following them. Errors are left for the main thread's own import to raise."""

    def work() -> None:
        try:
            from gtsom_nav.plots.figures import preload

            preload()
            import gtsom_nav.plots.run  # noqa: F401
        except Exception:  # the main thread's import raises it again, where it is seen
            pass

    thread = threading.Thread(target=work, name="gtsom-nav-preload-figures", daemon=True)
    thread.start()
    return thread


def _check_regular_files(out: Path, names: tuple[str, ...]) -> None:
    """Each of ``names`` in ``out`` is absent or a regular file (a resume rewrites them; a
    folder or a link loop in their place would fail after the first episode)."""
    for name in names:
        path = out / name
        if os.path.lexists(path) and not path.is_file():
            raise FileExistsError(f"{path}: is not a regular file; a run folder's {name} must be")


@dataclass
class RunResult:
    """What run_experiment produced."""

    out_dir: Path
    rows: list[dict[str, Any]]
    summary: dict[str, Any]
    agent: Agent


Progress = Callable[[int, int, dict[str, Any]], None]


def run_experiment(
    config: Config,
    out_dir: str | os.PathLike[str],
    *,
    maze: str = "cross",
    resume: bool = False,
    progress: Progress | None = None,
    figures: bool = True,
    checkpoint_every: int = CHECKPOINT_EVERY,
    record: Collection[int] = (),
    episodes: int | None = None,
) -> RunResult:
    """Run ``config.run.episodes`` episodes of the agent on ``maze`` into ``out_dir``.

    With ``resume``, ``out_dir`` must hold a run: its config.toml is the config (the
    ``config`` argument is ignored) and its checkpoint the starting point; ``episodes``, when
    given, changes the run's length (more episodes extend it, fewer end it sooner, never
    before the checkpoint's): the run then equals one run of that length from the start.
    ``progress`` is called after each episode with (episodes done, episodes in all, the
    episode's row); on a resume, also for the episodes after the checkpoint that are run
    again. A checkpoint is written every ``checkpoint_every`` episodes. ``record``: the
    1-based episodes to write into the ROS 2 bag ``record/`` of the run folder
    (:mod:`gtsom_nav.experiments.record`; not with ``resume``). A resumed run whose recording
    was cut (killed, out of space) records it again: a bag cannot be appended to, so the run
    starts again from episode 1 (deterministic: it must reproduce the checkpoint bit for bit,
    else CheckpointError) and writes the bag anew.

    The run folder is locked while the run writes it (:func:`claim_folder`): a second run
    into it meanwhile is refused at once.
    """
    out = Path(out_dir)
    if checkpoint_every < 1:
        raise ValueError(f"checkpoint_every must be >= 1, got {checkpoint_every}")
    record = frozenset(record)
    if record and resume:
        raise ValueError("--record: not with --resume (record the episodes in a new run)")
    if episodes is not None and not resume:
        raise ValueError("episodes: only with resume (a new run takes run.episodes)")
    if episodes is not None and (isinstance(episodes, bool) or episodes < 1):
        raise ValueError(f"--episodes: must be >= 1, got {episodes}")
    rerecord = False
    if resume:
        config_path = out / CONFIG_FILE
        if not config_path.is_file():
            raise FileNotFoundError(f"{out}: no {CONFIG_FILE}: not a run folder to resume")
        config = Config.load(config_path)
        maze = config.run.maze
        _check_regular_files(out, (EPISODES_FILE, EVALUATION_FILE, SUMMARY_FILE, *FIGURE_FILES))
        agent = load_agent(out, missing_ok=True)  # no checkpoint: stopped before episode 1
        # A folder written before the marker existed is marked now; one of another kind refused.
        claim_folder(out, "run", reuse=True, legacy=lambda p: (p / CONFIG_FILE).is_file())
    else:
        if (out / CONFIG_FILE).exists():
            raise FileExistsError(
                f"{out} already holds a run ({CONFIG_FILE}); resume it or choose another --out"
            )
        config = config.copy()
        config.set("run.maze", maze)
        config.validate()
        agent = new_agent(config)
        claim_folder(out, "run")  # new, empty or marker-only: never over a user's files
    try:
        if resume:
            spec = read_record_spec(out)
            if spec is not None and not spec["complete"]:
                record, rerecord = frozenset(spec["episodes"]), True
            if episodes is not None:
                _change_episodes(out, config, agent, episodes, spec)
        else:
            config.save(out / CONFIG_FILE)
        return _run(
            config, out, agent, maze, resume, progress, figures, checkpoint_every, record, rerecord
        )
    finally:
        release_folder(out)


def _change_episodes(
    out: Path, config: Config, agent: Agent, episodes: int, spec: dict[str, Any] | None
) -> None:
    """Resume with ``episodes``: check it, and rewrite config.toml with it (``config`` too)."""
    done = len(agent.history)
    if episodes < done:
        raise ValueError(
            f"--episodes {episodes}: the run's checkpoint holds {done} episodes already; a "
            "resume extends a run or ends it sooner, it does not undo episodes"
        )
    if spec is not None and max(spec["episodes"]) > episodes:
        raise ValueError(
            f"--episodes {episodes}: the run records episode {max(spec['episodes'])} "
            f"({RECORD_SPEC_FILE}); give at least that many"
        )
    before = config.run.episodes
    if episodes == before:
        return
    data = _read_checkpoint(out)
    if data is not None and Agent.checkpoint_tag(data) != config_fingerprint(config):
        before = _episodes_before(out) or before  # an earlier change, killed half-way
    atomic_write(out / EPISODES_BEFORE_FILE, json.dumps({"episodes": before}) + "\n")
    config.set("run.episodes", episodes)
    config.validate()
    config.save(out / CONFIG_FILE)


def _run(
    config: Config,
    out: Path,
    agent: Agent,
    maze: str,
    resume: bool,
    progress: Progress | None,
    figures: bool,
    checkpoint_every: int,
    record: frozenset[int],
    rerecord: bool,
) -> RunResult:
    total = config.run.episodes
    eval_every = config.run.eval_every
    fingerprint = config_fingerprint(config)
    checkpoint_episodes = 0
    checkpoint = None
    if rerecord:  # start again from episode 1, checking the checkpoint on the way
        checkpoint = _read_checkpoint(out)
        checkpoint_episodes = len(agent.history)
        agent = new_agent(config)
    agent.recording = figures or bool(record)
    if record:
        if max(record) > total or min(record) < 1:
            raise ValueError(f"--record: episodes 1 to {total} only, got {sorted(record)}")
        from gtsom_nav.experiments.record import PARTIAL_FOLDER, RECORD_FOLDER, EpisodeRecorder

        if not rerecord:
            write_record_spec(out, record, complete=False)
        partial = out / PARTIAL_FOLDER
        if os.path.lexists(partial):  # a cut recording's: ours (the folder is locked)
            shutil.rmtree(partial)
        partial.mkdir()
        recorder = EpisodeRecorder(partial, agent)
    preloading = _preload_figures() if figures else None
    rows = [record_row(r) for r in agent.history]
    # episodes.csv as of the checkpoint: the rows a kill left after it (and a torn last line)
    # go, and are run again below. Once per session; each episode then appends its line.
    atomic_write(out / EPISODES_FILE, episodes_csv(rows))
    if not rows and not rerecord:  # a kill before the first periodic checkpoint resumes here
        atomic_write(out / CHECKPOINT_FILE, agent.to_bytes(fingerprint))
    # Evaluations after the checkpoint's episodes are redone (deterministically) below, and so
    # is a final one of a run whose length a resume changed (episodes=).
    eval_path = out / EVALUATION_FILE
    eval_rows = [
        r
        for r in (read_csv_rows(eval_path) if resume and eval_path.is_file() else [])
        if int(r["after_episode"]) <= len(rows)
        and (int(r["after_episode"]) % max(eval_every, 1) == 0 or int(r["after_episode"]) == total)
    ]
    started = time.perf_counter()
    steps_before = agent.total_steps
    evaluations = Evaluations(agent, agent_params(config), config.run.eval_episodes_per_start)
    completed = False
    with LineAppender(out / EPISODES_FILE) as episodes_file:
        try:
            while len(rows) < total:
                if len(rows) + 1 in record:
                    episode = recorder.run_episode(agent)
                else:
                    episode = agent.run_episode()
                rows.append(record_row(episode))
                episodes_file.append(episode_lines(rows[-1:]))
                done = len(rows)
                if checkpoint is not None and done == checkpoint_episodes:
                    tag = Agent.checkpoint_tag(checkpoint)
                    if agent.to_bytes(tag) != checkpoint:
                        raise CheckpointError(
                            f"{out / CHECKPOINT_FILE}: running the run again from episode 1 "
                            f"to record it did not reproduce this checkpoint at episode {done}; "
                            "the recording cannot be completed (start a new run with --record)"
                        )
                if eval_every > 0 and (done % eval_every == 0 or done == total):
                    evaluations.submit(agent, done)
                if (done % checkpoint_every == 0 or done == total) and done > checkpoint_episodes:
                    # After the episode's line: episodes.csv never falls behind the
                    # checkpoint. evaluation.csv before it: it may run ahead of the checkpoint
                    # (a resume drops those rows and redoes them), never behind (past agents'
                    # evaluations cannot be redone).
                    if eval_every > 0:
                        eval_rows += evaluations.collect()
                        atomic_write(eval_path, evaluation_csv(eval_rows))
                    atomic_write(out / CHECKPOINT_FILE, agent.to_bytes(fingerprint))
                    if (out / EPISODES_BEFORE_FILE).exists():
                        (out / EPISODES_BEFORE_FILE).unlink()
                if progress is not None:
                    progress(done, total, rows[-1])
            completed = True
        finally:
            evaluations.close()
            if record:
                recorder.close()
    if not rows and (out / EPISODES_BEFORE_FILE).exists():
        (out / EPISODES_BEFORE_FILE).unlink()  # a run of 0 episodes after the change: none
    if record and completed:
        final = out / RECORD_FOLDER
        if os.path.lexists(final):  # a cut recording's: ours, replaced by the whole one
            shutil.rmtree(final)
        os.replace(out / PARTIAL_FOLDER / RECORD_FOLDER, final)
        (out / PARTIAL_FOLDER).rmdir()
        write_record_spec(out, record, complete=True)
    wall = time.perf_counter() - started
    typed = read_episodes(out / EPISODES_FILE)
    summary = summarize(typed)
    eval_typed = None
    if eval_every > 0:
        eval_typed = read_evaluation(eval_path)
        summary.update(summarize_evaluation(eval_typed))
        summary["eval_wall_time_s"] = evaluations.wall
    # The learnt route against the fewest actions from each start (both the learning episodes
    # and the evaluations record their start): the last successes' and, with evaluations, the
    # final greedy one's. The fewest are kept for the built-in mazes, else searched.
    summary.update(
        summarize_routes(eval_typed, fewest_lengths(agent.maze, agent.params.world), episodes=typed)
    )
    steps = agent.total_steps - steps_before
    summary.update(
        {
            "maze": maze,
            "seed": config.run.seed,
            "wall_time_s": wall,
            "steps_this_session": steps,
            "steps_per_second": steps / wall if wall > 0 else None,
            "total_steps": agent.total_steps,
        }
    )
    atomic_write(out / SUMMARY_FILE, json.dumps(summary, indent=2) + "\n")
    if figures:
        if preloading is not None:
            preloading.join()
        from gtsom_nav.plots.figures import draw_figures
        from gtsom_nav.plots.run import groups_figure, map_figure, reward_figure

        reward_png, groups_png, map_png = (out / name for name in FIGURE_FILES)
        # The longest first: it is the one drawn here while the others draw in children.
        draw_figures(
            [
                (groups_figure, (agent, groups_png)),
                (reward_figure, (typed, reward_png)),
                (map_figure, (agent, map_png)),
            ]
        )
    return RunResult(out, typed, summary, agent)
