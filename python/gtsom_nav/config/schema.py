"""The sections of a config, the paper's aliases of keys, and the error every refusal raises.

:data:`SECTIONS` names each section's params struct; a struct bound in :mod:`gtsom_nav._core`
is looked up when used, so a struct bound later is picked up without a change here.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from gtsom_nav import _core
from gtsom_nav.config.fields import Field, did_you_mean, fields_of

__all__ = [
    "ALIASES",
    "EXPERIMENTAL",
    "EXPERIMENTAL_TABLE",
    "EXPERIMENTAL_VALUES",
    "PRESET_PACKAGE",
    "SECTIONS",
    "TOP_LEVEL_KEYS",
    "ConfigError",
    "RunParams",
    "Section",
    "available_sections",
    "canonical_key",
    "find_section",
    "resolve_field",
]


class ConfigError(ValueError):
    """A config file, preset, override or value was refused.

    ``key`` is the offending key as it was written (``"gtsom.a_T"``), or ``None``;
    ``path`` the file it came from, or ``None``; ``reason`` the why alone.
    """

    def __init__(self, reason: str, *, key: str | None = None, path: str | None = None):
        self.reason = reason
        self.key = key
        self.path = path
        where = ": ".join(p for p in (path, key) if p)
        super().__init__(f"{where}: {reason}" if where else reason)


# ---- the run section: no C++ struct yet ------------------------------------------------


def _doc(text: str) -> dict[str, str]:
    return {"doc": text}


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


@dataclasses.dataclass
class RunParams:
    """Parameters of one run (the experiment around the agent).

    A Python struct until the C++ Experiment binds its own; then its ``Section`` names that
    struct instead, and this class goes.
    """

    episodes: int = dataclasses.field(default=150, metadata=_doc("episodes per run; >= 1"))
    seed: int = dataclasses.field(
        default=0,
        metadata=_doc("master seed: every random generator of a run derives from it; >= 0"),
    )
    maze: str = dataclasses.field(
        default="cross",
        metadata=_doc("a built-in maze name, an ASCII maze file (.txt) or a ROS map (.yaml)"),
    )
    eval_every: int = dataclasses.field(
        default=10,
        metadata=_doc(
            "learning episodes between greedy evaluations (evaluation.csv; the last episode "
            "is always followed by one); 0 = never; >= 0"
        ),
    )
    eval_episodes_per_start: int = dataclasses.field(
        default=1,
        metadata=_doc("greedy evaluation episodes per start pose of the maze, each; >= 1"),
    )

    def validate(self) -> None:
        """Raise ValueError naming the first bad field."""
        if not (isinstance(self.episodes, int) and self.episodes >= 1):
            raise ValueError(f"RunParams.episodes must be >= 1, got {self.episodes!r}")
        if not (isinstance(self.seed, int) and 0 <= self.seed < 2**64):
            raise ValueError(f"RunParams.seed must be in [0, 2**64), got {self.seed!r}")
        if not (isinstance(self.maze, str) and self.maze):
            raise ValueError(f"RunParams.maze must be a non-empty string, got {self.maze!r}")
        if not (_is_int(self.eval_every) and self.eval_every >= 0):
            raise ValueError(
                f"RunParams.eval_every must be an integer >= 0 (0 = never), got {self.eval_every!r}"
            )
        if not (_is_int(self.eval_episodes_per_start) and self.eval_episodes_per_start >= 1):
            raise ValueError(
                "RunParams.eval_episodes_per_start must be an integer >= 1, got "
                f"{self.eval_episodes_per_start!r}"
            )


# ---- the section registry ----------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Section:
    """One section of the config: its name, its params struct, a line of documentation.

    ``params`` is the name of a struct bound in :mod:`gtsom_nav._core` (looked up when used,
    so a struct bound later is picked up without a change here) or a Python class. Either must
    default-construct, expose its fields as attributes (def_readwrite properties, or dataclass
    fields) and have ``validate()`` raising ValueError naming the field.
    """

    name: str
    params: str | type
    doc: str

    def params_type(self) -> type | None:
        """The struct, or None when this build does not bind it."""
        if isinstance(self.params, str):
            return getattr(_core, self.params, None)
        return self.params


#: Every section, in file order. To add a level, name its bound struct here.
SECTIONS: tuple[Section, ...] = (
    # WorldParams holds the range sensors and the odometry noise too: no sections of their own.
    Section(
        "world", "WorldParams", "the robot, sensors, noise, actions, rewards (execution level)"
    ),
    Section("gtsom", "GtsomParams", "the GTSOM network (clustering level, docs/design.md §2-3)"),
    Section("mapper", "GridMapperParams", "the occupancy grid and localization"),
    Section("state_space", "StateSpaceParams", "state identification (docs/design.md §4)"),
    Section("q_learning", "QLearnerParams", "Q-learning (planning level, docs/design.md §5)"),
    Section(
        "exploration",
        "ExplorationParams",
        "learning-only exploration bonuses from the map; never in a recorded reward",
    ),
    Section(
        "gtsom_input",
        "GtsomInputParams",
        "what the GTSOM is fed: the raw scan (sectors = 0) or the scan reduced to sectors",
    ),
    Section("run", RunParams, "the experiment: episodes and seed"),
)

#: The paper's symbols, accepted wherever a key is: ``section -> {alias: field}``.
ALIASES: dict[str, dict[str, str]] = {
    "gtsom": {"a_T": "activity_threshold", "h_T": "habituation_threshold", "I_max": "max_edge_age"},
    "state_space": {"R": "radius"},
    # "lambda" is a Python keyword, hence the field's name; the alias is the usual symbol.
    "q_learning": {"lr": "learning_rate", "gamma_Q": "discount", "lambda": "trace_decay"},
}

#: Top-level keys of a file (outside every section).
TOP_LEVEL_KEYS = ("preset",)

#: The probes: keys the studies measured that no result keeps in a preset, each with what was
#: measured (docs/config.md, "Experimental"). A saved config writes them in
#: ``[experimental.SECTION]`` tables at its end; a file may give them there or in their own
#: section, and ``--set section.key=value`` sets them as any key. No library preset sets one
#: (a test).
EXPERIMENTAL: dict[str, str] = {
    "gtsom.edge_aging": "novel_win (edges aged only at novel wins) keeps the cross at 4 groups "
    "over 1,500 episodes where every_win splits into 11, but costs the streams' settling: in "
    "no preset (docs/results.md, long runs)",
    "gtsom.max_units": "a cap on the network's units: the benchmarks hold a size with it",
    "state_space.forget_after": "states unused this many steps go: a closed-off arm's states "
    "leave within ~100 episodes (docs/results.md, a door closes); in no preset",
    "state_space.frontier_optimism": "with same_unit_first, repairs the t-maze and the zigzag "
    "but loses the largest mazes (docs/results.md, the suite's frontier column); in no preset",
    "q_learning.max_hold_steps": "a cap on how long one decision is held (docs/planning.md); "
    "no study measured it",
    "q_learning.count_bonus": "beta / sqrt(n(s, a)) in each update's return: first goal +3% on "
    "the cross against a bar of 30% sooner (docs/results.md, the paper's open problems)",
    "q_learning.planning_steps": "Dyna-Q updates per real one: helps the grids more than the "
    "GTSOM states (docs/results.md, the suite's planning column); in no preset",
    "q_learning.planning_bonus": "Dyna-Q+'s exploration bonus over planning: no gain on the "
    "moved goal (docs/results.md, change and transfer)",
    "q_learning.planning_order": "prioritized sweeping instead of Dyna-Q's random draws: part "
    "of the building agent that learns the faculty on held-out seeds (docs/results/"
    "faculty_building.md); in no preset",
    "exploration.predict_collisions": "a forward step the scan shows blocked is learnt as the "
    "collision it would be: part of the same building agent (docs/results/faculty_building.md);"
    " in no preset",
}

#: Values of kept keys that are probes in the same sense: ``key -> {value: what was measured}``.
EXPERIMENTAL_VALUES: dict[str, dict[str, str]] = {
    "gtsom.stimulus": {
        "winner_and_neighbours": "GWR's stimulus of the winner and its neighbours: benchmarks only",
    },
    "q_learning.reward_mode": {
        "semi_markov": "rewards discounted within a held action: benchmarks only",
    },
    "state_space.inherit_scope": {
        "same_unit": "inherit from the winner's own states only: nearly ties the grid on the "
        "office, loses four mazes the default wins (docs/results.md)",
        "same_unit_first": "the winner's own states first, then its group's: the suite's "
        "`own_first_inherit`, 3 of 8 mazes against the default's 6 (docs/results.md)",
    },
}

#: The top-level table of a file that holds the experimental keys, by section.
EXPERIMENTAL_TABLE = "experimental"

PRESET_PACKAGE = "gtsom_nav.config"  # presets/*.toml beside this module


def available_sections() -> list[Section]:
    return [s for s in SECTIONS if s.params_type() is not None]


def find_section(name: str, *, key: str | None = None, path: str | None = None) -> Section:
    for s in SECTIONS:
        if s.name == name:
            if s.params_type() is None:
                raise ConfigError(
                    f"section [{name}] is not available in this build yet "
                    f"(gtsom_nav._core has no {s.params})",
                    key=key or name,
                    path=path,
                )
            return s
    known = ", ".join(s.name for s in available_sections())
    hint = did_you_mean(name, [s.name for s in SECTIONS])
    raise ConfigError(f"unknown section [{name}]{hint}; known: {known}", key=key or name, path=path)


def resolve_field(
    label: str, key: str, params_type: type, *, aliases: Mapping[str, str], path: str | None
) -> Field:
    """The field named ``key`` (or its alias) of a struct; ``label`` is its table, for errors."""
    fields = fields_of(label, params_type)
    by_name = {f.name: f for f in fields}
    if key in by_name:
        return by_name[key]
    if key in aliases:
        return by_name[aliases[key]]
    alias_text = f" (aliases: {', '.join(aliases)})" if aliases else ""
    raise ConfigError(
        f"unknown key{did_you_mean(key, [*by_name, *aliases])}; known: "
        f"{', '.join(by_name)}{alias_text}",
        key=f"{label}.{key}",
        path=path,
    )


def canonical_key(key: str) -> str:
    """``key`` with the paper's alias of its field replaced by the field's name
    (``gtsom.a_T`` -> ``gtsom.activity_threshold``)."""
    parts = key.split(".")
    if len(parts) >= 2:
        parts[1] = ALIASES.get(parts[0], {}).get(parts[1], parts[1])
    return ".".join(parts)
