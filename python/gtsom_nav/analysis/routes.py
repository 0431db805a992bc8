"""The fewest actions from a start to the goal: a breadth-first search over the robot's action
lattice, exact for the world's action model (docs/design.md, "The world").

The robot turns in place by ``turn_angle`` or drives ``forward_step`` along its heading, so from
a start pose it can only ever stand on a lattice: positions the start plus whole forward steps
along the headings it can face. A breadth-first search over (position, heading) finds the
fewest actions that reach the goal, each forward move judged as the world judges it:

- the move runs in ``substeps`` equal sub-steps; the goal is tested after each (the robot's
  centre within ``goal_radius`` of the goal ends the episode there);
- a sub-step collides when the robot's circle would sweep into a wall (Box2D's time of impact:
  the centre within ``robot_radius + EDGE_SKIN - TOI_DEPTH`` of a wall somewhere on the
  sub-step's path), or when the sub-step starts within the walls' skin (``robot_radius +
  EDGE_SKIN``: Box2D finds that contact at the start of the next step); a move that ends within
  the skin collides too. A collision during a sub-step wins over that sub-step's goal.

This is a measure, not a planner the agent uses: the ratio of a learnt route's length to it is
the route's efficiency (1.0 is a shortest route). Pure numpy over plain values: the maze comes
as a walls array and start poses (:func:`fewest_actions`), or duck-typed as a
:class:`~gtsom_nav.Maze` with :class:`~gtsom_nav.WorldParams` (:func:`maze_fewest_actions`).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

# A run's routes against these answers (numpy-free, for run summaries): kept here by name too.
from gtsom_nav.analysis.route_lengths import ROUTE_WINDOW, route_ratio, summarize_routes

__all__ = [
    "ROUTE_WINDOW",
    "Route",
    "fewest_actions",
    "maze_fewest_actions",
    "route_ratio",
    "summarize_routes",
]

#: Box2D's skin on every edge (b2_polygonRadius = 2 b2_linearSlop), metres: the world's
#: kContactSkin. A circle within robot_radius + EDGE_SKIN of a wall is in contact.
EDGE_SKIN = 0.01
#: How far into the skin Box2D's time of impact lets a moving circle come before it stops it
#: (b2TimeOfImpact's target separation: total radius - 3 b2_linearSlop), metres.
TOI_DEPTH = 0.015
#: Positions are told apart at this resolution, metres: far below a forward step, far above the
#: rounding of a sum of steps.
POSITION_QUANTUM = 1e-6
#: Most lattice poses one search visits before it refuses (a bound on time and memory).
MAX_POSES = 4_000_000
#: Side of the grid cells that index the walls for the collision tests, metres.
_WALL_CELL = 1.0

#: The actions, as the world numbers them (gtsom_nav.Action).
TURN_LEFT, TURN_RIGHT, FORWARD = 0, 1, 2


@dataclass(frozen=True)
class Route:
    """The fewest actions from one start to the goal, or ``None`` where the lattice of that
    start does not reach it."""

    start_index: int  #: which start of the maze
    actions: tuple[int, ...] | None  #: the actions (0 left, 1 right, 2 forward), in order

    @property
    def length(self) -> int | None:
        """Number of actions, or None when the goal is not reached."""
        return None if self.actions is None else len(self.actions)


class _WallIndex:
    """The walls bucketed by a uniform grid, for the distance from a short path to the walls."""

    def __init__(self, walls: np.ndarray) -> None:
        self.walls = walls
        lo = np.minimum(walls[:, :2], walls[:, 2:])
        hi = np.maximum(walls[:, :2], walls[:, 2:])
        self.origin = lo.min(axis=0)
        cells: dict[tuple[int, int], list[int]] = {}
        c_lo = np.floor((lo - self.origin) / _WALL_CELL).astype(int)
        c_hi = np.floor((hi - self.origin) / _WALL_CELL).astype(int)
        for w in range(len(walls)):
            for cx in range(c_lo[w, 0], c_hi[w, 0] + 1):
                for cy in range(c_lo[w, 1], c_hi[w, 1] + 1):
                    cells.setdefault((cx, cy), []).append(w)
        self.cells = {k: np.asarray(v, dtype=np.intp) for k, v in cells.items()}

    def near(self, x0: float, y0: float, x1: float, y1: float, margin: float) -> np.ndarray:
        """The walls whose cells touch the box around the path from (x0, y0) to (x1, y1)."""
        ox, oy = self.origin
        ax = math.floor((min(x0, x1) - margin - ox) / _WALL_CELL)
        bx = math.floor((max(x0, x1) + margin - ox) / _WALL_CELL)
        ay = math.floor((min(y0, y1) - margin - oy) / _WALL_CELL)
        by = math.floor((max(y0, y1) + margin - oy) / _WALL_CELL)
        found = [
            self.cells[(cx, cy)]
            for cx in range(ax, bx + 1)
            for cy in range(ay, by + 1)
            if (cx, cy) in self.cells
        ]
        if not found:
            return np.empty((0, 4))
        return self.walls[np.unique(np.concatenate(found))]

    def distance(self, x0: float, y0: float, x1: float, y1: float, margin: float) -> float:
        """The least distance from the path (x0, y0)-(x1, y1) to a wall, or ``inf`` where no wall
        is within ``margin`` of the path's box."""
        w = self.near(x0, y0, x1, y1, margin)
        if len(w) == 0:
            return math.inf
        return float(_segment_distances(np.array([x0, y0, x1, y1]), w).min())


