"""The extensions measured on the maze suite and in the change-and-transfer studies, each a
list of config overrides (``Config.apply``), so that ``studies/run_suite.py``,
``studies/run_transfer.py`` and a user's own sweep give an extension the same values.

Every value was chosen once, on tuning seeds, and never on the held-out seeds 1000-1019 the
results are reported on (docs/results.md, "The maze suite, change and transfer"):

- :data:`PLANNING`: Dyna-Q, :data:`PLANNING_STEPS` updates per real one (docs/design.md §5.1;
  chosen on tuning seeds 0-19 of the cross's goal-moved study and 0-9 of the t-maze and the
  zigzag, where 5 and 20 were tried).
- :data:`FRONTIER_OPTIMISM`: a new state where no state is keeps the inherited preferences,
  not their cost-to-go (docs/design.md §4.4); the GTSOM agents add :data:`OWN_STATES_FIRST`
  (inherit from the winner's own states first; a grid cell has no unit). Chosen on tuning
  seeds 0-19 of the t-maze and 0-9 of the other small mazes.
- :data:`BONUS`: the map's frontier bonus, :data:`FRONTIER_BONUS` per m² newly seen
  (docs/learning.md; chosen on the cross's seeds 100-119 in the study of the paper's open
  problems, docs/results.md section 3).
- :data:`MARGIN`: an epsilon-random action skips an action tried in the state and found more
  than :data:`RANDOM_ACTION_MARGIN` below the best (docs/design.md §5.2; half the collision
  penalty; chosen on the t-maze transfer's tuning seeds 0-19).
- :data:`SHARED`: states shared within a group (docs/design.md §4.2; the ``shared`` preset).
- :data:`UNIT_PRIOR`: after a move to a new place, new states start from their unit's mean
  Q-values (docs/design.md §4.1); nothing changes before a move. On in the ``working`` preset
  (and so in ``default`` and ``shared``); for agents built on another.

The ``default`` preset is ``working`` with :data:`SHARED`, :data:`BONUS` and :data:`MARGIN`
(the three that together met the suite's bar on the most mazes; a test checks the presets
agree with these values), so on the default those three are no-ops and the others add to it.
"""

from __future__ import annotations

__all__ = [
    "BONUS",
    "FRONTIER_BONUS",
    "FRONTIER_OPTIMISM",
    "MARGIN",
    "OWN_STATES_FIRST",
    "PLANNING",
    "PLANNING_STEPS",
    "RANDOM_ACTION_MARGIN",
    "SHARED",
    "UNIT_PRIOR",
]

#: Dyna-Q planning updates per real update (q_learning.planning_steps).
PLANNING_STEPS = 10
#: exploration.frontier_bonus: reward per m² of the map newly seen.
FRONTIER_BONUS = 30
#: q_learning.random_action_margin: reward units.
RANDOM_ACTION_MARGIN = 50

PLANNING = [f"q_learning.planning_steps={PLANNING_STEPS}"]
FRONTIER_OPTIMISM = ["state_space.frontier_optimism=true"]
OWN_STATES_FIRST = ["state_space.inherit_scope=same_unit_first"]
BONUS = [f"exploration.frontier_bonus={FRONTIER_BONUS}"]
MARGIN = [f"q_learning.random_action_margin={RANDOM_ACTION_MARGIN}"]
SHARED = ["state_space.share_in_group=true"]
UNIT_PRIOR = ["state_space.unit_prior=true"]
