"""Gymnasium environments of gtsom-nav: ``gtsom_nav/Maze-v0``
(:class:`~gtsom_nav.envs.maze.MazeEnv`; its batched form for ``gymnasium.make_vec``,
:class:`~gtsom_nav.envs.vector.MazeVectorEnv`), registered by :func:`register_envs`.

``import gtsom_nav`` calls :func:`register_envs_when_imported`: the environments are
registered at once if Gymnasium is loaded, else the moment it is first imported. So ``import
gtsom_nav; import gymnasium; gymnasium.make("gtsom_nav/Maze-v0")`` works without
``import gtsom_nav`` paying for Gymnasium (and numpy, ~0.15 s) when it is not used, as in
``gtsom-nav run``. (Gymnasium >= 1.0 loads no plugins itself.)
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import sys
from collections.abc import Sequence
from types import ModuleType

__all__ = ["MAZE_ENV_ID", "register_envs", "register_envs_when_imported"]

#: The id of :class:`~gtsom_nav.envs.maze.MazeEnv` in Gymnasium's registry.
MAZE_ENV_ID = "gtsom_nav/Maze-v0"


def register_envs() -> None:
    """Register the environments with Gymnasium (idempotent), importing it. The environment
    classes load when ``gymnasium.make`` first builds one."""
    import gymnasium

    if MAZE_ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=MAZE_ENV_ID,
            entry_point="gtsom_nav.envs.maze:MazeEnv",
            # make_vec's default (and "vector_entry_point") mode: N worlds in one C++ call.
            vector_entry_point="gtsom_nav.envs.vector:MazeVectorEnv",
        )


class _RegisterOnImport(importlib.abc.MetaPathFinder):
    """A finder on ``sys.meta_path`` that finds nothing itself: when ``gymnasium`` is about to
    be imported, it asks the other finders for Gymnasium's spec and has its loader call
    :func:`register_envs` once Gymnasium has run (then it leaves ``sys.meta_path``)."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname != "gymnasium":
            return None
        spec = None
        for finder in sys.meta_path:  # the finders after this one, as the import would
            find = getattr(finder, "find_spec", None)
            if finder is not self and find is not None:
                spec = find(fullname, path, target)
                if spec is not None:
                    break
        loader = spec.loader if spec is not None else None
        if loader is None or not hasattr(loader, "exec_module"):
            return spec  # not found, or a loader we do not know: no registration on import
        exec_module = loader.exec_module

        def exec_then_register(module: ModuleType) -> None:
            exec_module(module)
            _remove_hook()
            register_envs()

        loader.exec_module = exec_then_register
        return spec


_HOOK = _RegisterOnImport()


def _remove_hook() -> None:
    if _HOOK in sys.meta_path:
        sys.meta_path.remove(_HOOK)


def register_envs_when_imported() -> None:
    """Register the environments now if Gymnasium is loaded, else as soon as it is imported
    (idempotent). What ``import gtsom_nav`` calls."""
    if "gymnasium" in sys.modules:
        register_envs()
    elif _HOOK not in sys.meta_path:
        sys.meta_path.insert(0, _HOOK)
