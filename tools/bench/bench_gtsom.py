"""Steps per second of the GTSOM network through Python, at about 20, 100 and 500 units:
`step` one call at a time, and `step_many` over a batch. Same seeded 16-sensor random walk
as tools/bench/bench_gtsom.cpp. Usage: python tools/bench/bench_gtsom.py [steps]"""

from __future__ import annotations

import sys
import time

import numpy as np

from gtsom_nav import Gtsom, GtsomParams, StimulusMode


def random_walk(steps: int, dim: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.clip(0.5 + np.cumsum(rng.normal(0.0, 0.05, (steps, dim)), axis=0), 0.0, 1.0)


def grown(target: int, stimulus: StimulusMode) -> Gtsom:
    params = GtsomParams(
        max_units=target,
        habituation_threshold=1.0,  # grow quickly to the target size
        activity_threshold=0.999,
        removal_habituation=1.0,
        stimulus=stimulus,
    )
    net = Gtsom(16, params)
    for x in random_walk(200_000, 16, 1):
        if net.n_units >= target:
            break
        net.step(x)
    return net


def main(steps: int = 200_000) -> None:
    xs = random_walk(steps, 16, 2)
    print(f"GTSOM from Python, 16 inputs (z: 32), {steps} timed steps per size")
    print(f"{'stimulus':<22} {'units':>6} {'step() steps/s':>16} {'step_many steps/s':>18}")
    for stimulus in (StimulusMode.all_units, StimulusMode.winner_and_neighbours):
        for target in (20, 100, 500):
            one, batch = grown(target, stimulus), grown(target, stimulus)
            step = one.step
            t0 = time.perf_counter()
            for x in xs:
                step(x)
            t_one = time.perf_counter() - t0
            t0 = time.perf_counter()
            batch.step_many(xs)
            t_many = time.perf_counter() - t0
            paper = stimulus == StimulusMode.all_units
            name = "all units (paper)" if paper else "winner+neighbours"
            print(f"{name:<22} {one.n_units:>6} {steps / t_one:>16.0f} {steps / t_many:>18.0f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200_000)
