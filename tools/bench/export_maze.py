"""Write a maze (a built-in or packaged name, or any spec gtsom_nav.io.mazes.load_maze reads) as
plain text for the C++ benchmarks that cannot read a ROS map themselves (bench_building).

Usage: python tools/bench/export_maze.py faculty /tmp/faculty.maze

Format (floats as C99 hex, exact): a line "name <name>", "hash <content hash, hex>",
"goal x y radius", "starts n" then n lines "x y theta", "walls n" then n lines "ax ay bx by".
"""

from __future__ import annotations

import sys

from gtsom_nav.io.mazes import load_maze


def main(argv: list[str]) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    maze = load_maze(argv[1])
    lines = [f"name {maze.name}", f"hash {maze.content_hash:016x}"]
    g = maze.goal
    lines.append(f"goal {g.x.hex()} {g.y.hex()} {g.radius.hex()}")
    lines.append(f"starts {len(maze.starts)}")
    lines += [f"{s.x.hex()} {s.y.hex()} {s.theta.hex()}" for s in maze.starts]
    lines.append(f"walls {len(maze.walls)}")
    for w in maze.walls:
        ax, ay = w.a
        bx, by = w.b
        lines.append(f"{float(ax).hex()} {float(ay).hex()} {float(bx).hex()} {float(by).hex()}")
    with open(argv[2], "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
