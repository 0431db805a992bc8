"""Regenerate the packaged ``faculty`` maze (python/gtsom_nav/data/mazes/faculty.yaml + .png)
from MRPT's ``malaga-cs-fac-building.simplemap.gz`` (Debian's mrpt-common: 99 poses + laser
scans of the Malaga computer science faculty building); tests/python/test_buildings.py checks
that it gives the shipped files byte for byte.

    .venv/bin/python tools/make_faculty_map.py [--simplemap PATH] [--out DIR]

Through ``gtsom_nav.io.rawlog.simplemap_to_occupancy_grid`` and ``gtsom_nav.io.ros_map.
write_ros_map``. Steps: every scan
inserted at its pose into MRPT's occupancy grid at 0.1 m per cell (RESOLUTION: a door of 0.8 m
is 8 cells, the robot's 0.15 m radius 1.5; 0.05 m quadruples the image for nothing the 0.5 m
steps of the robot resolve); the grid cropped to its observed cells plus a 1 m margin of
unknown; written as a trinary map_server map (a PNG: 22 KB where a PGM is 860 KB); then the
task and the building keys appended to the YAML (ros_map's docstring): unknown is wall, a
free-space opening of the robot's radius, only the free space connected to a start.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

SIMPLEMAP = "/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz"
RESOLUTION = 0.10  # metres per pixel
MARGIN = 1.0  # metres of unknown kept around the observed cells
OUT = Path(__file__).resolve().parents[1] / "python" / "gtsom_nav" / "data" / "mazes"
# The task: starts in the west hall (facing east) and north of the central block (facing
# south), the goal down the south corridor, 40-50 m away (straight line: 41 and 45 m)
# (docs/results.md, "Real building: the faculty").
STARTS = [[-20.0, -5.0, 0.0], [0.0, 8.0, -1.5707963267948966]]
GOAL = [7.0, -36.0]
BUILDING_KEYS = "unknown_is_wall: true\nfree_opening: 0.15\nreachable_only: true\n"


def make_faculty(simplemap: str | Path, out: Path) -> Path:
    """Write faculty.yaml and faculty.png into ``out``; returns the YAML's path."""
    from gtsom_nav import OccupancyGrid
    from gtsom_nav.io.rawlog import simplemap_to_occupancy_grid
    from gtsom_nav.io.ros_map import write_ros_map

    grid = simplemap_to_occupancy_grid(simplemap, resolution=RESOLUTION)
    prob = np.asarray(grid.probability)  # row 0 at the lowest y
    rows = np.nonzero((prob != 0.5).any(axis=1))[0]
    cols = np.nonzero((prob != 0.5).any(axis=0))[0]
    m = round(MARGIN / RESOLUTION)
    r0, r1 = max(rows[0] - m, 0), min(rows[-1] + m + 1, prob.shape[0])
    c0, c1 = max(cols[0] - m, 0), min(cols[-1] + m + 1, prob.shape[1])
    cropped = OccupancyGrid(
        np.ascontiguousarray(prob[r0:r1, c0:c1]),
        grid.resolution,
        (grid.origin_x + c0 * grid.resolution, grid.origin_y + r0 * grid.resolution),
    )
    out.mkdir(parents=True, exist_ok=True)
    yaml_path = out / "faculty.yaml"
    write_ros_map(cropped, yaml_path, starts=STARTS, goal=GOAL, image_format="png")
    with open(yaml_path, "a", encoding="utf-8") as f:
        f.write(BUILDING_KEYS)
    print(f"{yaml_path}: {c1 - c0} x {r1 - r0} pixels of {RESOLUTION} m")
    return yaml_path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--simplemap", default=SIMPLEMAP)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    make_faculty(args.simplemap, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
