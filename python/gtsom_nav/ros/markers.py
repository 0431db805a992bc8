"""The node's /gtsom_nav/markers: where each GTSOM unit won, a colour per group (the paper's
figure 4), as a visualization_msgs/MarkerArray (rclpy imported when one is made)."""

from __future__ import annotations

import colorsys
from collections import deque
from typing import Any

__all__ = ["Wins", "rgb"]


class Wins:
    """Where each GTSOM unit won (the mapper's estimates, the last WINS_KEPT per unit): the
    markers of the paper's figure 4, a colour per group."""

    WINS_KEPT = 200

    def __init__(self) -> None:
        self.places: dict[int, deque] = {}

    def add(self, unit: int, pose: tuple) -> None:
        self.places.setdefault(int(unit), deque(maxlen=self.WINS_KEPT)).append(pose[:2])

    def markers(self, agent: Any, stamp: int, build: dict[str, Any]) -> Any:
        from geometry_msgs.msg import Point
        from std_msgs.msg import ColorRGBA
        from visualization_msgs.msg import Marker, MarkerArray

        from gtsom_nav.analysis.gtsom import group_of_units

        groups = group_of_units(agent.gtsom)
        live = {u: p for u, p in self.places.items() if u in groups}
        self.places = {u: self.places[u] for u in live}
        marker = Marker(header=build["header"](stamp, "map"), ns="gtsom_nav/wins", id=0)
        marker.type = Marker.POINTS
        marker.action = Marker.ADD
        marker.pose.orientation.w = 1.0
        marker.scale.x = marker.scale.y = 0.05
        for unit, places in sorted(live.items()):
            hue = (groups[unit] * 0.618034) % 1.0  # golden-ratio hues: neighbours differ
            r, g, b = rgb(hue)
            for x, y in places:
                marker.points.append(Point(x=float(x), y=float(y), z=0.0))
                marker.colors.append(ColorRGBA(r=r, g=g, b=b, a=1.0))
        return MarkerArray(markers=[marker])


def rgb(hue: float) -> tuple[float, float, float]:
    """A bright colour of ``hue`` (in [0, 1))."""
    r, g, b = colorsys.hsv_to_rgb(hue, 0.8, 0.9)
    return (r, g, b)
