"""Progress of a long job on stderr: on a terminal, one line redrawn in place; anywhere else
(a log file, a pipe, CI) plain lines, one per tenth of the job, with no carriage return.

Every job of more than a few seconds reports through :class:`Progress`: runs, sweeps, DQN
baselines, renders, replays and the studies' reports.
"""

from __future__ import annotations

import sys
import time
from typing import IO

__all__ = ["Progress", "plural"]


def plural(n: int, word: str, words: str | None = None) -> str:
    """``"1 group"``, ``"2 groups"`` (``words``: the plural when it is not word + "s")."""
    return f"{n} {word if n == 1 else (words or word + 's')}"


class Progress:
    """``update(done, note)`` as a job of ``total`` steps advances; ``close()`` at its end.

    ``interactive`` (default: whether ``stream`` is a terminal) chooses the redrawn line; a
    redraw happens at most every ``min_interval`` seconds (and always at the end). Otherwise a
    line is printed each time ``done`` crosses another tenth of ``total``, and at the end.
    """

    def __init__(
        self,
        label: str,
        total: int,
        *,
        stream: IO[str] | None = None,
        interactive: bool | None = None,
        min_interval: float = 0.1,
        width: int = 30,
    ) -> None:
        self.label = label
        self.total = max(int(total), 1)
        self.stream = sys.stderr if stream is None else stream
        if interactive is None:
            isatty = getattr(self.stream, "isatty", None)
            interactive = bool(isatty and isatty())
        self.interactive = interactive
        self.min_interval = min_interval
        self.width = width
        self._last_draw = -float("inf")
        self._last_tenth = 0
        self._open = False
        self.done = 0

    def line(self, done: int, note: str = "") -> str:
        """The text of one report (no newline, no carriage return)."""
        fill = round(self.width * min(done, self.total) / self.total)
        bar = f"[{'#' * fill}{'.' * (self.width - fill)}]" if self.interactive else ""
        text = (
            f"{self.label} {bar} {done}/{self.total}"
            if bar
            else f"{self.label} {done}/{self.total}"
        )
        return f"{text}  {note}" if note else text

    def update(self, done: int, note: str = "") -> None:
        self.done = done
        end = done >= self.total
        if self.interactive:
            now = time.monotonic()
            if not end and now - self._last_draw < self.min_interval:
                return
            self._last_draw = now
            # Clear to the end of the line: a shorter line must not leave the longer one's tail.
            self.stream.write(f"\r{self.line(done, note)}\x1b[K")
            self._open = True
            if end:
                self.stream.write("\n")
                self._open = False
        else:
            tenth = min(10, (10 * done) // self.total)
            if tenth <= self._last_tenth:
                return
            self._last_tenth = tenth
            self.stream.write(self.line(done, note) + "\n")
        self.stream.flush()

    def close(self) -> None:
        """End the redrawn line (a job stopped early leaves the cursor on a fresh line)."""
        if self._open:
            self.stream.write("\n")
            self.stream.flush()
            self._open = False
