"""World steps per second through Python, cross maze, 16 rays, uniform random actions:
`World.step` one call at a time, `World.rollout` over a batch (C++ loop, GIL released), and
the Gymnasium env `gtsom_nav/Maze-v0`. The C++ figure is tools/bench/bench_world.cpp.
With a maze name (`faculty`: the packaged building, 6,486 walls), the same on that maze with
the world of its preset when there is one (faculty: 181 rays over 180 degrees, 20 m), uniform
random actions from the maze's starts (the bar: <= 20 us a step on a real building's map).
Usage: python tools/bench/bench_world.py [steps] [maze]"""

from __future__ import annotations

import sys
import time

import gymnasium
import numpy as np

import gtsom_nav
from gtsom_nav import Config, World, WorldParams, load_maze


def best_of(fn, rounds: int = 3) -> float:
    """Best wall time of `rounds` calls, seconds."""
    best = float("inf")
    for _ in range(rounds):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main(steps: int = 100_000, maze: str = "cross") -> None:
    actions = np.random.default_rng(7).integers(0, 3, size=steps)
    sensors = [WorldParams()]
    if maze in Config.presets():  # the maze's own world (faculty: the real scanner) too
        sensors.append(Config.preset(maze).world)
    for params in sensors:
        bench_sensor(actions, maze, params)


def bench_sensor(actions: np.ndarray, maze: str, params: WorldParams) -> None:
    steps = len(actions)
    world = World(load_maze(maze), params, seed=1)

    def by_step():
        for a in actions.tolist():
            if world.step(a).outcome != gtsom_nav.Outcome.running:
                world.reset()

    def by_rollout():
        world.rollout(actions, auto_reset=True)

    env = gymnasium.make("gtsom_nav/Maze-v0", maze=maze, params=params.to_dict())
    env.reset(seed=1)

    def by_env():
        for a in actions.tolist():
            _, _, term, trunc, _ = env.step(a)
            if term or trunc:
                env.reset()

    print(
        f"World from Python, {maze} maze ({len(world.maze.walls)} walls), {params.n_rays} rays "
        f"over {np.degrees(params.fov):.0f} degrees to {params.range_max:g} m, uniform random "
        f"actions, {steps} steps"
    )
    for name, fn in (
        ("World.step", by_step),
        ("World.rollout", by_rollout),
        ("env.step (gymnasium.make)", by_env),
    ):
        t = best_of(fn)
        print(f"  {name:<28} {steps / t:>10.0f} steps/s  {1e6 * t / steps:7.2f} us/step")


if __name__ == "__main__":
    main(
        int(sys.argv[1]) if len(sys.argv) > 1 else 100_000,
        sys.argv[2] if len(sys.argv) > 2 else "cross",
    )
