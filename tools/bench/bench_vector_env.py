"""Env-steps per second of the batched environment (gymnasium.make_vec("gtsom_nav/Maze-v0")),
16 envs, cross maze, "ranges" observation, uniform random actions drawn before the clock starts;
against Gymnasium's SyncVectorEnv of 16 MazeEnv (the in-project peer) and, when EnvPool can be
run, EnvPool's MiniGrid pool of the same size.

An env-step is one row of one step() call: a row that is a NEXT_STEP autoreset counts, as it
does in EnvPool's loop (the share of such rows is printed too). Each figure is the best of
--rounds runs of --seconds each.

EnvPool is not a dependency of gtsom-nav. Its part runs in this interpreter when `import envpool`
works here, else in a subprocess with --envpool-python (default: /tmp/envpool-venv/bin/python
when it exists). Set that venv up with:
    python3 -m venv /tmp/envpool-venv && /tmp/envpool-venv/bin/pip install envpool
Usage: python tools/bench/bench_vector_env.py [--num-envs 16] [--seconds 2] [--rounds 5]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

ENVPOOL_VENV_PYTHON = "/tmp/envpool-venv/bin/python"
ENVPOOL_TASK = "MiniGrid-Empty-8x8-v0"

# The timed loop of EnvPool, standalone (it may run in another venv's interpreter).
ENVPOOL_SCRIPT = r"""
import json, sys, time
import numpy as np
import envpool
task, n, seconds, rounds = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
out = {"version": envpool.__version__, "task": task, "runs": {}}
for threads in sorted({1, 2, n} & set(range(1, n + 1))):
    env = envpool.make_gymnasium(task, num_envs=n, batch_size=n, num_threads=threads, seed=0)
    acts = np.random.default_rng(0).integers(0, env.action_space.n, size=(1024, n)).astype(np.int32)
    env.reset()
    best = 0.0
    for _ in range(rounds):
        steps, t0 = 0, time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            for a in acts:
                env.step(a)
            steps += len(acts) * n
        best = max(best, steps / (time.perf_counter() - t0))
    out["runs"][threads] = best
    env.close()
print(json.dumps(out))
"""


def timed(step, acts: np.ndarray, n: int, seconds: float, rounds: int) -> float:
    """Best env-steps/s of `rounds` runs of `step` over `acts` (cycled) for `seconds` each."""
    best = 0.0
    for _ in range(rounds):
        steps, t0 = 0, time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            for a in acts:
                step(a)
            steps += len(acts) * n
        best = max(best, steps / (time.perf_counter() - t0))
    return best


def autoreset_share(env, acts: np.ndarray) -> float:
    """Share of rows that were NEXT_STEP autoresets over one untimed pass of `acts`."""
    env.reset(seed=1)
    done = np.zeros(env.num_envs, bool)
    resets = 0
    for a in acts:
        resets += int(done.sum())
        _, _, term, trunc, _ = env.step(a)
        done = term | trunc
    return resets / acts.size


def run_envpool(args) -> dict | None:
    cmd = [sys.executable]
    try:
        import envpool  # noqa: F401
    except ImportError:
        python = args.envpool_python or (
            ENVPOOL_VENV_PYTHON if os.path.exists(ENVPOOL_VENV_PYTHON) else None
        )
        if python is None:
            return None
        cmd = [python]
    cmd += [
        "-c",
        ENVPOOL_SCRIPT,
        ENVPOOL_TASK,
        str(args.num_envs),
        str(args.seconds),
        str(args.rounds),
    ]
    res = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if res.returncode != 0:
        print(f"  EnvPool failed to run ({cmd[0]}):\n{res.stderr.strip()[-800:]}")
        return None
    return json.loads(res.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--num-envs", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=2.0)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--envpool-python", default=None, help="an interpreter that has envpool")
    ap.add_argument("--skip-sync", action="store_true", help="skip the SyncVectorEnv peer")
    args = ap.parse_args()
    n = args.num_envs

    import gymnasium

    import gtsom_nav  # noqa: F401 (registers the environments)
    from gtsom_nav.envs.vector import MazeVectorEnv

    acts = np.random.default_rng(7).integers(0, 3, size=(1024, n))
    print(f"load average: {os.getloadavg()[0]:.2f} (1 min), {os.cpu_count()} cores")
    print(
        f"{n} envs, cross maze, 'ranges' observation, uniform random actions; "
        f"best of {args.rounds} x {args.seconds:g} s"
    )
    figures = {}
    for threads in (1, 2, 0):
        env = MazeVectorEnv(num_envs=n, threads=threads)
        env.reset(seed=0)
        rate = timed(env.step, acts, n, args.seconds, args.rounds)
        label = f"MazeVectorEnv threads={threads or 'auto'} ({env.num_threads})"
        figures[label] = rate
        print(f"  {label:<44} {rate:>12,.0f} env-steps/s  {1e6 * n / rate:6.1f} us/step()")
    share = autoreset_share(MazeVectorEnv(num_envs=n), acts)
    print(f"  (rows that were autoresets: {100 * share:.1f}%)")
    best_gtsom = max(figures.values())

    if not args.skip_sync:
        sync = gymnasium.make_vec("gtsom_nav/Maze-v0", num_envs=n, vectorization_mode="sync")
        sync.reset(seed=0)
        rate = timed(sync.step, acts, n, args.seconds / 2, max(1, args.rounds // 2))
        print(
            f"  {'SyncVectorEnv of MazeEnv':<44} {rate:>12,.0f} env-steps/s  "
            f"(batched: {best_gtsom / rate:.1f}x)"
        )

    ep = run_envpool(args)
    if ep is None:
        print("  EnvPool: not importable here and no --envpool-python: not measured")
        return
    for threads, rate in ep["runs"].items():
        print(
            f"  {'EnvPool ' + ep['version'] + ' ' + ep['task'] + ' threads=' + str(threads):<44} "
            f"{rate:>12,.0f} env-steps/s"
        )
    best_ep = max(ep["runs"].values())
    print(f"  gtsom best / EnvPool best: {best_gtsom / best_ep:.2f}x")


if __name__ == "__main__":
    main()
