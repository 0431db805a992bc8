"""Progress of the studies' sweeps: a bar (or plain lines in a log) per sweep, through
:class:`gtsom_nav.io.progress.Progress`."""

from __future__ import annotations

from typing import Any, Callable

from gtsom_nav.io.progress import Progress

__all__ = ["sweep_progress"]


def sweep_progress(label: str) -> Callable[[Any, int, int], None]:
    """A ``run_sweep(progress=...)`` callback: runs done of the runs to do, under ``label``."""
    bars: list[Progress] = []

    def update(_outcome: Any, done: int, total: int) -> None:
        if not bars:
            bars.append(Progress(f"{label}: run", total))
        bars[0].update(done)

    return update
