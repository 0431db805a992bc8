"""Off-screen pictures of a maze world: walls, goal, robot, heading and range rays.

Drawn with Pillow into memory, so no display is needed. :func:`render_rgb` returns a
``uint8`` array of shape (height, width, 3), which is what Gymnasium's ``rgb_array`` mode wants.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["render_rgb"]

BACKGROUND = (250, 250, 247)
WALL = (30, 30, 30)
GOAL = (40, 170, 70)
ROBOT = (40, 90, 200)
HEADING = (255, 255, 255)
RAY_HIT = (220, 60, 50)
RAY_NONE = (190, 190, 190)
START = (160, 160, 220)


def render_rgb(world, width: int = 480, margin_px: int = 12, show_rays: bool = True):
    """A picture of ``world`` (a :class:`gtsom_nav.World`) at its latest step.

    ``width`` is the image width in pixels (>= 32); the height follows the maze's aspect ratio.
    Rays that hit a wall are red, rays with no echo grey; the goal is the green disc of the
    goal radius; start poses are small lilac marks.
    """
    from PIL import Image, ImageDraw

    width = int(width)
    if width < 32:
        raise ValueError(f"width must be >= 32 pixels, got {width}")
    maze = world.maze
    b = maze.bounds
    span_x = max(b.max_x - b.min_x, 1e-6)
    span_y = max(b.max_y - b.min_y, 1e-6)
    scale = (width - 2 * margin_px) / span_x  # pixels per metre
    height = max(32, round(span_y * scale) + 2 * margin_px)

    def px(x: float, y: float) -> tuple[float, float]:
        # World y grows upward, image rows grow downward.
        return margin_px + (x - b.min_x) * scale, height - margin_px - (y - b.min_y) * scale

    img = Image.new("RGB", (width, height), BACKGROUND)
    draw = ImageDraw.Draw(img)
    line_w = max(1, round(0.04 * scale))

    g = maze.goal
    gr = world.goal_radius * scale
    gx, gy = px(g.x, g.y)
    draw.ellipse([gx - gr, gy - gr, gx + gr, gy + gr], fill=GOAL)

    for s in maze.starts:
        sx, sy = px(s.x, s.y)
        r = max(2.0, 0.06 * scale)
        draw.ellipse([sx - r, sy - r, sx + r, sy + r], outline=START, width=1)

    for x1, y1, x2, y2 in maze.walls_array():
        draw.line([px(x1, y1), px(x2, y2)], fill=WALL, width=line_w)

    step = world.last_step
    pose = step.true_pose
    rx, ry = px(pose.x, pose.y)
    if show_rays:
        scan = step.scan
        for angle, dist in zip(scan.angles(), scan.ranges):
            a = pose.theta + angle
            end = px(pose.x + dist * math.cos(a), pose.y + dist * math.sin(a))
            colour = RAY_NONE if dist >= scan.range_max else RAY_HIT
            draw.line([(rx, ry), end], fill=colour, width=1)
    rr = world.params.robot_radius * scale
    draw.ellipse([rx - rr, ry - rr, rx + rr, ry + rr], fill=ROBOT)
    hx, hy = px(
        pose.x + world.params.robot_radius * math.cos(pose.theta),
        pose.y + world.params.robot_radius * math.sin(pose.theta),
    )
    draw.line([(rx, ry), (hx, hy)], fill=HEADING, width=max(1, round(0.03 * scale)))
    return np.asarray(img, dtype=np.uint8).copy()
