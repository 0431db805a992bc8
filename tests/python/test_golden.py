"""Golden run: the paper's experiment with the ``default`` preset and the studies' ``working``
preset (studies/presets/working.toml; cross maze,
150 episodes, seed 0, greedy evaluations on) hashes its episodes.csv and evaluation.csv to
values pinned here, as Box2D pins a scene. Same-seed-twice tests cannot catch a refactor or a
build change that alters every run alike; this can. A change *meant* to alter the run re-pins
the values in the same commit and says why in CHANGELOG.md.
"""

from __future__ import annotations

import hashlib

import pytest

from gtsom_nav import Config
from gtsom_nav.experiments.run import run_experiment
from studies.presets import study_config

#: (episodes.csv, evaluation.csv) SHA-256 per preset. `working` holds the default's values
#: from before its three extensions joined it: the preset is that default, bit for bit.
PINNED = {
    "default": (
        "99370f3476dce804f373fae6f62daa2361e3319537c4034171b10f053db5cb27",
        "fe49907b18ff60b30aaeb80abe0cccde723cec82e9de102a16745842552ed5b7",
    ),
    "working": (
        "da2f9bacd42070e062654094d62097b9829da069c41c6af80dcbea9e794e5154",
        "ca5a05780f3aaa4bdd1b59a82f15852fc5e8f391f9deb398c2e9e35e5dd3d510",
    ),
}
# Re-pinned when the GTSOM defaults became the winner-only reading, when they kept a unit's
# last edge and asked two novel steps for an insertion, and when the default took sharing,
# the frontier bonus and the margin (CHANGELOG, Unreleased), and when scan_to_map's reference
# left MRPT's k-d tree for buckets: the same pairs but for float rounding of the moved scan
# points, which moved one greedy evaluation's final position error by 7e-7 m (episodes.csv,
# the learning, unchanged), and when episodes.csv gained its last column, start (the start
# each episode began at): the file without that column hashes to the values pinned before it
# (default f87a1c1b..., working 32dadf49...), so the learning is unchanged.


@pytest.mark.parametrize("preset", sorted(PINNED))
def test_default_run_of_the_paper_experiment_is_pinned(tmp_path, preset):
    config = study_config(preset)
    assert (preset == "default") == (config == Config.preset("default"))
    config.set("run.seed", 0)
    run_experiment(config, tmp_path / "run", figures=False)
    episodes = hashlib.sha256((tmp_path / "run" / "episodes.csv").read_bytes()).hexdigest()
    evaluation = hashlib.sha256((tmp_path / "run" / "evaluation.csv").read_bytes()).hexdigest()
    assert (episodes, evaluation) == PINNED[preset]
