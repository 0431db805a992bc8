"""Golden run: the paper's experiment with the ``default`` preset (cross maze, 150 episodes,
seed 0, greedy evaluations on) hashes its episodes.csv and evaluation.csv to values pinned
here, as Box2D pins a scene. Same-seed-twice tests cannot catch a refactor or a build change
that alters every run alike; this can. A change *meant* to alter the run re-pins the values
in the same commit and says why in CHANGELOG.md.
"""

from __future__ import annotations

import hashlib

from gtsom_nav import Config
from gtsom_nav.experiments.run import run_experiment

EPISODES_SHA256 = "933f3f606a526593617b5ad3c2ce1a9027cae0dd91458e4c5534fbf0d9cf3d60"
EVALUATION_SHA256 = "a5156a46b83d63845db06b0c3e65d2e50840b6ab7188bb4bb00a4e386453d0b1"
# Re-pinned when the GTSOM defaults became the winner-only reading (CHANGELOG, Unreleased).


def test_default_run_of_the_paper_experiment_is_pinned(tmp_path):
    config = Config.preset("default")
    config.set("run.seed", 0)
    run_experiment(config, tmp_path / "run", figures=False)
    episodes = hashlib.sha256((tmp_path / "run" / "episodes.csv").read_bytes()).hexdigest()
    evaluation = hashlib.sha256((tmp_path / "run" / "evaluation.csv").read_bytes()).hexdigest()
    assert (episodes, evaluation) == (EPISODES_SHA256, EVALUATION_SHA256)
