"""Where a sweep's runs execute: one small interface, two backends.

- :class:`LocalBackend`: a process pool over this machine's cores (:func:`process_pool_map`:
  ``concurrent.futures`` with the ``spawn`` start method).
- :class:`RayBackend`: Ray tasks (``pip install gtsom-nav[ray]``), on a local Ray instance or
  an existing cluster (``address``). On a cluster every node needs gtsom-nav installed and
  the sweep folder on a shared filesystem: each task writes its own run folder.

Either way a worker receives a :class:`RunTask` (a :class:`~gtsom_nav.config.Config`, which
pickles, and the run folder's path) and builds its C++ objects itself: pybind11 objects do not
travel between processes. A run is deterministic from its config and seed, so the backend
never changes a result.
"""

from __future__ import annotations

import os
import platform
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, wait
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TypeVar

from gtsom_nav.config import Config
from gtsom_nav.experiments.run import run_experiment

if TYPE_CHECKING:
    from concurrent.futures import ProcessPoolExecutor

T = TypeVar("T")
R = TypeVar("R")

__all__ = [
    "BACKENDS",
    "Backend",
    "LocalBackend",
    "RayBackend",
    "RunOutcome",
    "RunTask",
    "available_cpus",
    "execute_run",
    "make_backend",
    "process_pool_map",
]


@dataclass
class RunTask:
    """One run to execute: what a worker needs, all of it picklable."""

    #: The run folder's name inside the sweep (also its identity in results).
    name: str
    #: The run's resolved config (``run.maze`` and ``run.seed`` set).
    config: Config
    #: The run folder (absolute path; on a cluster, a path every node sees).
    out_dir: str
    #: Continue the run in ``out_dir`` from its checkpoint instead of starting it.
    resume: bool = False
    #: Draw the run's own figures (reward.png, groups.png, map.png) as ``gtsom-nav run`` does.
    figures: bool = False
    #: Episodes between checkpoints (run_experiment's ``checkpoint_every``).
    checkpoint_every: int = 1


@dataclass
class RunOutcome:
    """What came back from one run: its summary, or the error that stopped it."""

    name: str
    #: The run's summary.json content; None when the run failed.
    summary: dict[str, Any] | None = None
    #: ``"ExceptionType: message"`` when the run failed, else None.
    error: str | None = None
    #: Wall time of the run in its worker, seconds.
    wall_time_s: float = 0.0
    #: Where it ran (host name and process id), for the log.
    worker: str = field(default="")

    @property
    def ok(self) -> bool:
        return self.error is None


def execute_run(task: RunTask) -> RunOutcome:
    """Run one task in this process (the worker function of every backend).

    Errors come back as a :class:`RunOutcome` rather than an exception, so one failing run
    does not stop the others; the sweep reports them at the end.
    """
    worker = f"{platform.node()}:{os.getpid()}"
    started = time.perf_counter()
    try:
        result = run_experiment(
            task.config,
            task.out_dir,
            maze=task.config.run.maze,
            resume=task.resume,
            figures=task.figures,
            checkpoint_every=task.checkpoint_every,
        )
    except Exception as e:  # reported by the sweep, named by run
        return RunOutcome(
            task.name,
            error=f"{type(e).__name__}: {e}",
            wall_time_s=time.perf_counter() - started,
            worker=worker,
        )
    return RunOutcome(
        task.name,
        summary=result.summary,
        wall_time_s=time.perf_counter() - started,
        worker=worker,
    )


def available_cpus() -> int:
    """The cores this process may use (its CPU affinity where the OS has one)."""
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return max(1, os.cpu_count() or 1)


