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
        "f87a1c1b0d3904e9158facd615205d2e61f3d28e0e28b5cfa31e89f6bd3eac4a",
        "fe49907b18ff60b30aaeb80abe0cccde723cec82e9de102a16745842552ed5b7",
    ),
    "working": (
        "32dadf4916fcf581ac0056ce7ed8236f9bcd90a2cf627eb48ec6de0f06276f06",
        "77ffde2b4aaec3dd7cd3468c62781dad1eb7728d34652c93dc0986e454ec80eb",
    ),
}
# Re-pinned when the GTSOM defaults became the winner-only reading, when they kept a unit's
# last edge and asked two novel steps for an insertion, and when the default took sharing,
# the frontier bonus and the margin (CHANGELOG, Unreleased).


@pytest.mark.parametrize("preset", sorted(PINNED))
def test_default_run_of_the_paper_experiment_is_pinned(tmp_path, preset):
    config = study_config(preset)
    assert (preset == "default") == (config == Config.preset("default"))
    config.set("run.seed", 0)
    run_experiment(config, tmp_path / "run", figures=False)
    episodes = hashlib.sha256((tmp_path / "run" / "episodes.csv").read_bytes()).hexdigest()
    evaluation = hashlib.sha256((tmp_path / "run" / "evaluation.csv").read_bytes()).hexdigest()
    assert (episodes, evaluation) == PINNED[preset]
