"""Regenerate the built-in building maps (python/gtsom_nav/io/maps/) from MRPT's datasets.

``faculty``: MRPT's ``malaga-cs-fac-building.simplemap.gz`` (Debian's mrpt-common: 99 poses and
SICK scans of a faculty building of the University of Malaga), inserted into MRPT's occupancy
grid at 0.1 m (``gtsom_nav.io.rawlog.simplemap_to_occupancy_grid``) and written as a ROS map
(YAML + PNG) with ``unknown_is_wall: true`` and a task that crosses the building from the west
wing to the east wing, south of the courtyard (about 30 m as the crow flies). A test checks
that this script reproduces the shipped files byte for byte.

Usage: python tools/make_building_maps.py [--datasets DIR] [--out DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gtsom_nav.io.rawlog import simplemap_to_occupancy_grid
from gtsom_nav.io.ros_map import write_ros_map

DATASETS = Path("/usr/share/mrpt/datasets")
OUT = Path(__file__).resolve().parents[1] / "python" / "gtsom_nav" / "io" / "maps"
#: The faculty's task, world frame of the simplemap (metres, radians).
FACULTY_STARTS = [(-22.0, -10.0, 0.0)]
FACULTY_GOAL = (8.0, -14.0, 1.0)


def make_faculty(datasets: Path, out: Path) -> Path:
    grid = simplemap_to_occupancy_grid(datasets / "malaga-cs-fac-building.simplemap.gz", 0.1)
    yaml_path = out / "faculty.yaml"
    write_ros_map(
        grid,
        yaml_path,
        starts=FACULTY_STARTS,
        goal=FACULTY_GOAL,
        image_format="png",
        unknown_is_wall=True,
    )
    return yaml_path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--datasets", type=Path, default=DATASETS)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    print(make_faculty(args.datasets, args.out))


if __name__ == "__main__":
    main()
