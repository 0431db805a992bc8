"""One configuration for every level of gtsom-nav: a TOML file, named presets, overrides.

A config has one section per level, each backed by a params struct::

    [world]        WorldParams        the robot, its range sensors and odometry noise, actions,
                                      rewards, the step cap (execution level)
    [gtsom]        GtsomParams        the GTSOM network (docs/design.md §2-3)
    [mapper]       GridMapperParams   the occupancy grid and localization
    [state_space]  StateSpaceParams   state identification (docs/design.md §4)
    [q_learning]   QLearnerParams     Q-learning (docs/design.md §5), Q(lambda), the count bonus
    [exploration]  ExplorationParams  learning-only exploration bonuses from the map (frontier)
    [gtsom_input]  GtsomInputParams   the GTSOM's input: the raw scan or a reduced one
    [run]          RunParams          the experiment around the agent: episodes, seed

Defaults live in one place, the structs: a section's keys, types, documentation and built-in
defaults are read from a default instance of its struct (the C++ structs bound in
:mod:`gtsom_nav._core`, whose docstrings are the ``///`` comments), never retyped here. A
section whose struct is not bound in this build is listed in :data:`SECTIONS` but unavailable:
it appears by itself once ``_core`` binds the struct of that name. A field that is itself a
params struct is a sub-table, ``[section.sub]``, and its keys are ``section.sub.field``.

Presets are TOML files in ``gtsom_nav/config/presets/``, each complete over the structs'
built-in defaults (none starts from another; docs/config.md lists where each differs):

- ``paper``: the literal reading of docs/design.md §2-6, every value of §3 written out;
- ``default``: the paper's plus the working choices of docs/notes.md §8 (a heading in the
  state's anchor; new states inherit the Q-values of the nearest state within R), the network
  of docs/design.md §2.3, the unit prior, states shared within a group, the map's frontier
  bonus and random actions that skip a known wall;
- ``grid``, ``grid_inherit``: ``default`` with the fixed (x, y, heading) grid states, without
  and with the Q inheritance, the planning baselines;
- ``faculty``: the ``faculty`` building with a real scanner's 181 rays over 180 degrees to
  20 m, the GTSOM fed 16 sectors clipped at 8 m, longer episodes; the default's agent
  without its three extensions.

The probes no result keeps (:data:`~gtsom_nav.config.schema.EXPERIMENTAL`) are keys like any
other, written in ``[experimental.SECTION]`` tables at the end of a saved config.

A config file has the same form. The keys it leaves out come from its preset, ``default``
unless it says otherwise. ``Config.to_toml()`` writes every key, so a saved config repeats a
run exactly. Overrides are ``"section.key=value"`` strings (``--set gtsom.a_T=0.85``), parsed
by the key's type. The paper's symbols are accepted as aliases (:data:`ALIASES`).

Every integer and float key has a documented sane range (:data:`~gtsom_nav.config.ranges.RANGES`,
also written in each key's comment in a saved config.toml); a value outside it (or NaN) is
refused, naming the key and the limits.

Every refusal is a :class:`ConfigError` (a ``ValueError``) that names the key, as written, and
why, and for a file the file. Nothing else is raised for a bad file, key or value: any text
given to :meth:`Config.override` or :meth:`Config.from_toml` either gives a valid config or
raises ConfigError (tests/python/test_config_fuzz.py checks this with random inputs).
"""

from gtsom_nav.config.config import Config
from gtsom_nav.config.ranges import RANGES
from gtsom_nav.config.schema import (
    ALIASES,
    SECTIONS,
    ConfigError,
    RunParams,
    Section,
    canonical_key,
)

__all__ = [
    "ALIASES",
    "RANGES",
    "SECTIONS",
    "Config",
    "ConfigError",
    "RunParams",
    "Section",
    "canonical_key",
]