class Backend(ABC):
    """Runs :class:`RunTask` s and yields their :class:`RunOutcome` s as they finish.

    Use it as a context manager: ``close()`` releases the workers (and a Ray instance the
    backend started itself).
    """

    #: The name on the command line (``--backend``).
    name: str = ""

    @abstractmethod
    def run(self, tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
        """Execute every task; yield each outcome as soon as it is known (any order)."""

    @property
    @abstractmethod
    def workers(self) -> int:
        """How many runs execute at once."""

    def close(self) -> None:  # noqa: B027 - most backends hold nothing between runs
        """Release the workers. Idempotent."""

    def __enter__(self) -> Backend:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class LocalBackend(Backend):
    """A pool of worker processes on this machine, ``workers`` of them (default: every core
    this process may use)."""

    name = "local"

    def __init__(self, workers: int | None = None) -> None:
        if workers is not None and workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self._workers = workers or available_cpus()

    @property
    def workers(self) -> int:
        return self._workers

    def run(self, tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
        for _, outcome in process_pool_map(execute_run, tasks, workers=self._workers):
            yield outcome


def process_pool_map(
    fn: Callable[[T], R], items: Sequence[T], *, workers: int
) -> Iterator[tuple[int, R]]:
    """``(index, fn(items[index]))`` for every item, as each finishes (any order), from at
    most ``workers`` spawned processes: the one process pool of gtsom-nav (sweeps' local
    backend, the DQN baseline's seeds).

    The ``spawn`` start method gives a fresh interpreter per worker, the same on Linux, macOS
    and Windows, and no fork of a process that holds C++ state; ``fn`` and the items must
    pickle. An exception in ``fn`` comes out here; then, as on Ctrl-C or when the consumer
    stops, the workers are ended at once (run folders resume from their last checkpoint).
    """
    if not items:
        return
    # No more processes than items: each spawn costs an interpreter and the C++ module.
    n = min(workers, len(items))
    # Here, not at the top: multiprocessing costs a plain run's start ~15 ms it never uses.
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=n, mp_context=context)
    try:
        index: dict[Future[R], int] = {pool.submit(fn, item): i for i, item in enumerate(items)}
        pending = set(index)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                yield index[future], future.result()
    except BaseException:  # Ctrl-C, a crashed worker, the consumer stopped, fn raised
        _stop_now(pool)
        raise
    # Every result is in: the idle workers exit at once. Waited for: a pool left to the
    # interpreter's exit (shutdown without wait) raised "Bad file descriptor" from its wake-up
    # pipe at exit once several pools had come and gone in one process.
    pool.shutdown(wait=True)


def _stop_now(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the workers at once, mid-run: a run folder is
    written atomically at every episode, so a killed run resumes from its last checkpoint.
    (Waiting would finish the runs in hand and the ones already queued to the workers.)"""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join()


class RayBackend(Backend):
    """Ray tasks, one CPU each.

    With ``address`` (``"auto"``, ``"HOST:6379"``; ``"ray://HOST:10001"`` needs ``ray[client]``)
    the backend joins that cluster and uses all of it. Without, it starts a local instance with
    ``workers`` CPUs (default every core, capped to the machine) and stops it on ``close()``.
    When Ray is already initialized in this process (a notebook, a test session) that instance
    is used as it is and left running.
    """

    name = "ray"

    def __init__(self, workers: int | None = None, address: str | None = None) -> None:
        if workers is not None and workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        try:
            import ray
        except ImportError:
            raise RuntimeError(
                "the ray backend needs Ray: pip install 'gtsom-nav[ray]' (or pip install ray)"
            ) from None
        self._ray = ray
        self._started_here = False
        if not ray.is_initialized():
            if address is not None:
                ray.init(address=address, include_dashboard=False, log_to_driver=False)
            else:
                cpus = min(workers or available_cpus(), available_cpus())
                ray.init(num_cpus=cpus, include_dashboard=False, log_to_driver=False)
            self._started_here = True
        cluster_cpus = int(ray.cluster_resources().get("CPU", 1))
        self._workers = min(workers, cluster_cpus) if workers else cluster_cpus
        self._remote = ray.remote(num_cpus=1)(execute_run)

    @property
    def workers(self) -> int:
        return self._workers

    def run(self, tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
        ray = self._ray
        queue = list(reversed(tasks))  # pop() takes them in order
        pending: list[Any] = []
        try:
            while queue or pending:
                # At most `workers` in flight: --workers caps a sweep's share of a cluster.
                while queue and len(pending) < self._workers:
                    pending.append(self._remote.remote(queue.pop()))
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    yield ray.get(ref)
        except BaseException:
            for ref in pending:
                ray.cancel(ref)
            raise

    def close(self) -> None:
        if self._started_here and self._ray.is_initialized():
            self._ray.shutdown()
        self._started_here = False


#: The backends by their command-line name.
BACKENDS: dict[str, type[Backend]] = {"local": LocalBackend, "ray": RayBackend}


def make_backend(name: str, *, workers: int | None = None, address: str | None = None) -> Backend:
    """The backend called ``name`` (``"local"`` or ``"ray"``). ``address`` is Ray's only."""
    if name == "local":
        if address is not None:
            raise ValueError("--address is for the ray backend (--backend ray)")
        return LocalBackend(workers)
    if name == "ray":
        return RayBackend(workers, address)
    raise ValueError(f"unknown backend {name!r}; known: {', '.join(BACKENDS)}")
