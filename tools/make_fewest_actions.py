"""Write python/gtsom_nav/data/fewest_actions.json: the fewest actions from each start to the
goal of every built-in maze, under the action model of every library preset (the distinct
ones), by gtsom_nav.analysis.routes' lattice search. A run's summary reads its answer there
(gtsom_nav.analysis.route_lengths) instead of searching; tests/python/test_routes.py checks
every entry against the search again.

Usage: .venv/bin/python tools/make_fewest_actions.py [--out FILE]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from gtsom_nav import Config
from gtsom_nav.analysis.route_lengths import action_model
from gtsom_nav.analysis.routes import maze_fewest_actions
from gtsom_nav.io.files import atomic_write
from gtsom_nav.io.mazes import builtin_names, load_maze

#: The table in this checkout (not the installed package's copy).
REPO_TABLE = Path(__file__).resolve().parents[1] / "python/gtsom_nav/data/fewest_actions.json"


def entries() -> list[dict]:
    """Every built-in maze under every distinct action model of the presets, sorted by maze."""
    out = []
    for name in builtin_names():
        maze = load_maze(name)
        models = []
        for preset in Config.presets():
            world = Config.preset(preset).world
            model = action_model(maze, world)
            if model not in [m for m, _ in models]:
                models.append((model, world))
        for model, world in models:
            fewest = [r.length for r in maze_fewest_actions(maze, world)]
            out.append({"maze": name, "content_hash": maze.content_hash, **model, "fewest": fewest})
            print(f"{name}: {fewest}", flush=True)
    return out


def table_text(rows: list[dict]) -> str:
    """The table file's text: a JSON list, an entry a line."""
    return "[" + ",\n ".join(json.dumps(row) for row in rows) + "]\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=REPO_TABLE)
    args = ap.parse_args()
    atomic_write(args.out, table_text(entries()))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
