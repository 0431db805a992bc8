"""The `gtsom-nav` command line."""

from __future__ import annotations

import argparse
import sys


def _non_negative_int(text: str) -> int:
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {value}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gtsom-nav",
        description="Robot navigation with a growing temporal self-organizing map (GTSOM).",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="a GTSOM demo on a sensor-like stream")
    demo.add_argument("--steps", type=_non_negative_int, default=20000)
    demo.add_argument("--seed", type=_non_negative_int, default=0)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "demo":
        from gtsom_nav.demo import main as demo_main

        demo_main(steps=args.steps, seed=args.seed)
    return 0


if __name__ == "__main__":
    sys.exit(main())