def _point_segment(px: np.ndarray, py: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Distance from the points (px, py) to the segments w (N, 4), element by element."""
    ax, ay, bx, by = w[:, 0], w[:, 1], w[:, 2], w[:, 3]
    dx, dy = bx - ax, by - ay
    len2 = dx * dx + dy * dy
    t = np.clip(((px - ax) * dx + (py - ay) * dy) / np.where(len2 > 0, len2, 1.0), 0.0, 1.0)
    return np.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _segment_distances(path: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Distance from the segment ``path`` (x0, y0, x1, y1) to each segment of w (N, 4)."""
    p = np.broadcast_to(path, w.shape)
    d = np.minimum.reduce(
        [
            _point_segment(p[:, 0], p[:, 1], w),
            _point_segment(p[:, 2], p[:, 3], w),
            _point_segment(w[:, 0], w[:, 1], p),
            _point_segment(w[:, 2], w[:, 3], p),
        ]
    )

    # Crossing segments are at distance 0: each one's ends lie on opposite sides of the other.
    def side(ax: Any, ay: Any, bx: Any, by: Any, cx: Any, cy: Any) -> Any:
        return np.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))

    s1 = side(p[:, 0], p[:, 1], p[:, 2], p[:, 3], w[:, 0], w[:, 1])
    s2 = side(p[:, 0], p[:, 1], p[:, 2], p[:, 3], w[:, 2], w[:, 3])
    s3 = side(w[:, 0], w[:, 1], w[:, 2], w[:, 3], p[:, 0], p[:, 1])
    s4 = side(w[:, 0], w[:, 1], w[:, 2], w[:, 3], p[:, 2], p[:, 3])
    crossing = (s1 * s2 < 0) & (s3 * s4 < 0)
    return np.where(crossing, 0.0, d)


def _headings(turn_angle: float) -> int:
    """How many headings the robot can face: 2 pi / turn_angle, which must be whole."""
    if not (math.isfinite(turn_angle) and 0.0 < turn_angle <= math.pi):
        raise ValueError(f"turn_angle must be in (0, pi] radians, got {turn_angle!r}")
    n = round(2.0 * math.pi / turn_angle)
    if abs(n * turn_angle - 2.0 * math.pi) > 1e-9:
        raise ValueError(
            "turn_angle must divide a full turn (2 pi / turn_angle whole) for the robot's poses "
            f"to form a lattice, got {turn_angle!r} rad ({math.degrees(turn_angle):g} deg)"
        )
    return n


def _check_positive(name: str, value: float) -> float:
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return value


