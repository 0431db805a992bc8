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

EPISODES_SHA256 = "7b33ec4bf2f5eae75894d10657bfacaca857ff5688dad7ae13ee34afb9d82e63"
EVALUATION_SHA256 = "e4c8ab11a48b7cc54e968dc99bf7cf227ad471764ed7595df985eb887b68e7ba"


def test_default_run_of_the_paper_experiment_is_pinned(tmp_path):
    config = Config.preset("default")
    config.set("run.seed", 0)
    run_experiment(config, tmp_path / "run", figures=False)
    episodes = hashlib.sha256((tmp_path / "run" / "episodes.csv").read_bytes()).hexdigest()
    evaluation = hashlib.sha256((tmp_path / "run" / "evaluation.csv").read_bytes()).hexdigest()
    assert (episodes, evaluation) == (EPISODES_SHA256, EVALUATION_SHA256)
