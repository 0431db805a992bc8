"""An animated GIF of one episode (``gtsom-nav render``).

Each frame shows, left, the maze with the robot and its rays (true pose) and the mapper's
estimate (a cross); right, the occupancy grid as it has grown so far; below, the step, the
action, the GTSOM winner and its group, the Markov state and the reward so far.
"""

from __future__ import annotations

import io
import math
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gtsom_nav._core import Agent
from gtsom_nav.analysis.gtsom import group_of_units
from gtsom_nav.io.files import atomic_write
from gtsom_nav.plots.render import render_rgb

__all__ = ["episode_frames", "render_episode"]

_ACTIONS = {-1: "start", 0: "turn left", 1: "turn right", 2: "forward"}


def _grid_image(agent: Agent, height: int):
    from PIL import Image

    grid = agent.mapper.occupancy_grid()
    prob = np.asarray(grid.probability, dtype=float).reshape(grid.height, grid.width)
    # Crop to the maze's bounds (plus half a metre) so both panels share a scale.
    b = agent.maze.bounds
    res = grid.resolution
    c0 = max(0, int((b.min_x - 0.5 - grid.origin_x) / res))
    c1 = min(grid.width, math.ceil((b.max_x + 0.5 - grid.origin_x) / res))
    r0 = max(0, int((b.min_y - 0.5 - grid.origin_y) / res))
    r1 = min(grid.height, math.ceil((b.max_y + 0.5 - grid.origin_y) / res))
    prob = prob[r0:r1, c0:c1]
    pixels = np.round(255.0 * (1.0 - prob)).astype(np.uint8)[::-1]  # row 0 is the lowest y
    img = Image.fromarray(pixels, mode="L").convert("RGB")
    scale = height / img.height
    return img.resize((max(1, round(img.width * scale)), height), Image.Resampling.NEAREST)


def episode_frames(
    agent: Agent,
    width: int = 360,
    max_frames: int = 400,
    progress: Callable[[int, int], None] | None = None,
) -> list:
    """Run one episode of ``agent`` step by step; return its frames (PIL images).
    ``progress(frames drawn, at most)`` is called after each frame and once at the end."""
    from PIL import Image, ImageDraw

    frames: list = []
    limit = min(max_frames, int(getattr(agent.world.params, "max_steps", max_frames)) + 1)
    agent.begin_episode()
    total = 0.0
    info = {"action": -1, "reward": 0.0, "step": 0}
    while True:
        world_img = Image.fromarray(render_rgb(agent.world, width=width))
        draw = ImageDraw.Draw(world_img)
        maze = agent.maze
        b = maze.bounds
        scale = (width - 24) / max(b.max_x - b.min_x, 1e-6)
        est = agent.mapper.pose
        ex = 12 + (est.x - b.min_x) * scale
        ey = world_img.height - 12 - (est.y - b.min_y) * scale
        r = 5
        draw.line([(ex - r, ey - r), (ex + r, ey + r)], fill=(230, 120, 0), width=2)
        draw.line([(ex - r, ey + r), (ex + r, ey - r)], fill=(230, 120, 0), width=2)
        draw.line(
            [(ex, ey), (ex + 2 * r * math.cos(est.theta), ey - 2 * r * math.sin(est.theta))],
            fill=(230, 120, 0),
            width=1,
        )
        grid_img = _grid_image(agent, world_img.height)
        frame = Image.new(
            "RGB", (world_img.width + grid_img.width + 8, world_img.height + 34), (255, 255, 255)
        )
        frame.paste(world_img, (0, 0))
        frame.paste(grid_img, (world_img.width + 8, 0))
        gtsom = agent.gtsom
        groups = group_of_units(gtsom)
        winner = int(info.get("winner", -1))
        text = (
            f"episode {len(agent.history) + (1 if agent.in_episode else 0)}  step {info['step']}  "
            f"{_ACTIONS[int(info['action'])]}  reward {total:.0f}  winner {winner} "
            f"(group {groups.get(winner, -1) + 1})  state {info.get('state', -1)}  "
            f"{gtsom.n_units} units"
        )
        ImageDraw.Draw(frame).text((6, world_img.height + 10), text, fill=(0, 0, 0))
        frames.append(frame)
        if progress is not None:
            progress(min(len(frames), limit), limit)
        if not agent.in_episode or len(frames) >= max_frames:
            break
        s = agent.step()
        total += s.reward
        info = {
            "action": s.action,
            "reward": s.reward,
            "step": s.episode_step,
            "winner": s.winner,
            "state": s.state,
        }
    while agent.in_episode:  # past max_frames: finish the episode without drawing
        agent.step()
    if progress is not None:
        progress(limit, limit)
    return frames


def render_episode(
    agent: Agent,
    out: str | os.PathLike[str],
    *,
    fps: int = 8,
    progress: Callable[[int, int], None] | None = None,
) -> Path:
    """Animate the next episode of ``agent`` (it runs it) as a GIF at ``out``, written
    atomically; returns its path. ``progress``: as :func:`episode_frames`."""
    frames = episode_frames(agent, progress=progress)
    buf = io.BytesIO()
    frames[0].save(
        buf,
        format="GIF",
        save_all=True,
        append_images=frames[1:],
        duration=round(1000 / fps),
        loop=0,
    )
    atomic_write(out, buf.getvalue())
    return Path(out)
