"""Gymnasium environments of gtsom-nav: ``gtsom_nav/Maze-v0``
(:class:`~gtsom_nav.envs.maze.MazeEnv`; its batched form for ``gymnasium.make_vec``,
:class:`~gtsom_nav.envs.vector.MazeVectorEnv`), registered by :func:`register_envs` (which
``import gtsom_nav`` calls)."""

from __future__ import annotations

__all__ = ["MAZE_ENV_ID", "register_envs"]

#: The id of :class:`~gtsom_nav.envs.maze.MazeEnv` in Gymnasium's registry.
MAZE_ENV_ID = "gtsom_nav/Maze-v0"


def register_envs() -> None:
    """Register the environments with Gymnasium (idempotent). The environment classes load
    when ``gymnasium.make`` first builds one."""
    import gymnasium

    if MAZE_ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=MAZE_ENV_ID,
            entry_point="gtsom_nav.envs.maze:MazeEnv",
            # make_vec's default (and "vector_entry_point") mode: N worlds in one C++ call.
            vector_entry_point="gtsom_nav.envs.vector:MazeVectorEnv",
        )
