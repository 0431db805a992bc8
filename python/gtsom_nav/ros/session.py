"""The run folder of a live node, written as ``gtsom-nav run`` writes it (no rclpy here).

``learn``: the folder of :func:`gtsom_nav.experiments.run.run_experiment` (marker,
config.toml, episodes.csv, checkpoint.bin, summary.json; no figures and no greedy evaluations:
a robot's episodes cannot be run on copies). The checkpoint is written when the run starts and
after every episode (a live episode costs seconds, the checkpoint milliseconds), so that a
node killed anywhere resumes (``--resume DIR``) at the last episode that ended: the rows after
the checkpoint and a torn last line are dropped, as a resumed run drops them. A live episode
begins where the robot stands, at none of the maze's starts: episodes.csv's ``start`` is empty
(in a ROS bag replayed through the node likewise), and summary.json's ``route_ratio_last_50``
is None.

``act``: greedy episodes of a learnt agent (from a run folder's checkpoint) into a folder of
their own (marker, config.toml, episodes.csv): nothing is learnt, so nothing is checkpointed.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from gtsom_nav.analysis.route_lengths import ROUTE_WINDOW
from gtsom_nav.analysis.runs import summarize
from gtsom_nav.config import Config
from gtsom_nav.experiments.run import config_fingerprint, load_agent, new_agent
from gtsom_nav.io.files import LineAppender, atomic_write
from gtsom_nav.io.run_folder import (
    CHECKPOINT_FILE,
    CONFIG_FILE,
    EPISODES_FILE,
    SUMMARY_FILE,
    claim_folder,
    episode_lines,
    episodes_csv,
    read_episodes,
    record_row,
)

__all__ = ["LiveRun"]


class LiveRun:
    """The agent of a live node and its folder: :meth:`learn`, :meth:`resume` or :meth:`act`
    make one; :meth:`episode_ended` writes an episode's row (and the checkpoint when
    learning); :meth:`close` ends the files."""

    def __init__(self, config: Config, agent: Any, out: Path, *, learning: bool, total: int):
        self.config = config
        self.agent = agent
        self.out = out
        self.learning = learning
        #: Episodes the run ends after (learn: run.episodes; act: --episodes).
        self.total = total
        self.fingerprint = config_fingerprint(config)
        agent.learning = learning
        self.rows = [record_row(r) for r in agent.history] if learning else []
        # As of the checkpoint: the rows a kill left after it (and a torn line) go.
        atomic_write(out / EPISODES_FILE, episodes_csv(self.rows))
        if learning and not self.rows:
            atomic_write(out / CHECKPOINT_FILE, agent.to_bytes(self.fingerprint))
        self._lines = LineAppender(out / EPISODES_FILE)
        self._first = len(agent.history)

    @classmethod
    def learn(cls, config: Config, out: str | os.PathLike[str]) -> LiveRun:
        """A new learning run of ``config`` (its run.maze) in the new or empty folder ``out``."""
        folder = Path(out)
        if (folder / CONFIG_FILE).exists():
            raise FileExistsError(
                f"{folder} already holds a run ({CONFIG_FILE}); resume it or choose another --out"
            )
        config = config.copy().validate()
        agent = new_agent(config)
        claim_folder(folder, "run")
        config.save(folder / CONFIG_FILE)
        return cls(config, agent, folder, learning=True, total=config.run.episodes)

    @classmethod
    def resume(cls, run_dir: str | os.PathLike[str]) -> LiveRun:
        """The learning run in ``run_dir``, from its checkpoint (its config.toml the config)."""
        folder = Path(run_dir)
        if not (folder / CONFIG_FILE).is_file():
            raise FileNotFoundError(f"{folder}: no {CONFIG_FILE}: not a run folder to resume")
        config = Config.load(folder / CONFIG_FILE)
        agent = load_agent(folder, missing_ok=True)
        claim_folder(folder, "run", reuse=True)
        return cls(config, agent, folder, learning=True, total=config.run.episodes)

    @classmethod
    def act(
        cls, run_dir: str | os.PathLike[str], out: str | os.PathLike[str], episodes: int
    ) -> LiveRun:
        """``episodes`` greedy episodes of the agent in ``run_dir``'s checkpoint, into ``out``."""
        source = Path(run_dir)
        config = Config.load(source / CONFIG_FILE)
        agent = load_agent(source)
        folder = Path(out)
        claim_folder(folder, "run")
        config.save(folder / CONFIG_FILE)
        return cls(config, agent, folder, learning=False, total=episodes)

    @property
    def done(self) -> int:
        """Episodes of this run so far (learn: since episode 1; act: since it started)."""
        return len(self.rows)

    @property
    def finished(self) -> bool:
        return self.done >= self.total

    def episode_ended(self) -> dict[str, Any]:
        """The row of the agent's last episode, appended to episodes.csv; when learning, the
        checkpoint after it (after the row: episodes.csv never falls behind it)."""
        record = self.agent.history[-1]
        row = record_row(record)
        if not self.learning:  # numbered within this act session
            row["episode"] = len(self.agent.history) - self._first
        self.rows.append(row)
        self._lines.append(episode_lines([row]))
        if self.learning:
            atomic_write(self.out / CHECKPOINT_FILE, self.agent.to_bytes(self.fingerprint))
            summary = summarize(read_episodes(self.out / EPISODES_FILE))
            # A live episode begins wherever the robot stands, at no start of the maze: its
            # row's start is empty, so the learnt route has no ratio to the fewest actions.
            summary.update({f"route_ratio_last_{ROUTE_WINDOW}": None})
            summary.update({f"route_ratio_last_{ROUTE_WINDOW}_n": 0})
            summary.update({"maze": self.config.run.maze, "seed": self.config.run.seed})
            atomic_write(self.out / SUMMARY_FILE, json.dumps(summary, indent=2) + "\n")
        return row

    def close(self) -> None:
        self._lines.close()