def fewest_actions(
    walls: Any,
    starts: Any,
    goal: Sequence[float],
    goal_radius: float,
    *,
    robot_radius: float,
    forward_step: float,
    turn_angle: float = math.pi / 2,
    substeps: int = 2,
    max_poses: int = MAX_POSES,
) -> list[Route]:
    """The shortest route (fewest actions) from each start to the goal.

    ``walls``: an (N, 4) array of segments x1, y1, x2, y2 (metres); ``starts``: a (K, 3) array of
    poses x, y, theta (metres, radians); ``goal``: (x, y), metres; ``goal_radius``, metres. The
    world's action model: ``forward_step`` metres per forward move in ``substeps`` sub-steps,
    turns of ``turn_angle`` radians (it must divide a full turn), a robot of ``robot_radius``
    metres. The search stays within the walls' bounding box grown by a forward step (a route
    out of it and back is not considered). Raises ValueError naming a bad argument, or when a
    search would visit more than ``max_poses`` poses."""
    w = np.asarray(walls, dtype=np.float64)
    if w.ndim != 2 or w.shape[1] != 4 or len(w) == 0 or not np.isfinite(w).all():
        raise ValueError(f"walls must be a non-empty (N, 4) array of finite metres, got {w.shape}")
    s = np.asarray(starts, dtype=np.float64)
    if s.ndim != 2 or s.shape[1] != 3 or len(s) == 0 or not np.isfinite(s).all():
        raise ValueError(f"starts must be a non-empty (K, 3) array of finite poses, got {s.shape}")
    gx, gy = (float(v) for v in goal)
    if not (math.isfinite(gx) and math.isfinite(gy)):
        raise ValueError(f"goal must be a finite (x, y), got {tuple(goal)!r}")
    radius_goal = _check_positive("goal_radius", goal_radius)
    radius = _check_positive("robot_radius", robot_radius)
    step = _check_positive("forward_step", forward_step)
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
        raise ValueError(f"substeps must be an int >= 1, got {substeps!r}")
    n_head = _headings(turn_angle)

    index = _WallIndex(w)
    lo = np.minimum(w[:, :2], w[:, 2:]).min(axis=0) - step
    hi = np.maximum(w[:, :2], w[:, 2:]).max(axis=0) + step
    skin = radius + EDGE_SKIN
    toi = radius + EDGE_SKIN - TOI_DEPTH

    def forward(x: float, y: float, theta: float) -> tuple[str, float, float]:
        """How a forward move from (x, y) facing theta ends: 'goal', 'collision' or 'free', and
        where the robot then stands."""
        dx, dy = step * math.cos(theta) / substeps, step * math.sin(theta) / substeps
        if index.distance(x, y, x + substeps * dx, y + substeps * dy, skin) >= skin:
            # No wall within the skin of the whole move: only the goal can end it.
            for k in range(1, substeps + 1):
                if math.hypot(x + k * dx - gx, y + k * dy - gy) <= radius_goal:
                    return "goal", x + k * dx, y + k * dy
            return "free", x + substeps * dx, y + substeps * dy
        px, py = x, y
        for k in range(1, substeps + 1):
            qx, qy = x + k * dx, y + k * dy
            if k > 1 and index.distance(px, py, px, py, skin) < skin:
                return "collision", px, py
            if index.distance(px, py, qx, qy, skin) <= toi:
                return "collision", px, py
            if math.hypot(qx - gx, qy - gy) <= radius_goal:
                return "goal", qx, qy
            px, py = qx, qy
        if index.distance(px, py, px, py, skin) < skin:
            return "collision", px, py
        return "free", px, py

    routes = []
    for i, (sx, sy, st) in enumerate(s):
        routes.append(
            Route(
                i,
                _search(sx, sy, st, turn_angle, n_head, forward, lo, hi, max_poses, f"start {i}"),
            )
        )
    return routes


def _search(
    sx: float,
    sy: float,
    st: float,
    turn_angle: float,
    n_head: int,
    forward: Callable[[float, float, float], tuple[str, float, float]],
    lo: np.ndarray,
    hi: np.ndarray,
    max_poses: int,
    what: str,
) -> tuple[int, ...] | None:
    """Breadth-first search from one start; the actions of a shortest route, or None."""
    q = POSITION_QUANTUM

    def key(x: float, y: float, h: int) -> tuple[int, int, int]:
        return (round(x / q), round(y / q), h)

    start = key(sx, sy, 0)
    parent: dict[tuple[int, int, int], tuple[tuple[int, int, int], int] | None] = {start: None}
    where = {start: (sx, sy)}
    frontier = deque([start])
    while frontier:
        node = frontier.popleft()
        x, y = where[node]
        h = node[2]
        for action in (FORWARD, TURN_LEFT, TURN_RIGHT):
            if action == FORWARD:
                outcome, nx, ny = forward(x, y, st + h * turn_angle)
                if outcome == "collision":
                    continue
                if outcome == "goal":
                    actions = [FORWARD]
                    back = parent[node]
                    while back is not None:
                        node, a = back
                        actions.append(a)
                        back = parent[node]
                    return tuple(reversed(actions))
                if not (lo[0] <= nx <= hi[0] and lo[1] <= ny <= hi[1]):
                    continue
                nh = h
            else:
                nx, ny = x, y
                nh = (h + (1 if action == TURN_LEFT else -1)) % n_head
            nxt = key(nx, ny, nh)
            if nxt in parent:
                continue
            if len(parent) >= max_poses:
                raise ValueError(
                    f"fewest_actions: the search from {what} visited more than {max_poses} "
                    "poses without reaching the goal (raise max_poses for a larger maze)"
                )
            parent[nxt] = (node, action)
            where[nxt] = (nx, ny)
            frontier.append(nxt)
    return None


def maze_fewest_actions(maze: Any, world_params: Any) -> list[Route]:
    """:func:`fewest_actions` for a :class:`~gtsom_nav.Maze` and the action model of a
    :class:`~gtsom_nav.WorldParams` (duck-typed: no gtsom_nav class is imported): the
    goal radius is the params' ``goal_radius``, or the maze's when that is 0, as the world
    takes it."""
    goal = maze.goal
    goal_radius = world_params.goal_radius if world_params.goal_radius > 0 else goal.radius
    starts = np.array([[p.x, p.y, p.theta] for p in maze.starts])
    return fewest_actions(
        maze.walls_array(),
        starts,
        (goal.x, goal.y),
        goal_radius,
        robot_radius=world_params.robot_radius,
        forward_step=world_params.forward_step,
        turn_angle=world_params.turn_angle,
        substeps=world_params.substeps,
    )
