"""Cold start of ``gtsom-nav run``: wall time from a fresh interpreter to a finished run folder.

1. ``python -m gtsom_nav run --quiet --out DIR`` (150 episodes, the default config, three figures,
   checkpoints) in fresh processes: wall time around the subprocess, interpreter start included.
2. ``python -c "import gtsom_nav"`` in fresh processes, and ``python -c pass`` (the interpreter
   alone) and the C++ extension alone (loaded by file in a fresh process: the MRPT libraries).
3. One run in a fresh process, in-process timers: where its time goes (imports, episodes,
   evaluations, persistence, waiting for the figure imports, each figure).

Best and median of ``--repeat`` rounds each: the machine is shared, take the best on a quiet one
(check ``uptime``). Usage: python tools/bench/bench_cold_start.py [--repeat N] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: The in-process breakdown, run in a fresh interpreter (so that its imports are cold). It wraps
#: the functions a run calls with timers and prints a JSON dict of seconds.
BREAKDOWN = r"""
import json, sys, time
t0 = time.perf_counter()
import gtsom_nav
t_import = time.perf_counter() - t0
t = time.perf_counter()
import gtsom_nav.cli
t_cli = time.perf_counter() - t
from gtsom_nav.experiments import run as run_mod
from gtsom_nav.io import files

spent = {"episodes": 0.0, "evaluations": 0.0, "checkpoint_bytes": 0.0, "atomic_writes": 0.0,
         "csv_appends": 0.0, "figure_import_wait": 0.0}

def timed(key, f):
    def wrapper(*a, **kw):
        t = time.perf_counter()
        try:
            return f(*a, **kw)
        finally:
            spent[key] = spent.get(key, 0.0) + time.perf_counter() - t
    return wrapper

gtsom_nav.Agent.run_episode = timed("episodes", gtsom_nav.Agent.run_episode)
gtsom_nav.Agent.to_bytes = timed("checkpoint_bytes", gtsom_nav.Agent.to_bytes)
from gtsom_nav.experiments import evaluations as evaluations_mod
evaluations_mod.Evaluations._evaluate = timed("evaluations", evaluations_mod.Evaluations._evaluate)
run_mod.atomic_write = timed("atomic_writes", run_mod.atomic_write)
# (Guarded: older code, measured with this script too, has neither.)
if hasattr(files, "LineAppender"):
    files.LineAppender.append = timed("csv_appends", files.LineAppender.append)
if hasattr(run_mod, "_preload_figures"):
    preload = run_mod._preload_figures
    def preload_timed():
        thread = preload()
        thread.join = timed("figure_import_wait", thread.join)
        return thread
    run_mod._preload_figures = preload_timed

t = time.perf_counter()
result = run_mod.run_experiment(gtsom_nav.Config(), sys.argv[1])
t_run = time.perf_counter() - t
out = {"import_gtsom_nav": t_import, "import_cli": t_cli, "run_experiment": t_run,
       "loop_wall": result.summary["wall_time_s"], **spent}
print(json.dumps(out))
"""


def timed_process(argv: list[str], env: dict[str, str]) -> float:
    started = time.perf_counter()
    subprocess.run(argv, check=True, env=env, stdout=subprocess.DEVNULL)
    return time.perf_counter() - started


def best_median(xs: list[float]) -> str:
    return f"best {min(xs):.3f} s, median {statistics.median(xs):.3f} s"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7, help="rounds of each (default 7)")
    ap.add_argument("--keep", metavar="DIR", help="keep the run folders under DIR")
    args = ap.parse_args()
    env = dict(os.environ)
    py = sys.executable
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench-cold-"))
    work.mkdir(parents=True, exist_ok=True)
    import gtsom_nav

    core = next(Path(gtsom_nav.__file__).parent.glob("_core*.so"))
    load_core = (
        "import importlib.util as u, time\n"
        "t = time.perf_counter()\n"
        f"s = u.spec_from_file_location('gtsom_nav._core', {str(core)!r})\n"
        "u.module_from_spec(s)\n"
        "print(time.perf_counter() - t)\n"
    )
    print(f"load average {os.getloadavg()[0]:.2f} (1 min) on {os.cpu_count()} cores; {py}")
    runs, imports, bare, core_s = [], [], [], []
    for i in range(args.repeat):
        out = work / f"run-{i}"
        shutil.rmtree(out, ignore_errors=True)
        runs.append(
            timed_process([py, "-m", "gtsom_nav", "run", "--quiet", "--out", str(out)], env)
        )
        imports.append(timed_process([py, "-c", "import gtsom_nav"], env))
        bare.append(timed_process([py, "-c", "pass"], env))
        text = subprocess.run(
            [py, "-c", load_core], check=True, env=env, capture_output=True, text=True
        ).stdout
        core_s.append(float(text))
    print("cold-process wall time (fresh interpreter each, interpreter start included):")
    print(f"  gtsom-nav run (150 episodes, default config, figures)  {best_median(runs)}")
    print(f"  python -c 'import gtsom_nav'                            {best_median(imports)}")
    print(f"  python -c pass (the interpreter alone)                  {best_median(bare)}")
    print("in-process, in a fresh interpreter:")
    print(f"  the C++ extension alone (dlopen of ~300 libraries)      {best_median(core_s)}")

    breakdowns = []
    for i in range(args.repeat):
        out = work / f"breakdown-{i}"
        shutil.rmtree(out, ignore_errors=True)
        text = subprocess.run(
            [py, "-c", BREAKDOWN, str(out)], check=True, env=env, capture_output=True, text=True
        ).stdout
        breakdowns.append(json.loads(text.strip().splitlines()[-1]))
    b = min(breakdowns, key=lambda d: d["import_gtsom_nav"] + d["run_experiment"])
    persistence = b["checkpoint_bytes"] + b["atomic_writes"] + b["csv_appends"]
    figures = b["run_experiment"] - b["loop_wall"] - b["figure_import_wait"]
    print("  breakdown of the fastest of those runs (seconds):")
    rows = [
        ("import gtsom_nav", b["import_gtsom_nav"]),
        ("import gtsom_nav.cli (the command line's modules)", b["import_cli"]),
        ("run_experiment, in all", b["run_experiment"]),
        ("  the episode loop (wall)", b["loop_wall"]),
        ("    episodes (C++, Agent.run_episode)", b["episodes"]),
        ("    greedy evaluations (C++, on a worker thread)", b["evaluations"]),
        ("    persistence: csv appends + checkpoints + atomic writes", persistence),
        ("      of which Agent.to_bytes", b["checkpoint_bytes"]),
        ("      of which csv appends (a line per episode)", b["csv_appends"]),
        ("  waiting for the figure imports (matplotlib, on a thread)", b["figure_import_wait"]),
        ("  after the loop: summary, figures (3 PNGs)", figures),
    ]
    for name, value in rows:
        print(f"    {name:<62} {value:7.3f}")
    print(f"(run folders in {work})" if args.keep else "")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
