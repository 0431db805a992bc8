"""The greedy evaluations of a learning run (``run.eval_every``): snapshots of the agent
evaluated from every start on worker threads while it learns on, their evaluation.csv rows
handed back in order."""

from __future__ import annotations

import os
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

from gtsom_nav._core import Agent, AgentParams, EvaluationParams, evaluate
from gtsom_nav.io.run_folder import evaluation_row

__all__ = ["EVALUATION_THREADS", "Evaluations", "evaluation_record_row"]


def evaluation_record_row(after_episode: int, e: Any) -> dict[str, Any]:
    """The evaluation.csv row of an EvaluationEpisode, evaluated after ``after_episode``."""
    return evaluation_row(
        after_episode,
        e.eval_episode,
        e.start_index,
        e.total_reward,
        e.steps,
        e.outcome,
        e.final_position_error,
        e.noise_seed,
        new_states=e.new_states,
    )


#: Threads the greedy evaluations of a run share. The evaluations (early ones time out at
#: max_steps) cost more than the training episodes: with one thread the last ones finish
#: well after training; two keep both cores busy once training ends.
EVALUATION_THREADS = max(1, min(2, os.cpu_count() or 1))


class Evaluations:
    """Greedy evaluations of snapshots of a learning agent on :data:`EVALUATION_THREADS`
    worker threads (each evaluation is independent of the others: its own snapshot, its own
    seeds), their rows handed back in order by :meth:`collect`."""

    def __init__(self, agent: Agent, params: AgentParams, episodes_per_start: int):
        self._maze = agent.maze
        self._params = params
        self._per_start = episodes_per_start
        self._pool: ThreadPoolExecutor | None = None
        self._pending: list[Future[list[dict[str, Any]]]] = []
        self._lock = threading.Lock()
        #: Seconds the evaluations took on the worker (overlapping the episodes).
        self.wall = 0.0

    def submit(self, agent: Agent, after_episode: int) -> None:
        """Evaluate ``agent`` as it is now (between episodes), after ``after_episode``."""
        data = agent.to_bytes()  # the snapshot; the agent runs on meanwhile
        if self._pool is None:
            self._pool = ThreadPoolExecutor(
                EVALUATION_THREADS, thread_name_prefix="gtsom-nav-evaluate"
            )
        self._pending.append(self._pool.submit(self._evaluate, data, after_episode))

    def _evaluate(self, data: bytes, after_episode: int) -> list[dict[str, Any]]:
        started = time.perf_counter()
        snapshot = Agent.from_bytes(self._maze, self._params, data)
        params = EvaluationParams(episodes_per_start=self._per_start)
        params.index = after_episode
        rows = [evaluation_record_row(after_episode, e) for e in evaluate(snapshot, params)]
        with self._lock:
            self.wall += time.perf_counter() - started
        return rows

    def collect(self) -> list[dict[str, Any]]:
        """The rows of every evaluation submitted since the last call, in order (waits)."""
        rows = [row for future in self._pending for row in future.result()]
        self._pending.clear()
        return rows

    def close(self) -> None:
        """Drop what has not run (a run stopped by an exception: the running one ends on its
        own); after a whole run, wait for the idle workers to exit (at once), so that no
        thread outlives the run (the figures fork only a process without other threads)."""
        if self._pool is not None:
            self._pool.shutdown(wait=not self._pending, cancel_futures=True)
