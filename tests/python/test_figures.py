"""draw_figures: the figures of a run drawn in forked children give the same bytes as drawn
one after the other; with another thread alive nothing is forked; a figure that fails raises
its own error in the caller, and the others are still written."""

from __future__ import annotations

import json
import subprocess
import sys

# Runs in a fresh interpreter (one thread, whatever pytest has started): a short run, then
# its three figures drawn by draw_figures into two folders, counting the forks.
SCRIPT = r"""
import json, os, sys, threading
from pathlib import Path
from gtsom_nav import Config
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.plots import figures
from gtsom_nav.plots.run import groups_figure, map_figure, reward_figure

out = Path(sys.argv[1])
config = Config.preset('default').set('run.episodes', 8).set('run.eval_every', 4)
result = run_experiment(config, out / 'run', figures=False)
forks = [0]
fork = os.fork
def counted():
    forks[0] += 1
    return fork()
os.fork = counted

def jobs(folder):
    return [(groups_figure, (result.agent, folder / 'groups.png')),
            (reward_figure, (result.rows, folder / 'reward.png')),
            (map_figure, (result.agent, folder / 'map.png'))]

def broken(path):
    raise ValueError(f'no figure for {path.name}')

report = {}
figures.draw_figures(jobs(out / 'forked'))
report['forks_one_thread'] = forks[0]
stop = threading.Event()
waiter = threading.Thread(target=stop.wait)
waiter.start()
figures.draw_figures(jobs(out / 'serial'))
stop.set(); waiter.join()
report['forks_two_threads'] = forks[0] - report['forks_one_thread']
try:
    figures.draw_figures([jobs(out / 'failing')[1], (broken, (out / 'failing' / 'x.png',))])
except ValueError as e:
    report['error'] = str(e)
print(json.dumps(report))
"""


def test_figures_drawn_in_children_are_the_bytes_drawn_in_turn(tmp_path):
    out = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(tmp_path)], capture_output=True, text=True, check=True
    ).stdout
    report = json.loads(out.strip().splitlines()[-1])
    cores = len(__import__("os").sched_getaffinity(0))
    assert report["forks_one_thread"] == (2 if cores > 1 else 0)
    assert report["forks_two_threads"] == 0  # another thread alive: never fork
    for name in ("groups.png", "reward.png", "map.png"):
        forked = (tmp_path / "forked" / name).read_bytes()
        assert forked[:8] == b"\x89PNG\r\n\x1a\n"
        assert forked == (tmp_path / "serial" / name).read_bytes(), name
    # The failing figure's own error, raised here; the other figure written; no temp files.
    assert report["error"] == "no figure for x.png"
    assert sorted(p.name for p in (tmp_path / "failing").iterdir()) == ["reward.png"]
