"""Baselines on the same task as the GTSOM agent, in run folders of the same formats:
stable-baselines3 DQN (:mod:`~gtsom_nav.experiments.baselines.dqn`; the ``baselines`` extra).
torch and stable-baselines3 load when a run starts, not on import."""

from gtsom_nav.experiments.baselines.dqn import (
    DQN_HYPERPARAMS,
    ZOO_STEPS,
    dqn_hyperparams,
    dqn_run_dir,
    require_sb3,
    run_dqn,
    run_dqn_seeds,
    seed_table,
    steps_of_run,
)

__all__ = [
    "DQN_HYPERPARAMS",
    "ZOO_STEPS",
    "dqn_hyperparams",
    "dqn_run_dir",
    "require_sb3",
    "run_dqn",
    "run_dqn_seeds",
    "seed_table",
    "steps_of_run",
]
