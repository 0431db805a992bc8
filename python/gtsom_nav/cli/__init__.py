"""The ``gtsom-nav`` command line: :func:`main` (the console script), the parser
(:mod:`~gtsom_nav.cli.parser`), the argument helpers (:mod:`~gtsom_nav.cli.args`) and the
commands (:mod:`~gtsom_nav.cli.commands`).
"""

from __future__ import annotations

import sys

from gtsom_nav.cli.parser import build_parser
from gtsom_nav.config import ConfigError

__all__ = ["build_parser", "main"]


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
