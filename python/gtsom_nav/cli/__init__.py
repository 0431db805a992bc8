"""The ``gtsom-nav`` command line: :func:`main` (the console script), the parser
(:mod:`~gtsom_nav.cli.parser`), the argument helpers (:mod:`~gtsom_nav.cli.args`) and the
commands (:mod:`~gtsom_nav.cli.commands`).

Errors: a user's mistake (a bad or missing file, a folder where a file belongs, bad TOML, an
unknown key, a value out of range, a damaged checkpoint, a folder that is not gtsom-nav's) is
one line on stderr, ``gtsom-nav COMMAND: error: ...``, and exit status 2, as argparse's own.
Anything else is a bug: its traceback, a line asking to report it, and exit status 1. Ctrl-C
is exit status 130, without a traceback.
"""

from __future__ import annotations

import csv
import os
import sys
import threading
import traceback

from gtsom_nav.cli.parser import build_parser

__all__ = [
    "EXIT_BROKEN_PIPE",
    "EXIT_INTERNAL",
    "EXIT_INTERRUPTED",
    "EXIT_USAGE",
    "QUICK_EXIT_COMMANDS",
    "build_parser",
    "console_main",
    "main",
    "user_error",
]

EXIT_USAGE = 2  #: a user's mistake (argparse's status for a bad option too)
EXIT_INTERNAL = 1  #: a bug: traceback printed
EXIT_INTERRUPTED = 130  #: Ctrl-C (128 + SIGINT)
EXIT_BROKEN_PIPE = 141  #: stdout's reader closed the pipe (128 + SIGPIPE, as a shell reports it)

REPORT_TO = "the gtsom-nav maintainers (the project's issue tracker)"


def user_error(e: BaseException) -> str | None:
    """The one line to print for an exception that stems from the user's input, or None for
    one that is a bug. User errors: ValueError (ConfigError, SweepError, CheckpointError, a
    bad maze or CSV), OSError (a missing, unreadable or misplaced file or folder; a folder
    refused by claim_folder), RuntimeError (the C++ core refusing a file, e.g. a damaged
    checkpoint), ImportError (an optional extra not installed), csv.Error, and PIL's refusal
    of an image larger than its decompression-bomb limit."""
    pil_image = sys.modules.get("PIL.Image")  # loaded if PIL raised the error
    bomb = getattr(pil_image, "DecompressionBombError", None)
    if isinstance(e, OSError) and e.filename is not None and e.strerror:
        where = os.fsdecode(e.filename)
        return f"{where}: {e.strerror}"
    if bomb is not None and isinstance(e, bomb):
        # gtsom_nav.io.ros_map reads map images; PIL's message does not name the file.
        return f"a map image too large to read (PIL refuses it: {e})"
    if isinstance(e, (ValueError, OSError, RuntimeError, ImportError, csv.Error)):
        return str(e) or type(e).__name__
    return None


def _one_line(text: str) -> str:
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())


#: OpenBLAS threads for the command's numpy, unless the user set them: its linear algebra is
#: tiny (a 16-D PCA in a figure), and OpenBLAS's threads spin at start-up on the cores the
#: episodes run on (~0.08 s of a 2-core machine's run, measured with perf).
BLAS_THREADS = "1"


#: The commands whose process ends at once when they return (``os._exit``, after flushing
#: stdout and stderr): by then every file they wrote is closed and every child waited for,
#: and the interpreter's own exit would only free matplotlib's and MRPT's objects one by one
#: (0.13 s of a default run's 1.3 s, tools/bench/bench_cold_start.py; mypy ends the same way).
#: Not the commands that start processes, thread pools or ROS 2, Ray or torch sessions
#: (sweep, baseline, ros, sim): their libraries' exit handlers stop those.
QUICK_EXIT_COMMANDS = frozenset({"run", "mazes", "render", "replay", "convert", "demo"})


def console_main() -> None:
    """The ``gtsom-nav`` console script and ``python -m gtsom_nav``: :func:`main`, then the
    process's exit (at once for :data:`QUICK_EXIT_COMMANDS`)."""
    sys.exit(main(quick_exit=True))


def _exit_now(status: int) -> None:
    """End the process with ``status`` without the interpreter's finalization, when no other
    thread could still be working (a live non-daemon thread: the normal exit, which joins it)."""
    others = [t for t in threading.enumerate() if t is not threading.main_thread()]
    if any(t.is_alive() and not t.daemon for t in others):
        return
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, ValueError):  # a closed reader or stream: the normal exit's job
        return
    os._exit(status)


def main(argv: list[str] | None = None, *, quick_exit: bool = False) -> int:
    """Run the command of ``argv`` (sys.argv's by default) and return its exit status;
    ``quick_exit`` (the console script's) ends the process at once after the commands of
    :data:`QUICK_EXIT_COMMANDS`."""
    status = _main(argv)
    if quick_exit and _command(argv) in QUICK_EXIT_COMMANDS:
        _exit_now(status)
    return status


def _command(argv: list[str] | None) -> str | None:
    args = sys.argv[1:] if argv is None else argv
    return next((a for a in args if not a.startswith("-")), None)


def _main(argv: list[str] | None) -> int:
    if "numpy" not in sys.modules:  # read when numpy loads: too late after that
        os.environ.setdefault("OPENBLAS_NUM_THREADS", BLAS_THREADS)
    parser = build_parser()
    args = parser.parse_args(argv)
    name = f"gtsom-nav {args.command}"
    try:
        status = int(args.func(args))
        sys.stdout.flush()  # here, where a closed pipe is caught, not at the interpreter's exit
        return status
    except BrokenPipeError:
        # The reader of our stdout went away (`gtsom-nav mazes | head -2`): stop quietly, as
        # other command-line tools do; stdout goes to /dev/null so that the interpreter's own
        # flush at exit does not complain again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        return EXIT_BROKEN_PIPE
    except KeyboardInterrupt:
        hint = (
            "; the run folder holds the last checkpoint (resume with --resume DIR)"
            if args.command == "run" or (args.command == "ros" and args.mode == "learn")
            else ""
        )
        print(f"\n{name}: interrupted{hint}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as e:
        message = user_error(e)
        if message is not None:
            print(f"{name}: error: {_one_line(message)}", file=sys.stderr)
            return EXIT_USAGE
        traceback.print_exc()
        print(
            f"{name}: internal error ({type(e).__name__}): this is a bug in gtsom-nav, not in "
            f"your input; please report it to {REPORT_TO}, with the command and the "
            "traceback above",
            file=sys.stderr,
        )
        return EXIT_INTERNAL
